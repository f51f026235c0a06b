#!/usr/bin/env bash
# The test suite under GCC's AddressSanitizer and UndefinedBehaviorSanitizer, in build-asan/ (-O1: about half
# the run time of -O0 with the same findings; benchmarks and examples are left out of that build, the
# examples' code is covered by the Release pass). Run from the repository root after scripts/install-deps.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
# -fno-sanitize=vptr: CGAL 5.5's arrangement iterators (region_boolean.cpp) downcast in a way the vptr check
# reports inside CGAL's own headers; every other UBSan check stays on and fatal.
san="-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_FLAGS="$san" -DCMAKE_EXE_LINKER_FLAGS="$san" -DCMAKE_SHARED_LINKER_FLAGS="$san" \
  -DSEAHOP_BUILD_BENCHMARKS=OFF -DSEAHOP_BUILD_EXAMPLES=OFF -DSEAHOP_PYTHON=OFF
cmake --build build-asan -j2
# detect_leaks: MUMPS/Ipopt allocations that outlive main are suppressed in .ci/lsan.supp.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
LSAN_OPTIONS=suppressions="$PWD/.ci/lsan.supp" UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan -j2 --output-on-failure ${SEAHOP_ASAN_EXCLUDE:+-E "$SEAHOP_ASAN_EXCLUDE"}
