#!/usr/bin/env bash
# Records what a fixed set of commands writes (every command once, small grids), so that a change that must
# not change results (a refactoring, a build setting) can be checked byte for byte:
#   bash scripts/record_outputs.sh OUT_BEFORE [SEAHOP]      # e.g. before a change
#   bash scripts/record_outputs.sh OUT_AFTER  [SEAHOP]      # after it
#   diff -r OUT_BEFORE OUT_AFTER                            # nothing printed: identical
# SEAHOP defaults to build/cli/seahop. Every JSON file, --json output, CSV, SVG and --help text is kept.
# Provenance (version, commit, command line) and wall-clock times are dropped from JSON, CSV and SVG, since
# they differ from run to run, and journal lines are sorted (they come in completion order); everything else
# must be identical.
set -euo pipefail
out=${1:?usage: record_outputs.sh OUT_DIR [SEAHOP]}
seahop=$(realpath "${2:-build/cli/seahop}")
root=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$out"
mkdir -p "$out"
out=$(realpath "$out")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

n=0
# run NAME ARGS...: stdout to NAME.stdout, stderr to NAME.stderr, the exit code to NAME.rc
run() {
  local name=$1
  shift
  n=$((n + 1))
  set +e
  "$seahop" "$@" >"$out/$name.stdout" 2>"$out/$name.stderr"
  echo $? >"$out/$name.rc"
  set -e
}

run help --help
for c in apex neutral deadbeat "design spring" "hopper-b step" "hopper-b bode" "hopper-b limits" reach precompression \
         "region compare" run sweep symmetry "sysid simulate" "sysid fit" viability; do
  # shellcheck disable=SC2086
  run "help_${c// /_}" $c --help
done
run apex_accel apex --preset initial --apex 1.0,0.7 --alpha-td neutral --motion accel --t0 0.05 --amp 0.08 --json
run apex_passive apex --preset new --apex 1.2,0.65 --alpha-td 100 --json
run apex_unit apex --preset initial --motion unit --t0 0.02 --amp -0.05 --json
run neutral neutral --preset initial --apex 1.0,0.7 --json
run reach_sample reach --preset initial --method sample --motion all --grid 9x9 --out "$work/reach_sample"
run reach_ocp reach --preset initial --method ocp --limits accel --points 8 --compare-grid 9x9 --refine-budget 4 \
  --spring-limit off --threads 2 --out "$work/reach_ocp"
run reach_ocp_unit reach --preset new --method ocp --limits unit --points 6 --compare-grid 5x5 --mesh uniform \
  --intervals 16 --refine off --step-length off --threads 2 --out "$work/reach_ocp_unit"
run precompression precompression --preset initial --values 0,0.06 --grid 7x7 --out "$work/precompression"
run region_compare region compare "$work/reach_sample/region.json" "$work/reach_ocp/boundary.json"
run deadbeat deadbeat --preset new --target 1.0,0.7 --motion accel --dh-count 7 --json --out "$work/deadbeat"
run deadbeat_ocp deadbeat --preset new --target 1.0,0.7 --motion ocp --intervals 16 --dh-count 3 --bisect-tol 0.01 \
  --threads 2 --json
run run run --preset new --random-terrain 0.03 --steps 6 --seed 1 --out "$work/run"
run run_terrain run --preset new --terrain "$root/tests/data/terrain/steps.csv" --steps 4 --out "$work/run_terrain"
run symmetry symmetry --preset symmetry --grid 6x5 --vmax 2 --samples 9 --out "$work/symmetry"
run design design spring --sprung-mass 6 --hop 0.25 --deflection 0.25
run hopper_b_step hopper-b step --current 5 --duration 0.2 --added-mass 0 --out "$work/hopper_b_step"
run hopper_b_bode hopper-b bode --points 20 --out "$work/hopper_b_bode"
run hopper_b_limits hopper-b limits
run sysid_simulate sysid simulate --drops 2 --added-masses 0,1.5 --duration 1.2 --seed 3 --out "$work/drops"
run sysid_fit sysid fit "$work/drops/manifest.yaml" --json --out "$work/fit"
run reach_fitted reach --config "$work/fit/fitted.yaml" --apex 1.0,0.6 --grid 7x7 --out "$work/reach_fitted"
cat >"$work/spec.yaml" <<'YAML'
preset: initial
vary:
  k: [1800, 2200]
metrics: [neutral_alpha_td, min_precompression_passive, family_area, deadbeat_dh, symmetry_feasible_fraction]
options:
  family_area: {grid: 7x7}
  symmetry_feasible_fraction: {grid: 5x4, samples: 5}
YAML
run sweep sweep "$work/spec.yaml" --out "$work/sweep" --threads 2 --no-time
run viability viability --preset new --grid 9x9 --alpha 95:110:4 --terrain-grid 3 --family-grid 3x3 --threads 2 \
  --max-terrain --out "$work/viability"
run viability_policy run --policy "$work/viability/viability.json" --apex 1.0,0.7 --uniform-terrain 0.03 --steps 20 \
  --seed 2 --out "$work/viability_policy"
run bad_set apex --set k=-1
run bad_config apex --config "$root/tests/data/sysid/manifest_malformed.yaml"

# Every file the commands wrote, normalised.
for d in "$work"/*/; do
  name=$(basename "$d")
  mkdir -p "$out/files/$name"
  cp -r "$d". "$out/files/$name/"
done
python3 - "$out" "$root" <<'PY'
import json, os, re, sys
root, repo = sys.argv[1], sys.argv[2]
drop = {"command_line", "git_commit", "seahop_version", "time_s", "wall_time_s", "elapsed_s", "time", "covariance_time"}
def clean(v):
    if isinstance(v, dict):
        return {k: clean(x) for k, x in v.items() if k not in drop}
    if isinstance(v, list):
        return [clean(x) for x in v]
    return v
tmp = re.compile(r"/tmp/tmp\.[A-Za-z0-9]+")
for dirpath, _, files in os.walk(root):
    for f in files:
        p = os.path.join(dirpath, f)
        with open(p, "rb") as fh:
            raw = fh.read()
        text = tmp.sub("WORK", raw.decode("utf-8", "replace")).replace(repo, "REPO")
        try:
            j = json.loads(text)
            text = json.dumps(clean(j), indent=1, sort_keys=True) + "\n"
        except ValueError:
            # JSON lines (journals), CSV and SVG: drop timings and provenance line by line
            lines = []
            for line in text.splitlines():
                try:
                    lines.append(json.dumps(clean(json.loads(line)), sort_keys=True))
                    continue
                except ValueError:
                    pass
                line = re.sub(r"(ETA|elapsed) [0-9.]+s", r"\1 Ts", line)
                line = re.sub(r"\bin [0-9.]+ ?s\b", "in Ts", line)
                line = re.sub(r"git_commit[^,;<]*", "git_commit", line)
                lines.append(line)
            if f.endswith(".jsonl"):  # one line per finished task, in completion order: sorted
                lines = lines[:1] + sorted(lines[1:])
            text = "\n".join(lines) + "\n"
        with open(p, "w") as fh:
            fh.write(text)
PY
echo "recorded $n commands in $out"
