#!/usr/bin/env bash
# The whole test suite: a warnings-as-errors build and an ASan+UBSan build, each run with ctest
# (tests labelled slow, the assimp-testmodels sweep, in the Release build only), then the bounded
# fuzz runs (tools/fuzz.sh).
# usage: bash tools/run-tests.sh [extra ctest args]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

bash tools/check-format.sh

cmake -S . -B build-ci -DCMAKE_BUILD_TYPE=Release -DRR_WERROR=ON
cmake --build build-ci -j"$jobs"
ctest --test-dir build-ci --output-on-failure -j"$jobs" "$@"

cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRR_WERROR=ON -DRR_SANITIZE=ON
cmake --build build-asan -j"$jobs"
# Mesa's llvmpipe keeps allocations alive until exit: leak checking covers our code only
# through the suppressions file.
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" \
LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0" \
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE slow "$@"
# each libFuzzer target of tests/fuzz for a bounded time (RR_FUZZ_SECONDS, default 25), when
# clang is there: a new crash or hang fails the run (tools/fuzz.sh says where it is kept)
if command -v clang >/dev/null; then
  bash tools/fuzz.sh "${RR_FUZZ_SECONDS:-25}"
else
  echo "fuzz: clang not found, the bounded fuzz runs were skipped"
fi
echo "all tests passed (Release -Werror and ASan+UBSan builds, slow tests in Release only)"
