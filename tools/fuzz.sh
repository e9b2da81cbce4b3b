#!/usr/bin/env bash
# Bounded libFuzzer runs of every target in tests/fuzz (issue 14): builds build-fuzz with clang
# (RR_FUZZ=ON: ASan+UBSan, libraries instrumented for coverage), then runs each fuzzer for
# SECONDS (default 25) from its seeds (the shipped and test files, tests/fuzz/seeds, the kept
# regress files, the campaign corpus kept in tests/fuzz/corpus and the corpus grown by earlier runs
# in build-fuzz/corpus) with its dictionary.
# Prints execs, exec/s, coverage and corpus size per target. A crash, leak, timeout (a hang:
# -timeout) or out-of-memory input is saved to build-fuzz/findings/<target>/ and makes the script
# fail: copy it into tests/fuzz/regress/<target>/ with the fix, and ctest runs it from then on.
# usage: bash tools/fuzz.sh [SECONDS] [TARGET...]   (needs clang with libFuzzer)
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-25}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene tir traj png mesh)
cc=${RR_FUZZ_CC:-clang}
command -v "$cc" >/dev/null || { echo "fuzz: $cc not found" >&2; exit 2; }
jobs=$(nproc 2>/dev/null || echo 2)
# the simulator's four-lane code (generic 256-bit vectors, AVX2 clones) builds with clang only
# with AVX enabled throughout: the fuzz build is for this machine
cflags=""
grep -qw avx2 /proc/cpuinfo 2>/dev/null && cflags="-mavx2"
CC=$cc cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRR_FUZZ=ON \
  -DCMAKE_C_FLAGS="$cflags" >/dev/null
cmake --build build-fuzz -j"$jobs" --target $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null

seeds_scene="scenes tests/data/good tests/data/bad/scenes"
seeds_tir="assets/tyres tests/data/bad/tir"
seeds_traj="tests/data/bad/traj tests/data/good tests/data/compare"
seeds_png="tests/fuzz/seeds/png"
seeds_mesh="tests/fuzz/seeds/mesh"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
fail=0
printf '%-6s %10s %8s %6s %6s %8s  %s\n' target execs exec/s cov ft corpus result
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  findings=build-fuzz/findings/$t
  mkdir -p "$corpus" "$findings"
  seeds_var=seeds_$t
  dirs=("$corpus")
  for s in ${!seeds_var} tests/fuzz/corpus/$t tests/fuzz/regress/$t; do
    [ -d "$s" ] && dirs+=("$s")
  done
  log=build-fuzz/fuzz_$t.log
  set +e
  build-fuzz/tests/fuzz_$t -max_total_time="$secs" -timeout=10 -rss_limit_mb=2560 \
    -max_len=65536 -dict=tests/fuzz/dict/$t.dict -artifact_prefix="$findings/" \
    -print_final_stats=1 "${dirs[@]}" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  eps=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9a-zA-Z]*\).*/\1/p' <<<"$last")
  if [ $rc -eq 0 ]; then res=ok; else res="FOUND (exit $rc): $(ls "$findings" | head -3 | tr '\n' ' ')see $log"; fail=1; fi
  printf '%-6s %10s %8s %6s %6s %8s  %s\n' "$t" "${execs:-?}" "${eps:-?}" "${cov:-?}" "${ft:-?}" \
    "${corp:-?}" "$res"
done
exit $fail
