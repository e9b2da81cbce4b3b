# rr_test_lib.sh - the shell tests' helpers (sourced after `set -u` and tmp=...):
#   ok MSG / bad MSG     print a result line; bad sets fail=1
#   run STATUS CMD...    runs CMD with stdout/stderr in $tmp/out, $tmp/err; a status other than
#                        STATUS is a failure that shows both
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL: $*"; fail=1; }
run() { # expected status, command...
    local want=$1; shift
    "$@" >"$tmp/out" 2>"$tmp/err"
    local got=$?
    [ "$got" -eq "$want" ] || { bad "status $got (expected $want): $*"; cat "$tmp/out" "$tmp/err"; }
    return 0
}
