# rr_test_lib.sh - the shell tests' helpers (sourced after `set -u` and tmp=...):
#   ok MSG / bad MSG     print a result line; bad sets fail=1
#   run STATUS CMD...    runs CMD with stdout/stderr in $tmp/out, $tmp/err; a status other than
#                        STATUS is a failure that shows both
#   check MSG STATUS CMD...
#                        the same with a description: prints "ok MSG", or a failure with the
#                        first 2000 bytes of stderr; with RR_TEST_TIMEOUT=S set, CMD runs under
#                        `timeout -k 2 S` (a hang is status 124)
#   expect_err RE / refute_err RE
#                        the last command's stderr must (must not) match the extended regex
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
check() { # description, expected status, command...
    local what="$1" want="$2"; shift 2
    if [ -n "${RR_TEST_TIMEOUT:-}" ]; then
        timeout -k 2 "$RR_TEST_TIMEOUT" "$@" >"$tmp/out" 2>"$tmp/err"
    else
        "$@" >"$tmp/out" 2>"$tmp/err"
    fi
    local got=$?
    if [ "$got" -ne "$want" ]; then
        bad "$what: status $got, expected $want"; head -c 2000 "$tmp/err"
    else
        ok "$what"
    fi
    return 0
}
expect_err() { # the last command's stderr must match the regex
    grep -Eq -- "$1" "$tmp/err" || { bad "stderr does not match '$1':"; head -c 2000 "$tmp/err"; }
    return 0
}
refute_err() { # the last command's stderr must not match the regex
    ! grep -Eq -- "$1" "$tmp/err" || { bad "stderr matches '$1':"; head -c 2000 "$tmp/err"; }
    return 0
}
