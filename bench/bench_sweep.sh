#!/usr/bin/env bash
# bench_sweep.sh - design-study throughput (issue 11). Prints numbers; asserts nothing.
#   bash bench/bench_sweep.sh [ROLLREPLAY] [CASES] [SEPARATE]
# CASES (default 10000) fishhook cases of the default scene (scenes/fishhook.yaml, 6 s each,
# metrics only) as one sweep on all cores; the same kind of case as SEPARATE (default 200)
# `simulate` processes under GNU parallel; the sweep directory's size per case with --keep none
# and trajectories; process start-up of `--version` and of `simulate` of a 0.1 s scene against a
# trivial C program.
# The ideal is cases x one case's simulation time / cores, where one case's simulation time is
# the thread CPU time spent inside rr_simulate, as `sweep --verbose` reports it (stderr): of the
# big sweep's own cases (their mean), and of a 1-thread sweep of 40 cases for comparison. Nothing
# else of a case (loading, writing, start-up) is in the ideal.
# Wall times and CPU times (user+sys of the whole command) both: on a shared machine the wall
# clock also counts other processes' turns; the load average is printed before and after.
set -euo pipefail
RR=$(realpath "${1:-build/rollreplay}")
N=${2:-10000}
SEP=${3:-200}
cores=$(nproc)
src=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# wall and CPU seconds of a command: prints "WALL CPU"
measure() {
    local t0 t1
    t0=$(date +%s.%N)
    /usr/bin/env time -f "%U %S" -o "$tmp/time" "$@" >/dev/null 2>"$tmp/err" || { cat "$tmp/err" >&2; return 1; }
    t1=$(date +%s.%N)
    read -r u s <"$tmp/time"
    python3 -c "print('%.3f %.3f' % ($t1 - $t0, $u + $s))"
}

side=$(python3 -c "import math; print(int(math.ceil(math.sqrt($N))))")
cat >"$tmp/big.yaml" <<EOF
name: bench
base: $src/scenes/fishhook.yaml
vary:
  vehicle.ks_scale: {from: 0.6, to: 1.4, n: $side}
  speed_kmh: {from: 60, to: 90, n: $(( (N + side - 1) / side ))}
EOF
cases=$(( side * ((N + side - 1) / side) ))
cat >"$tmp/small.yaml" <<EOF
name: small
base: $src/scenes/fishhook.yaml
vary:
  vehicle.ks_scale: {from: 0.6, to: 1.4, n: 40}
EOF

# thread CPU ms per rr_simulate call from a --verbose sweep's stderr
sim_ms() { sed -n 's/.*thread CPU inside rr_simulate .* runs (\([0-9.]*\) ms per run).*/\1/p' "$1"; }

echo "machine: $cores cores (shared: other processes' load is in the wall times); $(uname -m)"
echo "load before: $(uptime)"
read -r w1 c1 < <(measure "$RR" sweep "$tmp/small.yaml" -o "$tmp/small" --jobs 1 --quiet --verbose)
one_old=$(python3 -c "print($c1 / 40)")
one_small=$(python3 -c "print($(sim_ms "$tmp/err") / 1e3)")
echo "1-thread sweep of 40 cases: CPU $c1 s = $(python3 -c "print('%.2f' % ($one_old * 1e3))") ms per case (process, start-up included); inside rr_simulate $(python3 -c "print('%.2f' % ($one_small * 1e3))") ms per case"

read -r wb cb < <(measure "$RR" sweep "$tmp/big.yaml" -o "$tmp/big" --jobs "$cores" --quiet --verbose)
one=$(python3 -c "print($(sim_ms "$tmp/err") / 1e3)")
ideal=$(python3 -c "print($cases * $one / $cores)")
echo "sweep of $cases cases on $cores threads: wall $wb s, CPU $cb s, $(python3 -c "print('%.1f' % ($cases / $wb))") cases/s"
echo "  one case's simulation (thread CPU inside rr_simulate, mean of these cases): $(python3 -c "print('%.3f' % ($one * 1e3))") ms"
echo "  ideal (cases x one case's simulation / cores) $(python3 -c "print('%.2f' % $ideal)") s: wall ratio $(python3 -c "print('%.2f' % ($wb / $ideal))"), CPU ratio $(python3 -c "print('%.3f' % ($cb / ($cases * $one)))")"
echo "  (against the old ideal, 1-thread 40-case process CPU / 40 = $(python3 -c "print('%.2f' % ($one_old * 1e3))") ms: wall ratio $(python3 -c "print('%.2f' % ($wb / ($cases * $one_old / $cores)))"))"
echo "load after the big sweep: $(uptime)"
size=$(du -sb "$tmp/big" | cut -f1)
echo "  sweep directory: $size bytes, $(python3 -c "print('%.0f' % ($size / $cases))") bytes per case (--keep none)"

# separate processes under GNU parallel, the same scene and overrides
python3 - "$tmp/big/sweep.json" "$SEP" >"$tmp/args" <<'EOF'
import json, sys
cases = json.load(open(sys.argv[1]))['cases'][:int(sys.argv[2])]
for c in cases:
    print('\t'.join([str(c['index'])] + c['overrides']))
EOF
if command -v parallel >/dev/null; then
    read -r wp cp < <(measure parallel --will-cite -j "$cores" --colsep '\t' \
        "$RR" simulate "$src/scenes/fishhook.yaml" -o "$tmp/sep/{1}" --quiet --set {2} --set {3} :::: "$tmp/args")
    per_p=$(python3 -c "print($wp / $SEP)")
    per_s=$(python3 -c "print($wb / $cases)")
    echo "separate simulate processes under GNU parallel ($SEP cases, -j $cores): wall $wp s, CPU $cp s"
    echo "  per case: parallel $(python3 -c "print('%.2f ms' % ($per_p*1e3))") vs sweep $(python3 -c "print('%.2f ms' % ($per_s*1e3))") wall: sweep $(python3 -c "print('%.1f' % ($per_p / $per_s))")x faster; CPU per case $(python3 -c "print('%.1f' % (($cp / $SEP) / ($cb / $cases)))")x less"
    psize=$(du -sb "$tmp/sep" | cut -f1)
    echo "  separate runs' directories: $(python3 -c "print('%.0f' % ($psize / $SEP))") bytes per case (trajectory.csv + summary.json)"
fi

# the sweep directory per case with trajectories kept
"$RR" sweep "$tmp/small.yaml" -o "$tmp/keep" --keep trajectories --quiet
ksize=$(du -sb "$tmp/keep" | cut -f1)
echo "sweep directory with --keep trajectories: $(python3 -c "print('%.0f' % ($ksize / 40))") bytes per case"

# process start-up against a trivial C program
printf 'int main(void) { return 0; }\n' >"$tmp/t.c"
cc -O2 -o "$tmp/trivial" "$tmp/t.c"
startup() { # mean wall ms of 50 runs
    python3 - "$@" <<'EOF'
import subprocess, sys, time
cmd = sys.argv[1:]
best = []
for rep in range(5):
    t = time.perf_counter()
    for _ in range(10):
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    best.append((time.perf_counter() - t) / 10)
print('%.2f' % (min(best) * 1e3))
EOF
}
tt=$(startup "$tmp/trivial")
tv=$(startup "$RR" --version)
ts=$(startup "$RR" simulate "$src/scenes/fishhook.yaml" --set simulation.duration_s=0.1 -o "$tmp/st" --force --quiet)
echo "start-up (best of 5 x 10 runs): trivial C $tt ms, rollreplay --version $tv ms ($(python3 -c "print('%.1f' % ($tv / $tt))")x), simulate 0.1 s $ts ms ($(python3 -c "print('%.1f' % ($ts / $tt))")x)"
echo "  libraries mapped by simulate: $(LD_DEBUG=files "$RR" simulate "$src/scenes/fishhook.yaml" --set simulation.duration_s=0.1 -o "$tmp/st2" --quiet 2>&1 | grep -c 'calling init')"
echo "  GL stack loaded by simulate: $(LD_DEBUG=files "$RR" simulate "$src/scenes/fishhook.yaml" --set simulation.duration_s=0.1 -o "$tmp/st3" --quiet 2>&1 | grep -Eo 'lib(OSMesa|LLVM|assimp|EGL)[^ ]*' | sort -u | tr '\n' ' ' || true)"
