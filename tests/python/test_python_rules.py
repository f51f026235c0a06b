"""One set of rules for every function of the module: errors name the keyword (grid=), not the command
line's flag (--grid); docstrings give Python's defaults (nothing is written without out=, progress off);
threads=0 is every core wherever threads is taken, and a negative count is refused naming threads=."""
import re

import numpy as np
import pytest

import seahop
from conftest import assert_same, run_cli

# (function, keyword arguments, the same input on the command line, how Python names it, how the CLI does)
BAD = [
    ("reach", dict(grid="0x3"), ["reach", "--grid", "0x3"], "grid=", "--grid "),
    ("reach", dict(grid="5x5", progress="sometimes"), ["reach", "--grid", "5x5", "--progress", "sometimes"],
     "progress=", "--progress "),
    ("apex", dict(motion="accel", amp=0.5), ["apex", "--motion", "accel", "--amp", "0.5"], "amp=", "--amp "),
    ("apex", dict(apex=(1.0,)), ["apex", "--apex", "1.0"], "apex=", "--apex "),
    ("apex", dict(set={"k": -5}), ["apex", "--set", "k=-5"], 'set={"k": -5}', "--set k=-5"),
    ("reach", dict(threads=-1), ["reach", "--threads", "-1"], "threads=", "--threads: "),
    ("symmetry", dict(vmax=-1), ["symmetry", "--vmax", "-1"], "vmax=", "--vmax: "),
]


@pytest.mark.parametrize("name, kwargs, cli, keyword, flag", BAD)
def test_errors_name_the_keyword_and_say_what_the_command_line_says(name, kwargs, cli, keyword, flag):
    with pytest.raises(ValueError) as e:
        getattr(seahop, name)(**kwargs)
    message = str(e.value)
    code, _, err = run_cli(*cli, "--json")
    assert code == 2
    assert keyword in message and "--" not in message, message
    # the same message as the command line's, but for how the option is named
    assert "seahop: " + message.replace(keyword, flag, 1) == err.strip()


def test_apex_batch_errors_name_the_keyword_and_the_element():
    with pytest.raises(ValueError, match=r"^t0\[2\]: expected a time >= 0"):
        seahop.apex_batch(t0=[0.0, 0.1, -1.0], amp=0.05, motion="accel")
    with pytest.raises(ValueError, match=r"^alpha_td=200: expected degrees"):
        seahop.apex_batch(t0=[0.0], amp=0.05, alpha_td="200")
    with pytest.raises(ValueError, match=r"^threads=-1: expected 0 \(every core\)"):
        seahop.apex_batch(t0=[0.0], amp=0.05, threads=-1)


def test_docstrings_give_python_defaults_not_the_command_lines():
    for name in seahop.commands():
        f = getattr(seahop, name)
        for line in f.__doc__.split("\n"):
            key = line.strip().split(" ")[0].rstrip(":")
            if key in ("out", "trajectory"):
                assert "nothing is written" in line and "[default: out/" not in line, (name, line)
            if key == "progress":
                assert "[default: off" in line, (name, line)
            if key == "threads":
                assert "[default: 0, every core]" in line, (name, line)
    doc = seahop.apex_batch.__doc__
    assert "threads=0" in doc and "NaN where the status is not ok" in doc and "element by" in doc


def without_run_facts(r):
    """The result without what says how it was run: wall-clock times and the worker count."""
    if isinstance(r, dict):
        return {k: without_run_facts(v) for k, v in r.items() if k not in ("time_s", "threads", "workers")}
    return r


def test_threads_zero_is_every_core_and_gives_the_result_of_one_thread():
    # the results do not depend on the worker count, so threads=0 must equal threads=1 exactly
    for f, kwargs in [(seahop.reach, dict(motion="accel", grid="7x5")),
                      (seahop.precompression, dict(values="0,0.04", grid="5x5")),
                      (seahop.viability, dict(grid="5x5", alpha="95:110:4", family_grid="3x3"))]:
        assert_same(without_run_facts(f(threads=0, **kwargs)), without_run_facts(f(threads=1, **kwargs)), f.__name__)
    g0 = seahop.apex_batch(t0=np.linspace(0, 0.2, 5), amp=0.05, motion="accel", threads=0)
    g1 = seahop.apex_batch(t0=np.linspace(0, 0.2, 5), amp=0.05, motion="accel", threads=1)
    for k in ("x", "xdot", "y", "min_spring_length"):
        assert np.array_equal(g0[k], g1[k], equal_nan=True)
    assert (g0["status"] == g1["status"]).all()


@pytest.mark.parametrize("name", [n for n in seahop.commands() if "threads" in getattr(seahop, n).command.options])
def test_a_negative_thread_count_is_refused_naming_threads_in_every_function(name):
    f = getattr(seahop, name)
    positional = ["spec.yaml"] * len(f.command.positionals)  # refused while parsing, before any file is read
    extra = dict(motion="ocp") if name == "deadbeat" else {}  # deadbeat's --threads is for its OCP solves
    with pytest.raises(ValueError) as e:
        f(*positional, threads=-1, **extra)
    assert re.search(r"\bthreads=", str(e.value)) and "--threads" not in str(e.value), str(e.value)


def test_apex_batch_status_is_aligned_with_the_values():
    # a slow, low apex at a steep angle: some motions leave the foot on the ground (no_flight)
    t0, amp = np.linspace(0, 0.15, 9), np.linspace(-0.1, 0.1, 5)
    step = dict(motion="accel", apex=(0.3, 0.55), alpha_td="80")
    g = seahop.apex_batch(t0=t0, amp=amp[:, None], **step)
    assert g["status"].shape == g["xdot"].shape == (5, 9)
    ok = g["status"] == "ok"
    assert ok.any() and not ok.all()
    assert np.isfinite(g["xdot"][ok]).all() and np.isnan(g["xdot"][~ok]).all()
    for i, j in zip(*np.nonzero(~ok)):  # each is what a single apex step says, in place
        assert seahop.apex(t0=float(t0[j]), amp=float(amp[i]), **step)["status"] == g["status"][i, j]
    i, j = map(int, np.argwhere(ok)[0])
    assert seahop.apex(t0=float(t0[j]), amp=float(amp[i]), **step)["apex_out"]["xdot"] == g["xdot"][i, j]


def test_progress_total_is_none_until_a_fit_knows_how_many_iterations_it_takes(tmp_path):
    seahop.sysid_simulate(drops=2, added_masses=(0, 1.5), duration=1.5, seed=4, out=str(tmp_path / "drops"))
    calls = []
    seahop.sysid_fit(str(tmp_path / "drops" / "manifest.yaml"), progress=lambda d, n, s: calls.append((d, n, s)))
    fit = [(d, n) for d, n, s in calls if s == "fit"]
    assert fit and all(n is None for d, n in fit[:-1]), fit  # not --max-iterations: Ceres stops when it converges
    assert fit[-1][0] == fit[-1][1] > 0, fit
