"""The module's own contract: apex_batch, errors, GIL release, files only with out=."""
import threading
import time

import numpy as np
import pytest

import seahop
from conftest import assert_same, run_cli


def test_every_command_is_a_function():
    names = seahop.commands()
    for name in ("apex", "neutral", "reach", "precompression", "deadbeat", "symmetry", "sysid_fit", "sysid_simulate",
                 "hopper_b_step", "hopper_b_bode", "hopper_b_limits", "region_compare", "design_spring", "run"):
        assert name in names and callable(getattr(seahop, name)), name
    assert "--amp" not in seahop.apex.__doc__ and "amp" in seahop.apex.__doc__ and "[default: 0]" in seahop.apex.__doc__


def test_apex_batch_equals_a_loop_of_apex():
    t0 = np.array([0.0, 0.03, 0.08, 0.2])
    amp = np.array([-0.1, -0.02, 0.05, 0.1])[:, None]  # broadcast to 4x4
    b = seahop.apex_batch(t0=t0, amp=amp, motion="accel", threads=2)
    assert b["x"].shape == (4, 4) and b["status"].shape == (4, 4)
    for i in range(4):
        for j in range(4):
            r = seahop.apex(motion="accel", t0=t0[j], amp=amp[i, 0])
            assert b["status"][i, j] == r["status"]
            for key in ("x", "xdot", "y"):
                v = r["apex_out"][key]
                assert (np.isnan(b[key][i, j]) and v is None) or b[key][i, j] == v, (i, j, key)
            v = r["min_spring_length"]
            assert (np.isnan(b["min_spring_length"][i, j]) and v is None) or b["min_spring_length"][i, j] == v
            assert b["alpha_td_deg"] == r["alpha_td_deg"]
    # The number of threads changes nothing.
    one = seahop.apex_batch(t0=t0, amp=amp, motion="accel", threads=1)
    for key in ("x", "xdot", "y", "min_spring_length"):
        assert np.array_equal(one[key], b[key], equal_nan=True)
    assert (one["status"] == b["status"]).all()


def test_apex_batch_bad_element_names_it():
    with pytest.raises(ValueError, match=r"^t0\[2\]: expected a time >= 0"):
        seahop.apex_batch(t0=[0.0, 0.1, -1.0], amp=0.05, motion="accel")
    with pytest.raises(ValueError, match="^alpha_td="):
        seahop.apex_batch(t0=[0.0], amp=0.05, alpha_td="200")
    # The command's own ranges: --t0 in [0, 100] s, --amp in [-10, 10] m (then the actuator travel).
    with pytest.raises(ValueError, match=r"^t0\[1\]: '1e\+308': expected a finite number in \[0, 100\] s"):
        seahop.apex_batch(t0=[0.0, 1e308], amp=0.05, motion="accel")
    with pytest.raises(ValueError, match=r"^amp\[0\]: '20': expected a finite number in \[-10, 10\] m"):
        seahop.apex_batch(t0=[0.0], amp=20.0, motion="accel")
    with pytest.raises(ValueError, match=r"^amp\[1\] .*outside the actuator travel"):
        seahop.apex_batch(t0=[0.0, 0.0], amp=[0.05, 5.0], motion="accel")


@pytest.mark.parametrize("kwargs, args, key", [
    (dict(set={"k": -5}), ["--set", "k=-5"], 'set={"k": -5}: parameter \'k\''),
    (dict(set={"no_such_key": 1}), ["--set", "no_such_key=1"], "unknown parameter 'no_such_key'"),
    (dict(motion="accel", amp=0.5), ["--motion", "accel", "--amp", "0.5"], "amp=0.5"),
    (dict(apex=(1.0,)), ["--apex", "1.0"], "apex="),
    (dict(preset="nope"), ["--preset", "nope"], "nope"),
])
def test_bad_input_raises_value_error_with_the_cli_message(kwargs, args, key):
    # the command line's message, its options named as keywords (test_python_rules.py: word for word)
    with pytest.raises(ValueError) as e:
        seahop.apex(**kwargs)
    code, _, err = run_cli("apex", *args, "--json")
    assert code == 2
    assert key in str(e.value) and "--" not in str(e.value)


def test_bad_grid_and_unknown_keyword():
    with pytest.raises(ValueError, match="^grid="):
        seahop.reach(grid="0x3")
    with pytest.raises(TypeError, match="no_such_option"):
        seahop.apex(no_such_option=1)
    with pytest.raises(TypeError):
        seahop.sysid_fit()  # the manifest is required


def test_files_only_with_out(tmp, monkeypatch):
    monkeypatch.chdir(tmp)
    r = seahop.hopper_b_step(current=2.0, duration=0.05, total_time=0.3)  # --out defaults to a folder
    assert r["status"] and list(tmp.iterdir()) == []
    r2 = seahop.hopper_b_step(current=2.0, duration=0.05, total_time=0.3, out="step")
    assert_same(r, r2)
    assert sorted(p.name for p in (tmp / "step").iterdir()) == ["step.csv", "step.json", "step.svg"]
    assert list(tmp.iterdir()) == [tmp / "step"]  # no staging folder left


def test_figure_keywords_write_the_formats_at_the_width(tmp):
    # figure_width, figure_format (a list or "svg,pdf") and figure_dpi, as --figure-width, --figure-format
    # and --figure-dpi.
    seahop.hopper_b_bode(points=20, figure_width=2.5, figure_format=("svg", "pdf", "png"), figure_dpi=100,
                         out=tmp / "b")
    names = sorted(p.name for p in (tmp / "b").iterdir())
    assert names == ["bode.csv", "bode.json", "bode.pdf", "bode.png", "bode.svg"]
    assert (tmp / "b" / "bode.svg").read_text().find('width="2.5in"') > 0
    png = (tmp / "b" / "bode.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and int.from_bytes(png[16:20], "big") == 250
    assert (tmp / "b" / "bode.pdf").read_bytes()[:5] == b"%PDF-"
    with pytest.raises(ValueError, match="figure_width="):
        seahop.hopper_b_bode(points=20, figure_width=0, out=tmp / "c")


def test_output_that_cannot_be_written_raises_oserror_and_keeps_the_earlier_files(tmp):
    out = tmp / "r"
    seahop.hopper_b_step(current=2.0, duration=0.05, total_time=0.3, out=out)
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    (out / "step.svg").unlink()
    (out / "step.svg").mkdir()
    with pytest.raises(OSError, match="step.svg"):
        seahop.hopper_b_step(current=3.0, duration=0.05, total_time=0.3, out=out)
    assert (out / "step.json").read_bytes() == before["step.json"]
    assert (out / "step.csv").read_bytes() == before["step.csv"]
    assert sorted(p.name for p in tmp.iterdir()) == ["r"]


def test_two_threads_run_reach_concurrently():
    """While one thread is inside a long reach call, another thread completes whole reach calls: the GIL
    is released (with it held, no Python code of the second thread could run during the first call)."""
    window = {}

    def long_call():
        window["start"] = time.perf_counter()
        seahop.reach(method="sample", motion="all", grid="61x61", threads=1)  # 0.8 s here
        window["end"] = time.perf_counter()

    done = []
    t = threading.Thread(target=long_call)
    t.start()
    while t.is_alive():
        seahop.reach(method="sample", motion="accel", grid="3x3", threads=1)
        done.append(time.perf_counter())
    t.join()
    inside = [d for d in done if window["start"] < d < window["end"]]
    assert window["end"] - window["start"] > 0.2
    assert len(inside) >= 3, (len(inside), window, done[:5])


def test_two_threads_running_ocp_commands_do_not_crash_and_agree():
    """OCP solves are not re-entrant (sequential MUMPS): the module runs them one at a time, so two threads
    calling reach --method ocp get the sequential result instead of a crash of the interpreter."""
    kw = dict(method="ocp", points=6, intervals=12, limits="accel", preset="new", spring_limit=False,
              compare_grid="7x7", step_length=False, trace="rays", probe=False, refine=False, mesh="uniform")
    ref = seahop.reach(**kw)
    results = [None, None]

    def run(i):
        results[i] = seahop.reach(**kw)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert r["status"] == ref["status"]
        assert np.array_equal(r["boundary"]["vertices"], ref["boundary"]["vertices"])


def test_apex_batch_progress_callback():
    t0, amp = np.meshgrid(np.linspace(0, 0.2, 30), np.linspace(-0.1, 0.1, 30))
    calls = []
    b = seahop.apex_batch(t0=t0, amp=amp, motion="accel", threads=2, progress=lambda d, n, stage: calls.append((d, n, stage)))
    assert calls and calls[-1] == (900, 900, "apex_batch") and all(n == 900 for _, n, _ in calls)
    assert [d for d, _, _ in calls] == sorted(d for d, _, _ in calls)  # never backwards
    plain = seahop.apex_batch(t0=t0, amp=amp, motion="accel", threads=2)
    assert np.array_equal(plain["xdot"], b["xdot"], equal_nan=True)

    class Stop(Exception):
        pass

    def stop(d, n, stage):
        raise Stop()

    with pytest.raises(Stop):
        seahop.apex_batch(t0=t0, amp=amp, motion="accel", threads=2, progress=stop)


def test_command_progress_callback():
    # The commands' progress reaches a Python callback as (done, total, stage), on the calling thread, done
    # never above total and ending at total; the result is the same as without a callback (off by default).
    calls = []
    main = threading.get_ident()
    r = seahop.reach(grid="21x21", motion="accel", threads=2,
                     progress=lambda d, n, stage: calls.append((d, n, stage, threading.get_ident())))
    stages = [c[2] for c in calls]
    assert "sampling" in stages and stages[-1] == "hulls"
    sampling = [(d, n) for d, n, st, _ in calls if st == "sampling"]
    assert sampling[-1] == (441, 441) and all(0 < d <= n == 441 for d, n in sampling)
    assert [d for d, _ in sampling] == sorted(d for d, _ in sampling)
    assert all(c[3] == main for c in calls)
    plain = seahop.reach(grid="21x21", motion="accel", threads=2)
    assert np.array_equal(plain["families"]["accel"]["limit"]["concave_hull"],
                          r["families"]["accel"]["limit"]["concave_hull"])

    seen = []
    seahop.deadbeat(progress=lambda d, n, stage: seen.append(stage))
    assert {"dh_max search", "dh_min search", "dh grid"} <= set(seen)

    class Stop(Exception):
        pass

    def stop(d, n, stage):
        raise Stop()

    with pytest.raises(Stop):  # raised once the command has returned
        seahop.symmetry(progress=stop)
    with pytest.raises(ValueError, match="^progress="):
        seahop.reach(grid="5x5", progress="sometimes")
