"""examples/python/fig4.py runs and draws a picture."""
import os
import subprocess
import sys

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python")


def test_fig4(tmp_path):
    out = tmp_path / "fig4.png"
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, "fig4.py"), str(out), "--grid", "11x11"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 20000
