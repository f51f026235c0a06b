"""For the same inputs the module returns exactly the numbers of the command line's JSON."""
import json
import tempfile

import numpy as np

import seahop
from conftest import assert_same, cli_json, run_cli


def test_apex_equals_cli():
    py = seahop.apex(preset="initial", apex=(1.0, 0.7), alpha_td="neutral", motion="accel", t0=0.05, amp=0.08)
    cli = cli_json("apex", "--preset", "initial", "--apex", "1.0,0.7", "--alpha-td", "neutral", "--motion", "accel",
                   "--t0", "0.05", "--amp", "0.08", "--json")
    assert py["status"] == "ok"
    assert_same(py, cli)
    # Defaults are the command's: apex 1.0,0.7, neutral angle.
    assert_same(seahop.apex(motion="accel", t0=0.05, amp=0.08), py)


def test_parameter_overrides_and_config_dict_equal_cli():
    cli = cli_json("apex", "--set", "k=1800", "--set", "precompression=0.03", "--motion", "ramp", "--t0", "0.02",
                   "--amp", "0.05", "--json")
    assert_same(seahop.apex(set={"k": 1800, "precompression": 0.03}, motion="ramp", t0=0.02, amp=0.05), cli)
    assert_same(seahop.apex(config={"k": 1800, "precompression": 0.03}, motion="ramp", t0=0.02, amp=0.05), cli)
    # and the overrides changed something
    assert cli["apex_out"]["xdot"] != seahop.apex(motion="ramp", t0=0.02, amp=0.05)["apex_out"]["xdot"]


def test_neutral_equals_cli():
    assert_same(seahop.neutral(apex=(1.2, 0.68)), cli_json("neutral", "--apex", "1.2,0.68", "--json"))


def test_reach_sample_equals_cli_and_writes_the_same_files(tmp):
    args = dict(preset="initial", method="sample", motion="accel", grid="9x7", threads=1)
    code, _, err = run_cli("reach", "--preset", "initial", "--method", "sample", "--motion", "accel", "--grid", "9x7",
                           "--threads", "1", "--out", tmp / "cli")
    assert code == 0, err
    cli = seahop.from_json(json.loads((tmp / "cli" / "region.json").read_text()))
    py = seahop.reach(**args)
    assert_same(py, cli)
    points = py["families"]["accel"]["no_limit"]["points"]  # a table: columns as arrays
    assert points["xdot"].shape == (63,) and points["status"].dtype.kind == "U"
    assert py["families"]["accel"]["no_limit"]["concave_hull"]["vertices"].shape[1] == 2
    # Without out= nothing is written; with out= the very files of the command line.
    py_out = seahop.reach(out=tmp / "py", **args)
    assert_same(py_out, cli)
    assert (tmp / "py" / "region.svg").read_bytes() == (tmp / "cli" / "region.svg").read_bytes()
    assert_same(seahop.from_json(json.loads((tmp / "py" / "region.json").read_text())), cli)
    assert sorted(p.name for p in tmp.iterdir()) == ["cli", "py"]


def test_reach_small_ocp_equals_cli():
    opts = ["--method", "ocp", "--points", "6", "--intervals", "12", "--limits", "accel", "--preset", "new",
            "--spring-limit", "off", "--compare-grid", "7x7", "--step-length", "off", "--trace", "rays",
            "--probe", "off", "--refine", "off", "--mesh", "uniform"]
    code, _, err = run_cli("reach", *opts, "--out", "/dev/null/never", "--json")
    assert code == 2  # an output folder below a file: refused before any work
    with tempfile.TemporaryDirectory() as d:
        code, out, err = run_cli("reach", *opts, "--out", d, "--json")
        assert code == 0, err
        cli = seahop.from_json(json.loads(out))
    py = seahop.reach(method="ocp", points=6, intervals=12, limits="accel", preset="new", spring_limit=False,
                      compare_grid="7x7", step_length=False, trace="rays", probe=False, refine=False, mesh="uniform")
    assert py["status"] == cli["status"]
    assert isinstance(py["boundary"]["vertices"], np.ndarray) and py["boundary"]["vertices"].shape[1] == 2
    # Everything but the wall-clock times of the solves.
    assert_same(without_times(py), without_times(cli))


WALL_CLOCK = {"time_s", "time", "covariance_time"}  # solver run times [s] (OCP boundary, sysid fit)


def without_times(obj):
    if isinstance(obj, dict):
        return {k: without_times(v) for k, v in obj.items() if k not in WALL_CLOCK}
    if isinstance(obj, list):
        return [without_times(v) for v in obj]
    return obj


def test_deadbeat_equals_cli():
    cli = cli_json("deadbeat", "--dh-count", "5", "--bisect-tol", "0.01", "--json")
    py = seahop.deadbeat(dh_count=5, bisect_tol=0.01)
    assert_same(py, cli)


def test_sysid_fit_equals_cli(tmp):
    # Synthetic logs written by the module (files only because out= is given), fitted by both.
    truth = seahop.sysid_simulate(drops=2, added_masses=(0, 1.5), seed=1, out=tmp / "drops")
    assert sorted(p.name for p in (tmp / "drops").iterdir()) == [
        "drop_00.csv", "drop_01.csv", "drop_02.csv", "drop_03.csv", "drops.svg", "manifest.yaml", "truth.json"]
    assert_same(truth, seahop.from_json(json.loads((tmp / "drops" / "truth.json").read_text())))
    manifest = tmp / "drops" / "manifest.yaml"
    code, out, err = run_cli("sysid", "fit", manifest, "--json", "--out", tmp / "fit")
    assert code == 0, err
    cli = seahop.from_json(json.loads(out))
    py = seahop.sysid_fit(manifest)
    assert py["solver"]["status"] == "converged"
    assert abs(py["k"]["value"] - truth["k"]) < 5 * py["k"]["sigma"] + 0.01 * truth["k"]
    assert_same(without_times(py), without_times(cli))
    assert sorted(p.name for p in (tmp / "fit").iterdir()) == ["fit.json", "fit.svg", "fitted.yaml"]
