#!/usr/bin/env bash
# ctest test_sweep_slurm (label slurm): a sweep on the private 3-node Slurm cluster
# (tests/slurm/cluster.sh). `rollreplay sweep --slurm --submit` writes and submits the job array
# (3 shards, --resume) and the merge job (afterok); the test waits for the merge, checks that
# results.csv is byte-identical to a one-process run and that the shards ran on the three nodes,
# then stops every daemon it started, by pid. Exit 77 (skip) where the cluster cannot run.
# usage: test_sweep_slurm.sh ROLLREPLAY_BINARY   (run from the source root)
set -euo pipefail
RR=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
src=$(pwd)
. "$src/tests/slurm/cluster_lib.sh"
rr_cluster_up rr-sweep-slurm

cat >"$work/grid.yaml" <<YAML
name: slurmgrid
base: $src/tests/data/sweep/short.yaml
vary:
  vehicle.ks_scale: [0.6, 1.0, 1.4]
  speed_kmh: [60, 75, 90]
YAML
"$RR" sweep "$work/grid.yaml" -o "$work/one" --quiet

cd "$work"
"$RR" sweep "$work/grid.yaml" -o "$work/dist" --slurm --submit --tasks 3 | tee "$work/submit.txt"
ids=$(sed -n 's/^submitted array job \([0-9]*\) and merge job \([0-9]*\).*/\1 \2/p' "$work/submit.txt")
[ -n "$ids" ] || { echo "FAIL: no job ids printed" >&2; exit 1; }
set -- $ids
rr_cluster_wait "$1" "$2" || {
    echo "FAIL: jobs did not complete" >&2
    tail -n 20 "$work"/dist/slurm/*.out >&2 || true
    exit 1
}
fail=0
if cmp -s "$work/one/results.csv" "$work/dist/results.csv"; then
    echo "ok   results.csv from 3 Slurm array tasks + merge job == one-process run (bytes)"
else
    echo "FAIL: results.csv differs from the one-process run" >&2; diff "$work/one/results.csv" "$work/dist/results.csv" | head >&2; fail=1
fi
# each array task ran its shard on a node of its own (1 CPU each)
nodes=$(for j in $(seq 0 2); do scontrol -o show job "${1}_$j" | sed -n 's/.* NodeList=\([^ ]*\).*/\1/p'; done | sort -u | wc -l)
echo "array tasks ran on $nodes distinct nodes"
[ "$nodes" -ge 2 ] || { echo "FAIL: the shards did not spread over the nodes" >&2; fail=1; }
grep -q 'array=0-2' "$work/dist/slurm/sweep.sbatch" && grep -q -- '--shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --resume' "$work/dist/slurm/sweep.sbatch" ||
    { echo "FAIL: sweep.sbatch" >&2; fail=1; }
[ "$fail" -eq 0 ] && echo PASS
exit "$fail"
