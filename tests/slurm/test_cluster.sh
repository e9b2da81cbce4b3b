#!/usr/bin/env bash
# ctest test_slurm_cluster (label slurm): start the private 3-node cluster, run a 3-task job
# array across it, check every task ran once on its own node with the array variables set, and
# stop every daemon by pid. Exit 77 (skip) where the cluster cannot run (not root, no Slurm).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/cluster_lib.sh"
rr_cluster_up rr-slurm-test

jid=$(sbatch --parsable --array=0-2 --output="$work/out_%a.txt" \
    --wrap 'echo "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT $SLURMD_NODENAME"')
rr_cluster_wait "$jid"

fail=0
for i in 0 1 2; do
    line=$(cat "$work/out_$i.txt")
    echo "task $i: $line"
    case $line in
    "$i/3 n"[123]) ;;
    *) echo "FAIL: task $i printed '$line', expected '$i/3 n<1-3>'" >&2; fail=1 ;;
    esac
done
nodes=$(cut -d' ' -f2 "$work"/out_*.txt | sort -u | wc -l)
[ "$nodes" -eq 3 ] || { echo "FAIL: the 3 tasks ran on $nodes nodes, expected 3 (one CPU each)" >&2; fail=1; }

pids=$(cut -d' ' -f2 "$work/cluster/pids")
bash "$here/cluster.sh" stop "$work/cluster"
for p in $pids; do
    if [ -d "/proc/$p" ]; then echo "FAIL: pid $p still running after stop" >&2; fail=1; fi
done
[ "$fail" -eq 0 ] && echo "PASS: 3-task array on 3 nodes, daemons stopped"
exit "$fail"
