#!/usr/bin/env bash
# test_resume.sh - renders that survive interruption, as a user meets them (ctest
# test_replay_resume, label replay). A 160x96 render of 21 frames of the default scene is the
# reference; then:
#   SIGINT during the first frame, SIGTERM mid-run, SIGINT while ffmpeg finishes the video:
#     exit 130 / 143, the "interrupted after N/M frames; resume with: ... --resume" message, no
#     *.tmp.* file left, frames.json "complete": false; --resume then gives the reference's
#     bytes (frames, frames.csv, frames.json) and a video of 21 decoded frames
#   SIGKILL mid-run: a second renderer on the directory is refused (lock, naming the pid) while
#     the first lives (held with SIGSTOP); after the kill the lock is free and --resume gives
#     the reference's bytes
#   a truncated and a flipped-byte frame are found and drawn again
#   a changed scene file, changed --set overrides, a changed tyre file under the same scene file
#     and a changed trajectory are refused, naming what changed
#   a grid interrupted by SIGINT and resumed gives the bytes of an uninterrupted grid
# usage: test_resume.sh ROLLREPLAY_BINARY   (run from the source root)
set -u
RR="$1"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/rr-resume.XXXXXX")
pids=""
cleanup() {
    for p in $pids; do kill -KILL "$p" 2>/dev/null; done
    rm -rf "$tmp"
}
trap cleanup EXIT
. "$(dirname "$0")/../rr_test_lib.sh" # fail=0, ok, bad
export GALLIUM_DRIVER=llvmpipe

ARGS=(--size 160x96 --fps 10 --time 0:2 --no-keyframes)
"$RR" simulate scenes/fishhook.yaml -o "$tmp/sim" --quiet --set simulation.duration_s=2.5 ||
    { echo "FAIL: simulate"; exit 1; }
T="$tmp/sim/trajectory.csv"
"$RR" render "$T" -o "$tmp/ref" "${ARGS[@]}" --quiet || { echo "FAIL: reference render"; exit 1; }
n=$(ls "$tmp/ref/frames" | wc -l)
[ "$n" -eq 21 ] && ok "reference: 21 frames" || bad "reference has $n frames"

same_as_ref() { # DIR, what: frames, frames.csv and frames.json byte for byte ("video" aside)
    local d="$1" what="$2"
    if ! diff -q <(cd "$tmp/ref/frames" && sha256sum ./*) <(cd "$d/frames" && sha256sum ./*) \
        >/dev/null; then
        bad "$what: frames differ from the reference"
    elif ! cmp -s "$tmp/ref/frames.csv" "$d/frames.csv"; then
        bad "$what: frames.csv differs"
    elif ! diff -q <(grep -v '"video"' "$tmp/ref/frames.json") \
        <(grep -v '"video"' "$d/frames.json") >/dev/null; then
        bad "$what: frames.json differs"; diff "$tmp/ref/frames.json" "$d/frames.json" | head
    else
        ok "$what: frames, frames.csv, frames.json identical to the uninterrupted render"
    fi
}
no_temps() { # DIR...
    local left
    # the safe-write temporaries (.NAME.<hex>.tmp) and the older NAME.tmp.<pid>
    left=$(find "$@" \( -name '*.tmp.*' -o -name '*.tmp' \) 2>/dev/null)
    [ -z "$left" ] && ok "no temporary files left" || bad "temporaries left: $left"
}
records() { cat "$1"/journal/*.log 2>/dev/null | wc -l; }
wait_for() { # condition (a command), timeout in tenths of a second
    local k=0
    until eval "$1"; do
        k=$((k + 1))
        [ "$k" -lt "$2" ] || return 1
        sleep 0.1
    done
}
frames_decoded() {
    ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
        -of csv=p=0 "$1" 2>/dev/null
}

# interrupt a render with signal SIG once condition COND holds; expect exit STATUS
interrupt() { # name, signal, status, condition, extra args...
    local name="$1" sig="$2" want="$3" cond="$4"
    shift 4
    local d="$tmp/$name"
    mkdir -p "$d" # the video goes into an existing directory
    "$RR" render "$T" -o "$d" "${ARGS[@]}" --video "$d/v.mp4" "$@" 2>"$tmp/$name.err" &
    local p=$!
    pids="$pids $p"
    if ! wait_for "$cond" 600; then bad "$name: condition '$cond' never held"; cat "$tmp/$name.err"; fi
    kill "-$sig" "$p"
    wait "$p"
    local got=$?
    [ "$got" -eq "$want" ] && ok "$name: exit $got" || { bad "$name: exit $got, expected $want"; cat "$tmp/$name.err"; }
    grep -Eq 'interrupted after [0-9]+/21 frames; resume with: rollreplay render .* --resume' \
        "$tmp/$name.err" && ok "$name: message with the resume command" ||
        { bad "$name: no resume message"; cat "$tmp/$name.err"; }
    no_temps "$d"
    [ ! -e "$d/v.mp4" ] && ok "$name: no half-made video" || bad "$name: video left behind"
    grep -q '"complete": false' "$d/frames.json" && ok "$name: frames.json complete: false" ||
        bad "$name: frames.json does not say complete: false"
    # the resume command as printed (the test's paths hold no spaces)
    local cmd
    cmd=$(sed -n 's/.*resume with: rollreplay //p' "$tmp/$name.err")
    # shellcheck disable=SC2086
    "$RR" $cmd --quiet && ok "$name: --resume" || bad "$name: --resume failed"
    same_as_ref "$d" "$name resumed"
    local nf
    nf=$(frames_decoded "$d/v.mp4")
    [ "$nf" = 21 ] && ok "$name: video of 21 decoded frames" || bad "$name: video has '$nf' frames"
    grep -q '"complete": true' "$d/frames.json" || bad "$name: frames.json not complete"
}

interrupt sigint_first_frame INT 130 "grep -q 'rendering 21 frames' '$tmp/sigint_first_frame.err'"
interrupt sigterm_mid_run TERM 143 "[ \$(records '$tmp/sigterm_mid_run') -ge 5 ]"
# ffmpeg "finishing": a wrapper that runs ffmpeg, marks that it is done and takes its time
cat >"$tmp/slow-ffmpeg" <<EOS
#!/bin/sh
ffmpeg "\$@"; rc=\$?
touch "$tmp/ffmpeg-done"
sleep 1
exit \$rc
EOS
chmod +x "$tmp/slow-ffmpeg"
RR_FFMPEG="$tmp/slow-ffmpeg" interrupt sigint_ffmpeg_finish INT 130 "[ -e '$tmp/ffmpeg-done' ]"

# SIGKILL: nothing runs, the disk has to be enough
d="$tmp/kill"
"$RR" render "$T" -o "$d" "${ARGS[@]}" --quiet 2>/dev/null &
p=$!
pids="$pids $p"
wait_for "[ \$(records '$d') -ge 6 ]" 600 || bad "kill: no progress"
kill -STOP "$p" # held mid-run (a stopped process keeps its lock), so the timing cannot race
"$RR" render "$T" -o "$d" "${ARGS[@]}" --quiet --resume 2>"$tmp/lock.err"
st=$?
[ "$st" -eq 2 ] && grep -q "another rollreplay (pid $p) is drawing frames 0..20" "$tmp/lock.err" &&
    ok "second renderer on a locked directory refused, naming pid $p" ||
    { bad "second renderer: status $st"; cat "$tmp/lock.err"; }
kill -KILL "$p"
wait "$p" 2>/dev/null
"$RR" render "$T" -o "$d" "${ARGS[@]}" --quiet 2>"$tmp/refuse.err"
[ $? -eq 2 ] && grep -q 'already holds frames; use --resume' "$tmp/refuse.err" &&
    ok "after SIGKILL: a plain rerun is refused, pointing to --resume" || bad "plain rerun not refused"
"$RR" render "$T" -o "$d" "${ARGS[@]}" --quiet --resume && ok "after SIGKILL: lock free, --resume ran" ||
    bad "--resume after SIGKILL failed"
same_as_ref "$d" "SIGKILL + resume"
no_temps "$d"

# damaged frames: one truncated, one with a flipped byte
truncate -s 200 "$d/frames/frame_000003.png"
printf '\377' | dd of="$d/frames/frame_000011.png" bs=1 seek=300 conv=notrunc 2>/dev/null
"$RR" render "$T" -o "$d" "${ARGS[@]}" --resume >"$tmp/dmg.out" 2>&1
grep -q '19 frames kept .*, 2 damaged or unrecorded drawn again' "$tmp/dmg.out" &&
    ok "a truncated and a flipped-byte frame detected and drawn again" ||
    { bad "damaged frames not found"; cat "$tmp/dmg.out"; }
same_as_ref "$d" "damaged + resume"

# a changed trajectory is refused, naming it
awk -F, -v OFS=, '/^[0-9-]/ { k++; if (k == 5) $2 = "0.5" } { print }' "$T" >"$tmp/changed.csv"
cmp -s "$T" "$tmp/changed.csv" && bad "test setup: the trajectory copy did not change"
cp "$tmp/changed.csv" "$T.new" && mv "$T" "$T.orig" && mv "$T.new" "$T"
"$RR" render "$T" -o "$d" "${ARGS[@]}" --resume 2>"$tmp/traj.err"
[ $? -eq 2 ] && grep -q 'other settings: trajectory_sha256' "$tmp/traj.err" &&
    ok "changed trajectory refused: $(cut -c1-120 "$tmp/traj.err")" || { bad "changed trajectory"; cat "$tmp/traj.err"; }
mv "$T.orig" "$T"

# a changed scene: run with a scene file (absolute paths inside), then change it
cp assets/tyres/PacejkaBook_Defaults.tir "$tmp/tyre.tir"
sed -e "s#file: vehicles/#file: $PWD/scenes/vehicles/#" -e "s#tyre: .*#tyre: $tmp/tyre.tir#" \
    scenes/fishhook.yaml >"$tmp/scene.yaml"
RUN=(--size 160x96 --fps 10 --time 0:1 --no-keyframes --quiet)
"$RR" run "$tmp/scene.yaml" -o "$tmp/run" "${RUN[@]}" --set simulation.duration_s=1.2 ||
    bad "run of the scene copy"
"$RR" run "$tmp/scene.yaml" -o "$tmp/run" "${RUN[@]}" --set simulation.duration_s=1.2 --resume &&
    ok "run --resume of a complete render: nothing to draw" || bad "run --resume of a complete render"
"$RR" run "$tmp/scene.yaml" -o "$tmp/run" "${RUN[@]}" --set simulation.duration_s=1.3 --resume \
    2>"$tmp/set.err"
[ $? -eq 2 ] && grep -q 'scene_overrides' "$tmp/set.err" && ok "changed --set refused" ||
    { bad "changed --set"; cat "$tmp/set.err"; }
# the tyre file changed under an unchanged scene file: the trajectory on disk is stale
cp "$tmp/tyre.tir" "$tmp/tyre.orig"
sed -i 's/^\(PDY1 *= *\)\([0-9.]*\)/\11.1/' "$tmp/tyre.tir"
cmp -s "$tmp/tyre.tir" "$tmp/tyre.orig" && bad "test setup: PDY1 not changed"
"$RR" run "$tmp/scene.yaml" -o "$tmp/run" "${RUN[@]}" --set simulation.duration_s=1.2 --resume \
    2>"$tmp/tir.err"
[ $? -eq 2 ] && grep -q 'scene_inputs_sha256' "$tmp/tir.err" && ! grep -q 'scene_sha256' "$tmp/tir.err" &&
    ok "changed tyre file under the same scene file refused" || { bad "changed tyre file"; cat "$tmp/tir.err"; }
cp "$tmp/tyre.orig" "$tmp/tyre.tir"
sed -i 's/^description: .*/description: "changed"/' "$tmp/scene.yaml"
"$RR" run "$tmp/scene.yaml" -o "$tmp/run" "${RUN[@]}" --set simulation.duration_s=1.2 --resume \
    2>"$tmp/scene.err"
[ $? -eq 2 ] && grep -q 'scene_sha256' "$tmp/scene.err" && ok "changed scene file refused" ||
    { bad "changed scene"; cat "$tmp/scene.err"; }

# a grid: SIGINT mid-run (held with SIGSTOP at 3 records, so it cannot finish first), then the
# printed --resume gives the bytes of an uninterrupted grid
G=(--cols 2 --size 160x96 --fps 30 --time 0:2)
"$RR" simulate scenes/fishhook_suv.yaml -o "$tmp/sim2" --quiet --set simulation.duration_s=2.5 &&
    "$RR" grid "$tmp/sim" "$tmp/sim2" -o "$tmp/gref" "${G[@]}" --quiet || bad "reference grid"
g="$tmp/grid"
mkdir -p "$g"
"$RR" grid "$tmp/sim" "$tmp/sim2" -o "$g" "${G[@]}" --video "$g/g.mp4" 2>"$tmp/grid.err" >/dev/null &
p=$!
pids="$pids $p"
wait_for "[ \$(records '$g') -ge 3 ]" 600 || bad "grid: no progress"
kill -STOP "$p"
kill -INT "$p"
kill -CONT "$p"
wait "$p"
st=$?
[ "$st" -eq 130 ] && grep -Eq 'interrupted after [0-9]+/61 frames; resume with: rollreplay grid .* --resume' \
    "$tmp/grid.err" && ok "grid: SIGINT exits 130 with the resume command" ||
    { bad "grid: SIGINT status $st"; cat "$tmp/grid.err"; }
no_temps "$g"
[ ! -e "$g/g.mp4" ] && grep -q '"complete": false' "$g/grid.json" &&
    ok "grid: no half-made video, grid.json complete: false" || bad "grid: video or grid.json"
cmd=$(sed -n 's/.*resume with: rollreplay //p' "$tmp/grid.err")
# shellcheck disable=SC2086
"$RR" $cmd --quiet && ok "grid: --resume" || bad "grid: --resume failed"
if diff -q <(cd "$tmp/gref/frames" && sha256sum ./*) <(cd "$g/frames" && sha256sum ./*) >/dev/null &&
    cmp -s "$tmp/gref/frames.csv" "$g/frames.csv" &&
    diff -q <(grep -v '"video"' "$tmp/gref/grid.json") <(grep -v '"video"' "$g/grid.json") >/dev/null; then
    ok "grid resumed: frames, frames.csv, grid.json identical to the uninterrupted grid"
else
    bad "grid resumed differs from the uninterrupted grid"
fi
[ "$(frames_decoded "$g/g.mp4")" = 61 ] && ok "grid: video of 61 decoded frames" || bad "grid video"
"$RR" grid "$tmp/sim" "$tmp/sim2" -o "$g" "${G[@]}" --labels a,b --resume --quiet 2>"$tmp/grid2.err"
[ $? -eq 2 ] && grep -q 'other settings: runs' "$tmp/grid2.err" && ok "grid: other labels refused on --resume" ||
    { bad "grid: changed labels"; cat "$tmp/grid2.err"; }

[ "$fail" -eq 0 ] && echo "PASS" || echo "FAILED"
exit "$fail"
