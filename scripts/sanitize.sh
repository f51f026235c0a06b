#!/usr/bin/env bash
# The C++ test suite under GCC's AddressSanitizer (leak detection on) and UndefinedBehaviorSanitizer (every
# report fatal; the null and alignment checks off, see docs/input_ranges.md), in build-asan/. Run from the repository root after
# scripts/install-deps.sh.
#  -O1 -g1: the sanitizers' findings with line numbers in the reports, at a fraction of -O0's test time and of
#           -g's compile time; the tests and the command themselves at -O0 (seahop_driver_code in
#           CMakeLists.txt: a third less to compile, their run time is the libraries').
#  Left out of this tree: the benchmarks (timings, not behaviour), the Python module and its tests (the
#  interpreter and numpy are not instrumented, so ASan would have to be preloaded into a foreign process),
#  the install test (it builds a downstream project that would need the sanitizer runtime too), the
#  examples (they drive library code that the unit tests run here; the Release pass runs every example), and
#  the command-line tests that run workloads through the command (tests/cli/CMakeLists.txt says which stay).
#  Each test executable runs as a few shards of one process each, not one process per test
#  (seahop_add_gtests in tests/CMakeLists.txt): starting an instrumented process costs more than most tests.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DSEAHOP_SANITIZE=ON -DSEAHOP_BUILD_BENCHMARKS=OFF -DSEAHOP_BUILD_EXAMPLES=OFF -DSEAHOP_PYTHON=OFF
cmake --build build-asan
# Leak suppressions (.ci/lsan.supp) are for third-party allocations only, never seahop's own.
#  quarantine_size_mb=16 (ASan's default: 256): Ipopt and MUMPS free and allocate large blocks every
#  iteration, and behind the default quarantine each is a fresh mapping; the kernel's page faults took a third
#  of a boundary's CPU time. 16 MB cut that boundary's time by a fifth. Use after free is still caught while
#  the block is among the last 16 MB freed.
#  Tests that say SEAHOP_SKIP_IN_SANITIZER_PASS (tests/support/sanitizer_pass.h) are skipped here, each naming
#  the lighter tests that run its code under the sanitizers; the Release pass runs them.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:quarantine_size_mb=16 \
LSAN_OPTIONS=suppressions="$PWD/.ci/lsan.supp":print_suppressions=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan -j"$(nproc)" --output-on-failure
