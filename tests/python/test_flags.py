"""The command line's flags are bare keyword arguments: True gives the flag, False leaves it out, anything
else is a TypeError naming the keyword (the command line itself would not take a value after a flag)."""
import json

import pytest

import seahop
from conftest import assert_same, cli_json, run_cli


def without_times(r):
    if isinstance(r, dict):
        return {k: without_times(v) for k, v in r.items() if k not in ("time", "covariance_time", "time_s")}
    return r


def test_every_flag_is_described_as_one():
    flags = {(" ".join(c["path"]), o["name"]) for c in json.loads(seahop._seahop.commands()) for o in c["options"]
             if o["flag"]}
    for expected in [("reach", "summary"), ("reach", "json"), ("sysid fit", "numeric-diff"), ("sysid fit", "verbose"),
                     ("sweep", "dry-run"), ("sweep", "no-time"), ("sweep", "resume")]:
        assert expected in flags
    assert ("reach", "grid") not in flags and ("sweep", "spec") not in flags


def test_reach_summary_equals_cli(tmp):
    py = seahop.reach(grid="5x5", threads=1, summary=True)
    assert_same(py, cli_json("reach", "--grid", "5x5", "--threads", "1", "--summary", "--json", "--out", tmp / "cli"))
    full = seahop.reach(grid="5x5", threads=1, summary=False)
    assert "points" in full["families"]["accel"]["no_limit"]
    assert "points" not in py["families"]["accel"]["no_limit"]


def test_sysid_fit_numeric_diff_equals_cli(tmp):
    seahop.sysid_simulate(drops=1, added_masses=(0, 1.5), duration=1.2, seed=2, out=tmp / "drops")
    manifest = tmp / "drops" / "manifest.yaml"
    code, out, err = run_cli("sysid", "fit", manifest, "--numeric-diff", "--json", "--out", tmp / "fit")
    assert code == 0, err
    py = seahop.sysid_fit(manifest, numeric_diff=True)
    assert py["solver"]["status"] == "converged"
    assert_same(without_times(py), without_times(seahop.from_json(json.loads(out))))


def test_sweep_dry_run_and_no_time(tmp):
    spec = tmp / "spec.yaml"
    spec.write_text("preset: initial\nvary:\n  k: [1800, 2200]\nmetrics: [neutral_alpha_td]\n")
    seahop.sweep(spec, dry_run=True, out=tmp / "dry")
    assert not (tmp / "dry").exists()  # a dry run computes and writes nothing
    seahop.sweep(spec, no_time=True, threads=1, out=tmp / "s")
    assert (tmp / "s" / "sweep.csv").read_text().splitlines()[0] == "k,neutral_alpha_td,status"
    seahop.sweep(spec, no_time=False, threads=1, out=tmp / "t")
    assert "time_s" in (tmp / "t" / "sweep.csv").read_text().splitlines()[0]


@pytest.mark.parametrize("value", ["yes", 1, "on"])
def test_a_flag_takes_true_or_false_only(value):
    with pytest.raises(TypeError, match="reach\\(\\) argument 'summary' is a flag: expected True or False"):
        seahop.reach(summary=value)


def test_an_empty_output_folder_is_a_value_error():
    with pytest.raises(ValueError, match="^out=: empty: expected a folder name"):
        seahop.reach(grid="5x5", out="")
