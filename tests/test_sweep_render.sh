#!/usr/bin/env bash
# test_sweep_render.sh - what is made from a finished sweep, as a user runs it:
#  - `figures DIR` on a sweep directory: the metric figures and the min-RCF map, listed in
#    FIGURES.md, in every format asked for;
#  - `sweep render DIR --cases boundary:N|worst:N|I,J`: the chosen cases (the same ones a
#    direct ranking of results.csv picks) drawn as one grid, frames.json naming the sweep and
#    the case hashes; a case without a kept trajectory is simulated again and its trajectory has
#    the bytes of `simulate BASE --set ...`; a kept one is drawn from the sweep's own file;
#  - a base scene changed after the sweep is refused (the input hash differs), bad selections
#    name --cases;
#  - commands that draw nothing load neither the GL stack nor assimp (LD_DEBUG=files), the
#    sweep render does (the check sees them when they are there).
# usage: test_sweep_render.sh ROLLREPLAY_BINARY   (run from the source root)
set -u
RR=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
src=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/rr_test_lib.sh"
# the base scene, a copy with absolute paths (changed later)
sed "s|file: ../../../scenes|file: $src/scenes|; s|^tyre: ../../..|tyre: $src|" \
    tests/data/sweep/short.yaml >"$tmp/base.yaml"
cat >"$tmp/s.yaml" <<EOF
name: tiny
base: $tmp/base.yaml
vary:
  maneuver.amplitude_deg: [150, 270]
  speed_kmh: [50, 75]
EOF
tiles="--size 96x54 --fps 4 --msaa 0 --no-shadows --quiet"

# ---- figures of the sweep
run 0 "$RR" sweep "$tmp/s.yaml" -o "$tmp/s" --quiet
run 0 "$RR" figures "$tmp/s" -f png,pdf --quiet
for f in min_rcf_map_maneuver.amplitude_deg_speed_kmh min_rcf_vs_maneuver.amplitude_deg; do
    if [ -s "$tmp/s/figures/$f.png" ] && [ -s "$tmp/s/figures/$f.pdf" ] &&
        grep -q "\`$f\`" "$tmp/s/figures/FIGURES.md"; then
        ok "figures: $f (png, pdf, in FIGURES.md)"
    else
        bad "figures: $f missing"; ls "$tmp/s/figures"
    fi
done
run 2 "$RR" figures "$tmp/s" -f png --quiet
grep -q "FIGURES.md: already exists" "$tmp/err" && ok "figures again: refused without --force" || bad "figures again: $(cat "$tmp/err")"
run 0 "$RR" figures "$tmp/s" -f png --quiet --force
run 2 "$RR" figures "$tmp/s" "$tmp/s"
grep -q "one sweep directory" "$tmp/err" && ok "figures: two sweep directories refused" || bad "figures: $(cat "$tmp/err")"

# ---- sweep render: boundary cases, simulated again
run 0 "$RR" sweep render "$tmp/s" --cases boundary:2 $tiles
python3 - "$tmp/s" <<'EOF' && ok "render boundary:2: the cases closest to RCF = 0, frames.json names sweep and hashes" || bad "render boundary:2"
import csv, json, sys
d = sys.argv[1]
rows = [r for r in csv.reader(l for l in open(d + '/results.csv') if not l.startswith('#'))]
head, rows = rows[0], rows[1:]
ir, ih, im = head.index('index'), head.index('input_hash'), head.index('min_rcf')
want = sorted(rows, key=lambda r: (abs(float(r[im])), int(r[ir])))[:2]
fj = json.load(open(d + '/render/frames.json'))
sw = json.load(open(d + '/sweep.json'))
assert fj['sweep']['name'] == 'tiny' and fj['sweep']['cases'] == 'boundary:2', fj['sweep']
assert fj['sweep']['spec_sha256'] == sw['sweep']['sha256']
got = [(r['case']['index'], r['case']['input_hash'], r['case']['trajectory']) for r in fj['runs']]
assert got == [(int(r[ir]), r[ih], 'simulated again') for r in want], (got, want)
assert all(r['label'].startswith('#%d ' % i) for r, (i, _, _) in zip(fj['runs'], got))
g = json.load(open(d + '/render/grid.json'))
import os
n = len(os.listdir(d + '/render/frames'))
assert fj['count'] == g['count'] == n > 1, (fj['count'], n)
EOF
# the trajectory simulated again has simulate's bytes
python3 - "$tmp/s" >"$tmp/ov" <<'EOF'
import json, sys
fj = json.load(open(sys.argv[1] + '/render/frames.json'))
sw = json.load(open(sys.argv[1] + '/sweep.json'))
c = fj['runs'][0]['case']
print(c['input_hash'], *sw['cases'][c['index']]['overrides'])
EOF
read -r h ov1 ov2 <"$tmp/ov"
run 0 "$RR" simulate "$tmp/base.yaml" --set "$ov1" --set "$ov2" -o "$tmp/direct" --quiet
cmp -s "$tmp/direct/trajectory.csv" "$tmp/s/render/cases/$h/trajectory.csv" &&
    ok "the case simulated again has the bytes of simulate --set $ov1 --set $ov2" ||
    bad "re-simulated trajectory differs from simulate's"
# frames exist already: refused without --force
run 2 "$RR" sweep render "$tmp/s" --cases boundary:2 $tiles
run 0 "$RR" sweep render "$tmp/s" --cases worst:1 -o "$tmp/w" $tiles
python3 -c "
import json, sys
fj = json.load(open('$tmp/w/frames.json'))
assert len(fj['runs']) == 1 and fj['sweep']['cases'] == 'worst:1'
" && ok "render worst:1" || bad "render worst:1"

# ---- kept trajectories are drawn from the sweep itself
run 0 "$RR" sweep "$tmp/s.yaml" -o "$tmp/k" --keep trajectories --quiet
run 0 "$RR" sweep render "$tmp/k" --cases 3,0 $tiles
python3 -c "
import json
fj = json.load(open('$tmp/k/render/frames.json'))
assert [r['case']['index'] for r in fj['runs']] == [3, 0]
assert all(r['case']['trajectory'] == 'kept' and '/k/cases/' in r['trajectory'] for r in fj['runs'])
" && [ ! -e "$tmp/k/render/cases" ] && ok "render 3,0: kept trajectories, in that order" || bad "render 3,0"

# ---- bad selections; a base scene changed since the sweep
run 2 "$RR" sweep render "$tmp/s" --cases worst:0 -o "$tmp/x" $tiles
grep -q -- "--cases" "$tmp/err" && ok "worst:0 refused naming --cases" || bad "worst:0: $(cat "$tmp/err")"
run 2 "$RR" sweep render "$tmp/s" --cases 1,7 -o "$tmp/x" $tiles
grep -q "case 7" "$tmp/err" && ok "a case index that does not exist is named" || bad "case 7: $(cat "$tmp/err")"
sed -i 's/^speed_kmh: 75/speed_kmh: 76/; s/start_s: 0.5/start_s: 0.6/' "$tmp/base.yaml"
run 2 "$RR" sweep render "$tmp/s" --cases 0 -o "$tmp/x" $tiles
grep -q "inputs changed since the sweep ran" "$tmp/err" && ok "changed base scene: refused (input hash)" ||
    bad "changed base: $(cat "$tmp/err")"
[ ! -e "$tmp/x/frames" ] && ok "nothing drawn for the refused render" || bad "frames left by a refused render"

# ---- start-up: what each command loads (LD_DEBUG=files lists every library opened)
gl_libs() { LD_DEBUG=files "$@" 2>&1 >/dev/null | grep -Eo 'lib(OSMesa|LLVM|EGL|GLX|assimp)[^ /]*\.so[^ ]*' | sort -u | tr '\n' ' '; }
for cmd in "--version" "simulate $tmp/base.yaml --set simulation.duration_s=0.1 -o $tmp/st --quiet" \
    "figures $tmp/s -f svg -o $tmp/f2 --quiet"; do
    # shellcheck disable=SC2086
    l=$(gl_libs "$RR" $cmd)
    [ -z "$l" ] && ok "rollreplay ${cmd%% *}: no GL stack, no assimp at start-up" || bad "rollreplay ${cmd%% *} loads $l"
done
# shellcheck disable=SC2086
l=$(gl_libs "$RR" sweep render "$tmp/k" --cases 0 -o "$tmp/r2" $tiles)
case "$l" in *libOSMesa*libassimp*|*libassimp*libOSMesa*) ok "sweep render loads them when it draws: $l" ;;
*) bad "sweep render loads: '$l'" ;; esac

[ "$fail" -eq 0 ] && echo "test_sweep_render: all passed"
exit "$fail"
