#!/usr/bin/env bash
# test_cli.sh - the rollreplay command as a user runs it: exit statuses, messages that name
# file:line and key, atomic outputs, no overwrite without --force, determinism.
# usage: test_cli.sh ROLLREPLAY_BINARY   (run from the source root)
set -u
RR="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/rr_test_lib.sh"

check "usage without arguments" 2 "$RR"
check "--help" 0 "$RR" --help
check "unknown command" 2 "$RR" frobnicate
check "simulate --help" 0 "$RR" simulate --help
check "help CMD is CMD --help" 0 "$RR" help simulate
grep -q 'usage: rollreplay simulate' "$tmp/out" || { bad "help simulate"; }
check "help of an unknown command" 2 "$RR" help frobnicate
check "did you mean" 2 "$RR" simulate tests/data/good/fishhook.yaml -o "$tmp/dym" --set vehicle.mass=2000
expect_err '^rollreplay: --set: vehicle.mass: .*did you mean vehicle.ms \(sprung mass\)\?'
check "compare --tol: one prefix" 2 "$RR" compare tests/golden tests/golden --tol phi=q
expect_err '^rollreplay: compare: --tol: phi: expected'
grep -q -- '--tol: --tol' "$tmp/err" && { bad "doubled --tol prefix"; }

# a short run of a real scene
check "simulate a scene" 0 "$RR" simulate tests/data/good/fishhook.yaml -o "$tmp/run" --quiet \
    --set simulation.duration_s=1.5
[ -s "$tmp/run/trajectory.csv" ] && [ -s "$tmp/run/summary.json" ] || { bad "outputs missing"; }
head -1 "$tmp/run/trajectory.csv" | grep -q '^# rollreplay trajectory' || { bad "no metadata"; }
grep -q '^t_s,swa_rad,' "$tmp/run/trajectory.csv" || { bad "no header with units"; }
rows=$(grep -vc '^#' "$tmp/run/trajectory.csv")
[ "$rows" -eq 152 ] || { bad "$rows lines (header + 151 rows expected)"; }
ls "$tmp/run" | grep -q tmp && { bad "temp files left behind"; }

# nothing is overwritten without being asked
cp "$tmp/run/trajectory.csv" "$tmp/first.csv"
check "refuses to overwrite" 2 "$RR" simulate tests/data/good/fishhook.yaml -o "$tmp/run" --quiet \
    --set simulation.duration_s=1.5
expect_err "already exists.*--force"
check "overwrites with --force" 0 "$RR" simulate tests/data/good/fishhook.yaml -o "$tmp/run" \
    --quiet --force --set simulation.duration_s=1.5
cmp -s "$tmp/first.csv" "$tmp/run/trajectory.csv" || { bad "not deterministic"; }

# overrides change the physics
check "override ks_scale" 0 "$RR" simulate tests/data/good/fishhook.yaml -o "$tmp/soft" --quiet \
    --set simulation.duration_s=1.5 --set vehicle.ks_scale=0.6
cmp -s "$tmp/first.csv" "$tmp/soft/trajectory.csv" && { bad "override had no effect"; }
grep -q '"ks_scale": 0.6' "$tmp/soft/summary.json" || { bad "summary lacks the override"; }

# bad input: exit status 2 and file:line: key in the message
check "unknown key" 2 "$RR" simulate tests/data/bad/scenes/unknown_key.yaml -o "$tmp/x"
expect_err "unknown_key.yaml:[0-9]+: "
check "negative mass" 2 "$RR" simulate tests/data/bad/scenes/negative_mass.yaml -o "$tmp/x"
expect_err "negative_mass.yaml:[0-9]+: .*ms"
check "NaN" 2 "$RR" simulate tests/data/bad/scenes/nan.yaml -o "$tmp/x"
expect_err "nan.yaml:[0-9]+: "
check "wrong type" 2 "$RR" simulate tests/data/bad/scenes/wrong_type.yaml -o "$tmp/x"
expect_err "wrong_type.yaml:[0-9]+: .*expected"
check "empty file" 2 "$RR" simulate tests/data/bad/scenes/empty.yaml -o "$tmp/x"
expect_err "empty.yaml"
check "YAML syntax" 2 "$RR" simulate tests/data/bad/scenes/syntax.yaml -o "$tmp/x"
expect_err "syntax.yaml:[0-9]+"
check "directory instead of a file" 2 "$RR" simulate tests/data -o "$tmp/x"
check "missing scene" 2 "$RR" simulate tests/data/no_such.yaml -o "$tmp/x"
expect_err "no_such.yaml"
check "missing tyre file" 2 "$RR" simulate tests/data/bad/scenes/missing_tyre.yaml -o "$tmp/x"
expect_err "missing_tyre.yaml:[0-9]+: tyre"
check "bad override" 2 "$RR" simulate tests/data/good/fishhook.yaml -o "$tmp/x" --set vehicle.ms=-3
expect_err "^rollreplay: --set: vehicle.ms"
check "unknown override key" 2 "$RR" simulate tests/data/good/fishhook.yaml -o "$tmp/x" --set vehicle.nope=1
expect_err "vehicle.nope"
check "malformed .tir" 2 "$RR" simulate tests/data/good/fishhook.yaml -o "$tmp/x" \
    --set tyre.file="$PWD/tests/data/bad/tir/nan_value.tir"
expect_err "nan_value.tir:[0-9]+: "
check "unknown option" 2 "$RR" simulate tests/data/good/fishhook.yaml --frobnicate
[ -e "$tmp/x" ] && [ -n "$(ls -A "$tmp/x" 2>/dev/null)" ] && { bad "a failed run left files"; }

# render details: --video into a missing directory fails before simulating or drawing; --msaa
# 2 says what the driver gave and frames.json records it; key frames only inside --time; "1 frame"
check "--video into a missing directory" 2 "$RR" run tests/data/good/fishhook.yaml -o "$tmp/vid" \
    --video "$tmp/no/such/dir/out.mp4"
expect_err '^rollreplay: --video: expected a file in an existing directory'
[ -e "$tmp/vid/trajectory.csv" ] && { bad "--video error came after simulating"; }
check "short render" 0 "$RR" run tests/data/good/fishhook.yaml -o "$tmp/short" --size 160x96 \
    --time 0:0.02 --msaa 2 --set simulation.duration_s=1.5
grep -q 'rendering 1 frame of' "$tmp/err" || { bad "not 'rendering 1 frame'"; cat "$tmp/err"; }
samples=$(grep -o '"msaa": *[0-9]*' "$tmp/short/frames.json" | grep -o '[0-9]*$')
if [ "$samples" != 2 ]; then
    grep -q -- "--msaa 2: the GL driver uses $samples samples" "$tmp/err" ||
        { bad "--msaa 2 became $samples silently"; cat "$tmp/err"; }
fi
[ -e "$tmp/short/keyframes.png" ] && { bad "key frames of events outside --time"; }

exit $fail
