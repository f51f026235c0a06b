"""Helpers shared by the Python module's tests: the `seahop` executable of this build and exact comparison
of results (numpy arrays included, NaN equal to NaN)."""
import json
import os
import subprocess

import numpy as np
import pytest

import seahop

SEAHOP_BIN = os.environ.get("SEAHOP_BIN", "seahop")


def run_cli(*args, cwd=None):
    """Runs the seahop executable; returns (exit code, stdout, stderr)."""
    p = subprocess.run([SEAHOP_BIN, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    """The executable's JSON on stdout, with the module's array conversion."""
    code, out, err = run_cli(*args)
    assert code == 0, err
    return seahop.from_json(json.loads(out))


# Keys that say how a result was made rather than what it is: the command line of the process that wrote it
# (the Python interpreter's differs from the executable's).
PROVENANCE = {"command_line"}


def assert_same(a, b, where="result"):
    """a and b hold the same values exactly (same keys, types and numbers; NaN == NaN), provenance aside."""
    if isinstance(a, dict):
        assert isinstance(b, dict), where
        a = {k: v for k, v in a.items() if k not in PROVENANCE}
        b = {k: v for k, v in b.items() if k not in PROVENANCE}
        assert sorted(a) == sorted(b), "%s: keys %s != %s" % (where, sorted(a), sorted(b))
        for k in a:
            assert_same(a[k], b[k], "%s.%s" % (where, k))
    elif isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray) and a.shape == b.shape and a.dtype == b.dtype, where
        assert np.array_equal(a, b, equal_nan=a.dtype.kind == "f"), where
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, "%s[%d]" % (where, i))
    else:
        assert type(a) is type(b) and a == b, "%s: %r != %r" % (where, a, b)


@pytest.fixture
def tmp(tmp_path):
    return tmp_path
