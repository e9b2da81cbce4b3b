#!/usr/bin/env bash
# test_slurm.sh - render --slurm 3 --submit on the private 3-node Slurm cluster
# (tests/slurm/cluster.sh, started and stopped by pid): the array's three shards and the
# dependent assemble job (frames --check, the video) give the frames, frames.csv and frames.json
# of a single-process render and a video of every frame. ctest test_replay_slurm, label slurm;
# exit 77 (skip) where the cluster cannot run. 160x96, 21 frames.
# usage: test_slurm.sh ROLLREPLAY_BINARY   (run from the source root)
set -u
RR="$1"
here=$(cd "$(dirname "$0")/../slurm" && pwd)
export GALLIUM_DRIVER=llvmpipe
. "$here/cluster_lib.sh"
rr_cluster_up rr-slurm-render
tmp=$work
fail=0
ARGS=(--size 160x96 --fps 10 --time 0:2 --quiet)
"$RR" simulate scenes/fishhook.yaml -o "$tmp/sim" --quiet --set simulation.duration_s=2.0 &&
    "$RR" render "$tmp/sim/trajectory.csv" -o "$tmp/ref" "${ARGS[@]}" ||
    { echo "FAIL: reference render"; exit 1; }
mkdir -p "$tmp/out"
"$RR" render "$tmp/sim/trajectory.csv" -o "$tmp/out" "${ARGS[@]}" --video "$tmp/out/v.mp4" \
    --slurm 3 --submit --partition debug --time-limit 00:10:00 >"$tmp/submit.txt" 2>&1 ||
    { echo "FAIL: --slurm --submit"; cat "$tmp/submit.txt"; exit 1; }
cat "$tmp/submit.txt"
for s in frames assemble; do
    grep -qx '#SBATCH --partition=debug' "$tmp/out/slurm/$s.sbatch" &&
        grep -qx '#SBATCH --time=00:10:00' "$tmp/out/slurm/$s.sbatch" &&
        echo "ok   $s.sbatch: --partition and --time-limit" ||
        { echo "FAIL: $s.sbatch lacks the partition / time limit"; fail=1; }
done
jobs=$(sed -n 's/.*submitted array job \([0-9]*\), assemble job \([0-9]*\).*/\1 \2/p' "$tmp/submit.txt")
[ -n "$jobs" ] || { echo "FAIL: no job ids"; exit 1; }
# shellcheck disable=SC2086
rr_cluster_wait $jobs || { echo "FAIL: jobs did not complete"; cat "$tmp"/out/slurm/*.log; fail=1; }
n=$(ls "$tmp"/out/slurm/shard_*.log 2>/dev/null | wc -l)
[ "$n" -eq 3 ] && echo "ok   3 array tasks ran" || { echo "FAIL: $n shard logs"; fail=1; }
if diff -q <(cd "$tmp/ref/frames" && sha256sum ./*) <(cd "$tmp/out/frames" && sha256sum ./*) >/dev/null &&
    cmp -s "$tmp/ref/frames.csv" "$tmp/out/frames.csv" &&
    diff -q <(grep -v '"video"' "$tmp/ref/frames.json") <(grep -v '"video"' "$tmp/out/frames.json") >/dev/null; then
    echo "ok   3 Slurm shards + assemble: frames, frames.csv, frames.json identical to one process"
else
    echo "FAIL: the Slurm render differs from one process"; fail=1
fi
nf=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
    -of csv=p=0 "$tmp/out/v.mp4" 2>/dev/null)
[ "$nf" = 21 ] && echo "ok   assemble job made the video: 21 frames" || { echo "FAIL: video '$nf'"; fail=1; }
bash "$here/cluster.sh" stop "$tmp/cluster"
[ "$fail" -eq 0 ] && echo "PASS" || echo "FAILED"
exit "$fail"
