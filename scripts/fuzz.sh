#!/usr/bin/env bash
# Builds one libFuzzer target (fuzz/, clang++ with -fsanitize=address,undefined,fuzzer) and runs it for
# SECONDS from the seed corpus in fuzz/corpus/TARGET, nice'd on one core. New interesting inputs go to a
# scratch corpus under build-fuzz/, never into the repository; a crash, leak or hang leaves its input in
# build-fuzz/artifacts/ and the script exits non-zero. RUNS (optional) stops the run after that many
# executions if it gets there before SECONDS.
#   scripts/fuzz.sh TARGET SECONDS [RUNS]     TARGET: drop_log | manifest | yaml_config | terrain | region
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: scripts/fuzz.sh drop_log|manifest|yaml_config|terrain|region SECONDS}
seconds=${2:?usage: scripts/fuzz.sh TARGET SECONDS [RUNS]}
runs=${3:--1}
case "$target" in drop_log|manifest|yaml_config|terrain|region) ;; *) echo "unknown target '$target'" >&2; exit 2;; esac
build=${SEAHOP_FUZZ_BUILD:-build-fuzz}
if [ ! -f "$build/CMakeCache.txt" ]; then
  launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  CXX=clang++ cmake -S fuzz -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" >/dev/null
fi
nice cmake --build "$build" -j2 --target "fuzz_$target"
corpus="$build/corpus/$target"
mkdir -p "$corpus" "$build/artifacts"
# -timeout: one input may take at most 10 s (a hang is a finding); -rss_limit_mb: 2 GB (so is a blow-up).
rc=0
nice "$build/fuzz_$target" "$corpus" "fuzz/corpus/$target" -max_total_time="$seconds" -runs="$runs" -timeout=10 \
  -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 -artifact_prefix="$build/artifacts/${target}-" \
  >"$build/$target.log" 2>&1 || rc=$?
grep -E "^#[0-9]+ +(INITED|DONE)|^Done [0-9]+ runs|stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)|ERROR|SUMMARY|Test unit written" "$build/$target.log" || true
echo "fuzz_$target: exit $rc (full log: $build/$target.log)"
exit "$rc"
