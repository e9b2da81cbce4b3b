#!/usr/bin/env bash
# test_shards.sh - one render split into frame ranges (ctest test_replay_shards, label replay):
# two shards, and three shards drawn out of order and two of them at once, merged by
# `rollreplay frames DIR --check` give the bytes of a single-process render (frames, frames.csv,
# frames.json, keyframes.png); `frames DIR --video` makes the video from them; a missing part,
# a missing frame, a duplicated index and a damaged frame are reported with exit 2; a shard
# refuses frames already in its own range only. 160x96, 21 frames.
# usage: test_shards.sh ROLLREPLAY_BINARY   (run from the source root)
set -u
RR="$1"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/rr-shards.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/../rr_test_lib.sh" # fail=0, ok, bad
export GALLIUM_DRIVER=llvmpipe
ARGS=(--size 160x96 --fps 10 --time 0:2 --quiet)
"$RR" simulate scenes/fishhook.yaml -o "$tmp/sim" --quiet --set simulation.duration_s=2.0 ||
    { echo "FAIL: simulate"; exit 1; }
T="$tmp/sim/trajectory.csv"
"$RR" render "$T" -o "$tmp/ref" "${ARGS[@]}" && [ -s "$tmp/ref/keyframes.png" ] ||
    { echo "FAIL: reference render (with its key frames)"; exit 1; }

same_as_ref() {
    local d="$1" what="$2" f
    diff -q <(cd "$tmp/ref/frames" && sha256sum ./*) <(cd "$d/frames" && sha256sum ./*) \
        >/dev/null || { bad "$what: frames differ"; return; }
    for f in frames.csv frames.json keyframes.png; do
        cmp -s "$tmp/ref/$f" "$d/$f" || { bad "$what: $f differs"; return; }
    done
    ok "$what: frames, frames.csv, frames.json, keyframes.png identical to one process"
}
check_frames() { # dir, expected status, stderr regex (frames DIR --check)
    "$RR" frames "$1" --check >"$tmp/out" 2>"$tmp/err"
    local st=$?
    if [ "$st" -eq "$2" ] && grep -Eq "$3" "$tmp/err" "$tmp/out"; then
        ok "frames --check: exit $st: $(cat "$tmp/err" "$tmp/out" | head -1 | cut -c1-110)"
    else
        bad "frames --check $1: exit $st, expected $2 and /$3/"; cat "$tmp/err" "$tmp/out"
    fi
}

# two shards
for i in 0 1; do "$RR" render "$T" -o "$tmp/two" "${ARGS[@]}" --shard "$i/2" || bad "shard $i/2"; done
[ ! -e "$tmp/two/frames.json" ] && ok "shards alone write no frames.json" || bad "frames.json early"
check_frames "$tmp/two" 0 '21 frames complete \(2 parts'
same_as_ref "$tmp/two" "2 shards"

# three shards out of order, 2 and 0 at the same time
"$RR" render "$T" -o "$tmp/three" "${ARGS[@]}" --shard 2/3 &
p2=$!
"$RR" render "$T" -o "$tmp/three" "${ARGS[@]}" --shard 0/3 || bad "shard 0/3"
wait "$p2" || bad "shard 2/3"
check_frames "$tmp/three" 2 'frames 7\.\.13 are missing'
"$RR" render "$T" -o "$tmp/three" "${ARGS[@]}" --shard 2/3 2>"$tmp/err"
[ $? -eq 2 ] && grep -q 'already holds frames of 14..20' "$tmp/err" &&
    ok "a shard refuses frames already in its own range" || bad "shard rerun not refused"
"$RR" render "$T" -o "$tmp/three" "${ARGS[@]}" --shard 1/3 || bad "shard 1/3"
check_frames "$tmp/three" 0 '21 frames complete \(3 parts'
same_as_ref "$tmp/three" "3 shards out of order"

# the video from the merged set
"$RR" frames "$tmp/three" --video "$tmp/three/v.mp4" --quiet || bad "frames --video"
nf=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
    -of csv=p=0 "$tmp/three/v.mp4")
[ "$nf" = 21 ] && ok "frames --video: 21 decoded frames" || bad "video has '$nf' frames"
grep -q "\"video\": \"$tmp/three/v.mp4\"" "$tmp/three/frames.json" && ok "frames.json names the video" ||
    bad "frames.json does not name the video"

# a missing frame, a damaged frame
rm "$tmp/two/frames/frame_000015.png"
check_frames "$tmp/two" 2 'frame 15 is missing'
"$RR" render "$T" -o "$tmp/two" "${ARGS[@]}" --shard 1/2 --resume || bad "resume of shard 1/2"
check_frames "$tmp/two" 0 'complete'
printf '\377' | dd of="$tmp/two/frames/frame_000004.png" bs=1 seek=300 conv=notrunc 2>/dev/null
check_frames "$tmp/two" 2 'frame 4: SHA-256 .* differs from its record'

# a duplicated index: two ranges that overlap (frame 10 drawn by both)
"$RR" render "$T" -o "$tmp/dup" "${ARGS[@]}" --frames 0:10 || bad "frames 0:10"
rm "$tmp/dup/frames/frame_000010.png"
"$RR" render "$T" -o "$tmp/dup" "${ARGS[@]}" --frames 10:20 || bad "frames 10:20"
check_frames "$tmp/dup" 2 'frame 10 is drawn twice'

# not a frames directory; a video with a shard
check_frames "$tmp/sim" 2 'no journal'
"$RR" render "$T" -o "$tmp/v" "${ARGS[@]}" --shard 0/2 --video "$tmp/v.mp4" 2>"$tmp/err"
[ $? -eq 2 ] && grep -q 'a video needs every frame' "$tmp/err" && ok "--video with --shard refused" ||
    bad "--video with --shard accepted"

[ "$fail" -eq 0 ] && echo "PASS" || echo "FAILED"
exit "$fail"
