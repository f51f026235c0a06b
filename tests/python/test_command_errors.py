"""The module's generic command call names an unknown command like the executable does (same message,
ValueError for exit code 2)."""
import pytest

from conftest import run_cli
from seahop import _seahop


def test_unknown_command_raises_value_error_with_the_cli_message():
    with pytest.raises(ValueError) as e:
        _seahop.run(["bogus"], False)
    code, _, err = run_cli("bogus")
    assert code == 2
    assert "unknown command 'bogus'" in str(e.value) and "apex" in str(e.value)
    assert err.strip() == "seahop: " + str(e.value)
