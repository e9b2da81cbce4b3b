#!/usr/bin/env bash
# test_sweep_cli.sh - rollreplay sweep as a user runs it (every case a short scene):
#  - a row equals `simulate BASE --set ...` of the same overrides, every metric bit for bit;
#  - 1 and 2 threads give byte-identical results.csv and summaries;
#  - two shards (one DIR, and separate DIRs) merged give the same bytes;
#  - SIGKILL half way, then --resume: the same bytes, and only the missing cases are recomputed;
#  - a changed tyre file invalidates exactly the cases that use it;
#  - a case that goes non-finite is a row with status non_finite and the time; the sweep goes on;
#  - an existing sweep directory is refused without --resume / --force;
#  - GNU parallel runs the shards (when installed);
#  - search: finds the fishhook amplitude of the first two-wheel lift of fishhook_suv to the
#    tolerance, checked against a fine scan.
# usage: test_sweep_cli.sh ROLLREPLAY_BINARY   (run from the source root)
set -u
RR=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
src=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/rr_test_lib.sh"
same() { # two files (or directories) with the same bytes
    if diff -r "$1" "$2" >/dev/null; then ok "$3"; else bad "$3: $1 and $2 differ"; diff -r "$1" "$2" | head -5; fi
}
ran() { sed -n 's/.*; \([0-9]*\) run, \([0-9]*\) reused;.*/\1 \2/p' "$tmp/out"; }

base=$src/tests/data/sweep/short.yaml
cat >"$tmp/grid.yaml" <<EOF
name: grid
base: $base
vary:
  vehicle.ks_scale: [0.6, 1.4]
  speed_kmh: {from: 60, to: 90, step: 10}
EOF

# ---- one process, 1 and 2 threads
run 0 "$RR" sweep "$tmp/grid.yaml" -o "$tmp/j1" --jobs 1
[ "$(ran)" = "8 0" ] || bad "8 cases run expected: $(cat "$tmp/out")"
run 0 "$RR" sweep "$tmp/grid.yaml" -o "$tmp/j2" --jobs 2 --quiet
same "$tmp/j1/results.csv" "$tmp/j2/results.csv" "1 and 2 threads: identical results.csv"
same "$tmp/j1/cases" "$tmp/j2/cases" "1 and 2 threads: identical summaries"
rows=$(grep -vc '^#' "$tmp/j1/results.csv")
[ "$rows" -eq 9 ] || bad "results.csv: $rows lines, expected header + 8 rows"
grep -q '^index,input_hash,vehicle.ks_scale,speed_kmh,status,message,t_end_s,min_rcf,t_min_rcf_s,' \
    "$tmp/j1/results.csv" && ok "results.csv header with units" || bad "results.csv header"
ls -R "$tmp/j1" | grep -q '\.tmp\.' && bad "temp files left behind"
# --verbose: the threads' CPU inside the simulator on stderr; results.csv holds no timing
run 0 "$RR" sweep "$tmp/grid.yaml" -o "$tmp/jv" --jobs 2 --quiet --verbose
grep -Eq '^sweep grid: thread CPU inside rr_simulate [0-9.]+ s in 8 runs \([0-9.]+ ms per run\); in the cases .* in 8 cases' "$tmp/err" &&
    ok "--verbose prints the simulation's thread CPU" || bad "--verbose: $(cat "$tmp/err")"
same "$tmp/j1/results.csv" "$tmp/jv/results.csv" "--verbose: identical results.csv"

# ---- an existing sweep directory is refused; --force recomputes
run 2 "$RR" sweep "$tmp/grid.yaml" -o "$tmp/j1" --quiet
grep -q 'a sweep already exists there.*--resume.*--force' "$tmp/err" && ok "existing DIR refused" ||
    bad "existing DIR: $(cat "$tmp/err")"
run 0 "$RR" sweep "$tmp/grid.yaml" -o "$tmp/j2" --force --jobs 2
[ "$(ran)" = "8 0" ] || bad "--force recomputes all: $(cat "$tmp/out")"
same "$tmp/j1/results.csv" "$tmp/j2/results.csv" "--force: identical results.csv"

# ---- a row equals simulate --set of the same overrides, bit for bit
row=4 # ks_scale 1.4, speed 60
ovs=$(python3 -c "import json,sys; c=json.load(open('$tmp/j1/sweep.json'))['cases'][$row]; print(' '.join('--set '+o for o in c['overrides']))")
# shellcheck disable=SC2086
run 0 "$RR" simulate "$base" $ovs -o "$tmp/single" --quiet
python3 - "$tmp/j1/results.csv" "$row" "$tmp/single/summary.json" "$tmp/j1/sweep.json" <<'EOF' && ok "row $row == simulate --set (every metric, bit for bit)" || bad "row != simulate --set"
import csv, json, math, sys
rows = [r for r in csv.reader(l for l in open(sys.argv[1]) if not l.startswith('#'))]
head, row = rows[0], rows[1 + int(sys.argv[2])]
s = json.load(open(sys.argv[3]))
metrics = json.load(open(sys.argv[4]))['metrics']
m = s['metrics']
def want(col):
    if col.startswith('max_gap'):
        return m['max_gap_m'][int(col[7]) - 1]
    return m[col]
bad = 0
for col in metrics:
    if col == 'cycle_min_rcf':
        continue
    got = row[head.index(col)]
    w = want(col)
    if isinstance(w, str):
        if got != w:
            print('mismatch', col, got, w); bad = 1
    elif (w is None and got != '') or (w is not None and (got == '' or float(got) != w)):
        print('mismatch', col, got, w); bad = 1
if float(row[head.index('t_end_s')]) != s['simulation']['t_end_s']:
    print('t_end mismatch'); bad = 1
sys.exit(bad)
EOF
python3 -c "import json; a=json.load(open('$tmp/single/summary.json')); h=[c for c in json.load(open('$tmp/j1/sweep.json'))['cases']][$row]['input_hash']; b=json.load(open('$tmp/j1/cases/'+h+'/summary.json')); b.pop('case'); a['scene']=b['scene']; exit(0 if a==b else 1)" &&
    ok "the case's summary.json is simulate's (plus the case object)" || bad "case summary differs from simulate's"

# ---- two shards into one DIR, and into separate DIRs, merged
run 0 "$RR" sweep "$tmp/grid.yaml" -o "$tmp/sh" --shard 0/2 --jobs 1 --quiet
run 0 "$RR" sweep "$tmp/grid.yaml" -o "$tmp/sh" --shard 1/2 --jobs 1 --quiet
[ -e "$tmp/sh/results.csv" ] && bad "a shard wrote results.csv"
run 0 "$RR" sweep merge "$tmp/sh"
same "$tmp/j1/results.csv" "$tmp/sh/results.csv" "2 shards in one DIR merged: identical results.csv"
run 0 "$RR" sweep "$tmp/grid.yaml" -o "$tmp/sa" --shard 0/2 --quiet
run 0 "$RR" sweep "$tmp/grid.yaml" -o "$tmp/sb" --shard 1/2 --quiet
run 2 "$RR" sweep merge "$tmp/sa"
grep -q '4 of 8 cases have no complete summary' "$tmp/err" && ok "merge names missing cases" ||
    bad "merge of one shard: $(cat "$tmp/err")"
run 0 "$RR" sweep merge "$tmp/m" "$tmp/sa" "$tmp/sb"
same "$tmp/j1/results.csv" "$tmp/m/results.csv" "2 shard DIRs merged into a new DIR: identical results.csv"
same "$tmp/j1/cases" "$tmp/m/cases" "merge copies every case into DIR"

# ---- SIGKILL half way, then --resume
cat >"$tmp/kill.yaml" <<EOF
name: kill
base: $base
vary:
  vehicle.ks_scale: {from: 0.6, to: 1.4, n: 8}
  speed_kmh: [60, 75]
  simulation.dt_s: [0.00025] # slower cases, so that the kill lands half way
EOF
run 0 "$RR" sweep "$tmp/kill.yaml" -o "$tmp/kref" --quiet
"$RR" sweep "$tmp/kill.yaml" -o "$tmp/k" --jobs 1 --quiet >/dev/null 2>&1 &
pid=$!
for _ in $(seq 2000); do
    n=$(find "$tmp/k/cases" -name summary.json 2>/dev/null | wc -l)
    [ "$n" -ge 5 ] && break
    sleep 0.01
done
kill -KILL "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
done_before=$(find "$tmp/k/cases" -name summary.json | wc -l)
[ "$done_before" -ge 5 ] && [ "$done_before" -lt 16 ] || bad "kill half way: $done_before of 16 done"
[ -e "$tmp/k/results.csv" ] && bad "a killed sweep wrote results.csv"
# what a SIGKILL between a temp's creation and its rename leaves (rr_wfile's ".NAME.PID.HEX.tmp"):
# a dead writer's summary temp in a done case and in a missing one, a trajectory temp and a
# results.csv temp; and a live writer's (a concurrent shard: this sleep's pid), which must stay
dead=$(sh -c 'echo $$')
sleep 60 &
live=$!
hashes=$(python3 -c "import json; print(' '.join(c['input_hash'] for c in json.load(open('$tmp/k/sweep.json'))['cases']))")
set -- $hashes
mkdir -p "$tmp/k/cases/$1" "$tmp/k/cases/${16}" "$tmp/k/cases/${15}"
: >"$tmp/k/cases/$1/.summary.json.$dead.0123456789abcdef.tmp"
: >"$tmp/k/cases/${16}/.summary.json.$dead.00000000deadbeef.tmp"
: >"$tmp/k/cases/${16}/.trajectory.csv.$dead.1111111111111111.tmp"
: >"$tmp/k/.results.csv.$dead.2222222222222222.tmp"
: >"$tmp/k/cases/${15}/.summary.json.$live.3333333333333333.tmp"
ntemps_before=$(find "$tmp/k" -name '.*.tmp' | wc -l)
run 0 "$RR" sweep "$tmp/kill.yaml" -o "$tmp/k" --resume
[ "$(ran)" = "$((16 - done_before)) $done_before" ] &&
    ok "resume after SIGKILL ($done_before of 16 done) recomputed only the $((16 - done_before)) missing cases" ||
    bad "resume: $(cat "$tmp/out") (expected $((16 - done_before)) run, $done_before reused)"
same "$tmp/kref/results.csv" "$tmp/k/results.csv" "killed + resumed: identical results.csv"
left=$(find "$tmp/k" -name '.*.tmp' | sed "s|$tmp/k/||")
[ "$left" = "cases/${15}/.summary.json.$live.3333333333333333.tmp" ] &&
    ok "resume removed the dead writers' temporaries ($((ntemps_before - 1)) planted + any of the kill), kept the live one" ||
    bad "temporaries after resume: $left"
grep -q "removed [0-9]* stale temporaries" "$tmp/out" && ok "resume says it removed them" || bad "no removal line: $(cat "$tmp/out")"
kill "$live" 2>/dev/null
wait "$live" 2>/dev/null
rm -f "$tmp/k/cases/${15}/.summary.json.$live.3333333333333333.tmp"

# ---- a changed tyre file invalidates exactly the cases that use it
mkdir -p "$tmp/ty"
cp assets/tyres/PacejkaBook_Defaults.tir "$tmp/ty/a.tir"
cp assets/tyres/PacejkaBook_Defaults.tir "$tmp/ty/b.tir"
scale_pdy1() { # multiplies PDY1 of a .tir file
    python3 - "$1" "$2" <<'PY'
import re, sys
p, f = sys.argv[1], float(sys.argv[2])
s = open(p).read()
s2 = re.sub(r'(?m)^(PDY1\s*=\s*)([-0-9.eE+]+)', lambda m: m.group(1) + repr(float(m.group(2)) * f), s, count=1)
assert s2 != s
open(p, 'w').write(s2)
PY
}
scale_pdy1 "$tmp/ty/b.tir" 0.95
sed "s|^tyre: .*|tyre: a.tir|; s|file: ../../../scenes|file: $src/scenes|" "$base" >"$tmp/ty/base.yaml"
cat >"$tmp/ty.yaml" <<EOF
base: ty/base.yaml
vary:
  tyre.file: [a.tir, b.tir]
  vehicle.ks_scale: [0.6, 1.0, 1.4]
EOF
run 0 "$RR" sweep "$tmp/ty.yaml" -o "$tmp/tyo" --quiet
run 0 "$RR" sweep "$tmp/ty.yaml" -o "$tmp/tyo" --resume
[ "$(ran)" = "0 6" ] && ok "resume with nothing changed recomputes nothing" || bad "resume unchanged: $(cat "$tmp/out")"
scale_pdy1 "$tmp/ty/b.tir" 0.9
run 0 "$RR" sweep "$tmp/ty.yaml" -o "$tmp/tyo" --resume
[ "$(ran)" = "3 3" ] && ok "changed b.tir: exactly its 3 cases recomputed" || bad "tyre change: $(cat "$tmp/out")"

# ---- a non-finite case is a row; the sweep goes on
cat >"$tmp/nf.yaml" <<EOF
base: $base
vary:
  tyre.scaling.LMUY: [1, 1e300] # a friction scale of 1e300: the forces overflow once it steers
EOF
run 0 "$RR" sweep "$tmp/nf.yaml" -o "$tmp/nf"
python3 - "$tmp/nf/results.csv" <<'EOF' && ok "non-finite case: status non_finite with its time, the other ok" || bad "non-finite row: $(cat "$tmp/nf/results.csv")"
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#')))
a, b = rows
assert a['status'] == 'ok', a
assert b['status'] == 'non_finite', b
assert 0 < float(b['t_end_s']) < 2.5 and 'non-finite state at t' in b['message'], b
EOF

# ---- a wheel too light for the step is refused before any case runs, naming the sweep line
cat >"$tmp/light.yaml" <<EOF
base: $base
vary:
  vehicle.mu: [42, 0.5] # 0.5 kg wheels: wheel hop far too fast for the 2 ms step
EOF
"$RR" sweep "$tmp/light.yaml" -o "$tmp/light" >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -q 'light.yaml:3: vehicle.mu: expected an unsprung mass of at least' "$tmp/out" &&
    ok "too light a wheel for the step: refused up front at its sweep line" ||
    bad "light wheel: $(cat "$tmp/out")"

# ---- budgets (--max-samples, --max-memory): every case checked before any runs
cat >"$tmp/budget.yaml" <<EOF
base: $base
vary:
  simulation.duration_s: [1, 3000] # cases 2 and 3: 3000 s at 0.5 ms output = 6000001 samples
  speed_kmh: [60, 70]
  simulation.output_dt_s: [0.0005]
  simulation.dt_s: [0.0005]
EOF
"$RR" sweep "$tmp/budget.yaml" -o "$tmp/bu" >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -q 'budget.yaml: case 2 (--set simulation.duration_s=3000 --set speed_kmh=60 --set simulation.output_dt_s=0.0005 --set simulation.dt_s=0.0005): the run would write 6000001 output samples .*more than the budget of 5000000; nothing was simulated (--max-samples N raises it' "$tmp/out" &&
    [ ! -e "$tmp/bu" ] && ok "--max-samples: the largest case refused up front by index and overrides, no directory made" ||
    bad "samples budget: $(cat "$tmp/out")"
"$RR" sweep "$tmp/budget.yaml" -o "$tmp/bu" --max-samples 6000001 --keep trajectories --jobs 2 >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -q 'case 2 (.*) is estimated to take 5.36 GiB of memory (6000001 samples of 60 channels, 2 trajectories held at once: 2 threads x 1), more than the budget of 4.00 GiB; nothing was started (--max-memory SIZE raises it' "$tmp/out" &&
    [ ! -e "$tmp/bu" ] && ok "--max-memory: kept trajectories on 2 threads refused up front" ||
    bad "memory budget: $(cat "$tmp/out")"
"$RR" sweep "$tmp/budget.yaml" -o "$tmp/bu" --max-samples 6000001 --keep trajectories --jobs 1 --max-memory 2G >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -q '2.68 GiB of memory (6000001 samples of 60 channels, 1 trajectory held at once: 1 thread x 1), more than the budget of 2.00 GiB' "$tmp/out" &&
    ok "--max-memory 2G: one thread's trajectory refused" || bad "memory budget 2G: $(cat "$tmp/out")"
run 2 "$RR" sweep "$tmp/budget.yaml" -o "$tmp/bu" --max-samples 0
grep -q -- '--max-samples: expected a whole number' "$tmp/err" && ok "--max-samples 0 is a bad value" || bad "--max-samples 0: $(cat "$tmp/err")"
run 0 "$RR" sweep "$tmp/budget.yaml" -o "$tmp/bu" --slurm --max-samples 6000001 --max-memory 8G --quiet
grep -q -- '--keep none --max-samples 6000001 --max-memory 8589934592 ' "$tmp/bu/slurm/sweep.sbatch" &&
    ok "--slurm passes raised budgets to the array tasks" || bad "slurm budgets: $(grep exec "$tmp/bu/slurm/sweep.sbatch")"

# ---- GNU parallel runs the shards
if command -v parallel >/dev/null; then
    parallel --will-cite "$RR" sweep "$tmp/grid.yaml" -o "$tmp/par" --shard {}/4 --jobs 1 --quiet ::: 0 1 2 3 &&
        "$RR" sweep merge "$tmp/par" >/dev/null || bad "parallel shards failed"
    same "$tmp/j1/results.csv" "$tmp/par/results.csv" "GNU parallel: 4 shards in one DIR merged: identical results.csv"
else
    echo "skip GNU parallel (not installed)"
fi

# ---- search: the fishhook amplitude of fishhook_suv's first two-wheel lift, vs a fine scan
cat >"$tmp/search.yaml" <<EOF
base: $src/scenes/fishhook_suv.yaml
vary:
  simulation.duration_s: [3]
search: {key: maneuver.amplitude_deg, from: 200, to: 300, tol: 0.5, criterion: two_wheel_lift}
EOF
cat >"$tmp/scan.yaml" <<EOF
base: $src/scenes/fishhook_suv.yaml
vary:
  simulation.duration_s: [3]
  maneuver.amplitude_deg: {from: 258, to: 266, step: 0.25}
metrics: [t_two_wheel_lift_s]
EOF
cat >"$tmp/none.yaml" <<EOF
base: $src/scenes/fishhook_suv.yaml
vary:
  simulation.duration_s: [3]
search: {key: maneuver.amplitude_deg, from: 100, to: 150, tol: 1, criterion: two_wheel_lift}
EOF
run 0 "$RR" sweep "$tmp/search.yaml" -o "$tmp/se" --quiet
run 0 "$RR" sweep "$tmp/scan.yaml" -o "$tmp/sc" --quiet
run 0 "$RR" sweep "$tmp/none.yaml" -o "$tmp/sn" --quiet
python3 - "$tmp/se/results.csv" "$tmp/sc/results.csv" "$tmp/sn/results.csv" <<'EOF' && ok "search threshold matches the fine scan to the tolerance; no sign change reported" || bad "search"
import csv, sys
def rows(p):
    return list(csv.DictReader(l for l in open(p) if not l.startswith('#')))
se, = rows(sys.argv[1])
T = float(se['threshold_maneuver.amplitude_deg'])
assert se['search_result'] == 'found', se
scan = rows(sys.argv[2])
first = next(i for i, r in enumerate(scan) if r['t_two_wheel_lift_s'] != '')
assert first > 0
s_hit = float(scan[first]['maneuver.amplitude_deg'])
s_prev = float(scan[first - 1]['maneuver.amplitude_deg'])
# monotonic from there on in the scan, so the search's assumption holds
assert all(r['t_two_wheel_lift_s'] != '' for r in scan[first:])
print('threshold', T, 'scan: no lift at', s_prev, 'lift at', s_hit)
assert s_prev < T <= s_hit + 0.5, (T, s_prev, s_hit)
assert se['t_two_wheel_lift_s'] != ''  # the row is the run at the threshold
sn, = rows(sys.argv[3])
assert sn['search_result'] == 'not_reached' and sn['threshold_maneuver.amplitude_deg'] == '', sn
assert sn['status'] == 'ok'
EOF

[ "$fail" -eq 0 ] && echo "PASS" || echo "FAILED"
exit "$fail"
