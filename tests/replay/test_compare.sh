#!/usr/bin/env bash
# test_compare.sh - comparisons that mean what they say (ctest test_replay_compare, label
# compare): a run against frames without a trajectory, empty directories, a trajectory without
# rows, renders at 10 and 5 fps and of different sizes are errors (exit 2) that say why; with
# --allow-settings-change the 10 and 5 fps renders are paired by trajectory time; renders of the
# same settings compare index by index as before (0 identical, 1 different, each differing frame
# with its time, units as m/s², N·m, the channel list only with --verbose); a reused DIFFDIR
# holds only the new report, and a directory that is not a report is not replaced.
# usage: test_compare.sh ROLLREPLAY_BINARY   (run from the source root)
set -u
RR="$1"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/rr-compare.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail=0
export GALLIUM_DRIVER=llvmpipe
check() { # what, expected status, regex on stdout+stderr, command...
    local what="$1" want="$2" re="$3"
    shift 3
    "$@" >"$tmp/out" 2>&1
    local got=$?
    if [ "$got" -ne "$want" ]; then
        echo "FAIL: $what: exit $got, expected $want"; cat "$tmp/out"; fail=1
    elif ! grep -Eq "$re" "$tmp/out"; then
        echo "FAIL: $what: output does not match /$re/"; cat "$tmp/out"; fail=1
    else
        echo "ok   $what: exit $got: $(grep -E "$re" "$tmp/out" | head -1 | cut -c1-120)"
    fi
}
R=(--size 160x96 --time 0:1 --no-keyframes --quiet)
"$RR" run scenes/fishhook.yaml -o "$tmp/a" "${R[@]}" --fps 10 --set simulation.duration_s=1.2 &&
"$RR" run scenes/fishhook.yaml -o "$tmp/b" "${R[@]}" --fps 10 --set simulation.duration_s=1.2 &&
"$RR" run scenes/fishhook.yaml -o "$tmp/c" "${R[@]}" --fps 10 --set simulation.duration_s=1.2 \
    --set speed_kmh=80 &&
"$RR" render "$tmp/a/trajectory.csv" -o "$tmp/frames_only" "${R[@]}" --fps 10 &&
"$RR" render "$tmp/a/trajectory.csv" -o "$tmp/fps5" "${R[@]}" --fps 5 &&
"$RR" render "$tmp/a/trajectory.csv" -o "$tmp/small" "${R[@]}" --fps 10 --size 128x72 ||
    { echo "FAIL: setting up the runs"; exit 1; }
mkdir -p "$tmp/empty1" "$tmp/empty2"

check "run against frames without a trajectory" 2 'holds no trajectory: nothing to compare' \
    "$RR" compare "$tmp/a" "$tmp/frames_only"
check "two empty directories" 2 'nothing compared' "$RR" compare "$tmp/empty1" "$tmp/empty2"
check "10 against 5 fps" 2 'different settings: fps 10 \(A\) vs 5 \(B\)' \
    "$RR" compare "$tmp/frames_only" "$tmp/fps5"
check "10 against 5 fps, paired by time" 0 'paired by trajectory time .*: 6 pairs; 5 frames of A' \
    "$RR" compare "$tmp/frames_only" "$tmp/fps5" --allow-settings-change
check "different sizes" 2 'size 160x96 \(A\) vs 128x72 \(B\)' \
    "$RR" compare "$tmp/frames_only" "$tmp/small"
cp -r "$tmp/b" "$tmp/norows"
grep -v '^[0-9-]' "$tmp/b/trajectory.csv" >"$tmp/norows/trajectory.csv"
check "a trajectory without rows" 2 'trajectory' "$RR" compare "$tmp/a" "$tmp/norows"

# same settings: as before
check "identical runs" 0 'compare: within tolerance' "$RR" compare "$tmp/a" "$tmp/b"
check "frames of identical renders by index" 0 'frames: 11 compared: 11 within tolerance' \
    "$RR" compare "$tmp/a/frames" "$tmp/frames_only/frames"
check "changed physics" 1 'compare: physics changed' "$RR" compare "$tmp/a" "$tmp/c"
grep -q 'frame_000010.png  t = 1.000 s' "$tmp/out" && echo "ok   differing frames listed with their time" ||
    { echo "FAIL: no frame time"; fail=1; }
short=$(grep -c 'max |A-B|' "$tmp/out")
grep -q 'more channels out of tolerance (--verbose' "$tmp/out" || { echo "FAIL: no --verbose hint"; fail=1; }
"$RR" compare "$tmp/a" "$tmp/c" --verbose >"$tmp/out" 2>&1
long=$(grep -c 'max |A-B|' "$tmp/out")
grep -q 'm/s²' "$tmp/out" && grep -q 'N·m' "$tmp/out" && grep -q 'm²/s²' "$tmp/out" &&
    ! grep -Eq ' (mps2|nm|m2ps2|radps)[ ;)]' "$tmp/out" &&
    echo "ok   units as m/s², N·m, m²/s², rad/s" || { echo "FAIL: units"; fail=1; }
[ "$short" -le 6 ] && [ "$long" -gt "$short" ] &&
    echo "ok   channel list: $short lines, $long with --verbose" || { echo "FAIL: $short / $long lines"; fail=1; }

# a reused report directory holds only the new report
"$RR" compare "$tmp/a" "$tmp/c" -o "$tmp/diff" >/dev/null 2>&1
n1=$(ls "$tmp/diff/img" 2>/dev/null | wc -l)
check "an earlier report refused without --force" 2 'report.json: already exists \(an earlier report\); use --force' \
    "$RR" compare "$tmp/a" "$tmp/b" -o "$tmp/diff"
"$RR" compare "$tmp/a" "$tmp/b" -o "$tmp/diff" --force >/dev/null 2>&1
n2=$(ls "$tmp/diff/img" 2>/dev/null | wc -l)
[ "$n1" -gt 0 ] && [ "$n2" -eq 0 ] && grep -q '"exit_status": 0' "$tmp/diff/report.json" &&
    echo "ok   reused DIFFDIR: $n1 images of the first report gone, only the new report there" ||
    { echo "FAIL: DIFFDIR after reuse holds $n2 images (first report $n1)"; fail=1; }
ls -d "$tmp"/diff.* >/dev/null 2>&1 && { echo "FAIL: temporary report directories left"; fail=1; }
mkdir -p "$tmp/notareport" && echo keep >"$tmp/notareport/notes.txt"
check "DIFFDIR with other files refused" 2 'not a compare report' \
    "$RR" compare "$tmp/a" "$tmp/b" -o "$tmp/notareport"
[ -e "$tmp/notareport/notes.txt" ] || { echo "FAIL: a directory that is not a report was touched"; fail=1; }

[ "$fail" -eq 0 ] && echo "PASS" || echo "FAILED"
exit "$fail"
