# cluster_lib.sh - sourced by the Slurm tests: the private 3-node cluster of cluster.sh in a
# work directory of their own, stopped (by pid, through cluster.sh stop) and removed on exit.
#   . tests/slurm/cluster_lib.sh
#   rr_cluster_up NAME      # work=$(mktemp -d .../NAME.XXXXXX), cluster in $work/cluster, its env
#                           # sourced; exits 77 (skip) where it cannot run, 1 where it did not start
#   rr_cluster_wait JOBID...  # cluster.sh wait
rr_cluster_sh=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cluster.sh

rr_cluster_cleanup() {
    bash "$rr_cluster_sh" stop "$work/cluster" >/dev/null 2>&1 || true
    rm -rf "$work"
}

rr_cluster_up() {
    work=$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX")
    trap rr_cluster_cleanup EXIT
    local rc=0
    bash "$rr_cluster_sh" start "$work/cluster" || rc=$?
    [ "$rc" -ne 77 ] || exit 77
    [ "$rc" -eq 0 ] || { echo "FAIL: cluster did not start" >&2; exit 1; }
    . "$work/cluster/env"
}

rr_cluster_wait() { bash "$rr_cluster_sh" wait "$work/cluster" "$@"; }
