#!/usr/bin/env bash
# test_hardening.sh - issue 14 regressions through the command as a user runs it: inputs that hung,
# crashed or ate the machine, options with junk, outputs refused without --force, temp files that
# cannot be hijacked, messages that name the input (and never echo it).
# usage: test_hardening.sh ROLLREPLAY_BINARY   (run from the source root)
set -u
RR="$1"
case "$RR" in /*) ;; *) RR="$PWD/$RR" ;; esac
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { # description, then the command's status must be $2 (10 s limit: a hang is status 124)
    local what="$1" want="$2"; shift 2
    timeout -k 2 10 "$@" >"$tmp/out" 2>"$tmp/err"
    local got=$?
    if [ "$got" -ne "$want" ]; then
        echo "FAIL: $what: status $got, expected $want"; head -c 2000 "$tmp/err"; fail=1
    else
        echo "ok   $what"
    fi
}
expect_err() { # the last command's stderr must match the regex
    if ! grep -Eq -- "$1" "$tmp/err"; then
        echo "FAIL: stderr does not match '$1':"; head -c 2000 "$tmp/err"; fail=1
    fi
}
refute_err() { # the last command's stderr must not match the regex
    if grep -Eq -- "$1" "$tmp/err"; then
        echo "FAIL: stderr matches '$1':"; head -c 2000 "$tmp/err"; fail=1
    fi
}
SCENE=tests/data/good/fishhook.yaml
SHORT="--set simulation.duration_s=0.5"

# the two-byte scene that spun libfyaml's directive scanner for ever
check "directive with a non-UTF-8 byte" 2 "$RR" simulate tests/data/bad/scenes/directive_not_utf8.yaml -o "$tmp/h"
expect_err "directive_not_utf8.yaml:1: expected UTF-8 text, got a byte that is not UTF-8 \(byte 0xFF\) at column 2"
check "--set value with a non-UTF-8 byte" 2 "$RR" simulate "$SCENE" -o "$tmp/h" --set $'speed_kmh=%\xff'
expect_err "speed_kmh: expected UTF-8 text"
# the same two bytes as a sweep file (the sweep loader must check the text before libfyaml too)
check "sweep file with a non-UTF-8 directive" 2 "$RR" sweep tests/data/bad/scenes/directive_not_utf8.yaml -o "$tmp/sw"
expect_err "directive_not_utf8.yaml:1: expected UTF-8 text, got a byte that is not UTF-8 \(byte 0xFF\) at column 2"
# and as an import map (rr_io's one libfyaml set-up, io_yaml.c, checks the text for all three)
printf 't,phi\n0,0\n1,0.1\n' >"$tmp/imp.csv"
check "import map with a non-UTF-8 directive" 2 "$RR" render "$tmp/imp.csv" -o "$tmp/im" \
    --map tests/data/bad/scenes/directive_not_utf8.yaml
expect_err "directive_not_utf8.yaml:1: expected UTF-8 text, got a byte that is not UTF-8 \(byte 0xFF\) at column 2"

# junk after a --set value is an error, and libfyaml's raw lines are never printed
check "--set list with junk" 2 "$RR" simulate "$SCENE" -o "$tmp/j" $SHORT \
    --set 'vehicle.ks=[20000,20000,18000,18000]junk'
expect_err "vehicle.ks: expected a number or list"
refute_err "memory-@|^\[ERR\]|<memory"
check "--set broken flow list" 2 "$RR" simulate "$SCENE" -o "$tmp/j" --set 'speed_kmh=[1,'
refute_err "memory-@|<memory"
[ -e "$tmp/j" ] && { echo "FAIL: a refused run wrote $tmp/j"; fail=1; }

# --size: the whole string, no int overflow
check "--size with junk" 2 "$RR" render tests/data/good/traj_partial_crlf.csv -o "$tmp/s" --size 160x90abc
expect_err "--size: expected WxH"
check "--size overflowing int" 2 "$RR" render tests/data/good/traj_partial_crlf.csv -o "$tmp/s" --size 4294967312x16
expect_err "--size: expected WxH"
check "render.size overflowing int" 2 "$RR" run "$SCENE" -o "$tmp/s" --set render.size=4294967312x16
expect_err "render.size: expected even width and height from 16 to 8192, got 4294967312x16"

# infinite trajectory values: an error naming file, line and column ("nan" is the trajectory's
# "not defined here", written after a tip-over)
check "inf in a trajectory" 2 "$RR" render tests/data/bad/traj/inf_roll.csv -o "$tmp/n" --size 64x48
expect_err "inf_roll.csv:4: ay_mps2: expected a finite number, got \"inf\": column 3"

# budgets, checked before any work: the 1e12-second two-row trajectory is refused at once, and
# nothing is drawn or created
check "1e12 s trajectory refused before drawing" 2 "$RR" render tests/data/bad/traj/far_future.csv \
    -o "$tmp/ff" --size 64x48 --quiet
expect_err "far_future.csv: t = 0..1e\+12 s at 30 fps \(slow motion 1\) would draw 30000000000001 frames, more than the budget of 100000 frames per render"
expect_err "--max-frames N raises it"
[ -e "$tmp/ff/frames" ] && { echo "FAIL: the refused render created $tmp/ff/frames"; fail=1; }
printf 't_s,phi_rad\n0,0\n0.1,0.01\n0.2,0.02\n' > "$tmp/three.csv"
check "--max-frames lowers the bound" 2 "$RR" render "$tmp/three.csv" -o "$tmp/mf" --size 64x48 \
    --quiet --max-frames 3
expect_err "would draw [0-9]+ frames, more than the budget of 3 frames"
check "--max-frames junk" 2 "$RR" render tests/data/good/traj_partial_crlf.csv -o "$tmp/mf" --max-frames 1e9
expect_err "--max-frames: expected a whole number"
check "8192x8192 frame refused" 2 "$RR" render tests/data/good/traj_partial_crlf.csv -o "$tmp/px" \
    --size 8192x8192 --quiet
expect_err "a frame of 8192x8192 is 67108864 pixels, more than the budget of 16777216 pixels per frame \(--max-pixels N raises it\)"
check "render memory estimate refused" 2 "$RR" render tests/data/good/traj_partial_crlf.csv \
    -o "$tmp/px" --size 4096x4096 --quiet --max-memory 256M
expect_err "the render is estimated to take [0-9.]+ MiB of memory \(frames of 4096x4096 with 4-sample antialiasing\), more than the budget of 256 MiB"
[ -e "$tmp/px" ] && { echo "FAIL: the refused render created $tmp/px"; fail=1; }
check "--max-rows" 2 "$RR" render "$tmp/three.csv" -o "$tmp/rows" --size 64x48 --quiet --max-rows 2
expect_err "three.csv:4: more than 2 data rows, the budget for one trajectory \(--max-rows N raises it\)"
# a legal hour at dt = output_dt = 1e-5 s: 360 million samples, 160 GB, refused up front
check "simulation samples refused" 2 "$RR" simulate "$SCENE" -o "$tmp/big" --quiet \
    --set simulation.duration_s=3600 --set simulation.dt_s=1e-5 --set simulation.output_dt_s=1e-5
expect_err "fishhook.yaml: the run would write 360000001 output samples \(duration_s / output_dt_s \+ 1\), more than the budget of 5000000"
check "simulation memory estimate refused with the number" 2 "$RR" simulate "$SCENE" -o "$tmp/big" \
    --quiet --max-samples 400000000 \
    --set simulation.duration_s=3600 --set simulation.dt_s=1e-5 --set simulation.output_dt_s=1e-5
expect_err "fishhook.yaml is estimated to take 161 GiB of memory \(360000001 samples of 60 channels\), more than the budget of 4.00 GiB"
[ -e "$tmp/big" ] && { echo "FAIL: the refused simulation created $tmp/big"; fail=1; }
check "run: the simulation budget too" 2 "$RR" run "$SCENE" -o "$tmp/big" --quiet --max-samples 10
expect_err "more than the budget of 10;"

# a header-only trajectory says so
printf 't_s,phi_rad\n' > "$tmp/header_only.csv"
check "header-only trajectory" 2 "$RR" render "$tmp/header_only.csv" -o "$tmp/ho" --size 64x48 --quiet
expect_err "header_only.csv: expected at least one data row after the header, got none: a header only, nothing to replay"
refute_err "invalid argument"

# the default output directory never leaves out/: a scene file named "...yaml" without name:
mkdir -p "$tmp/cwd"
printf 'tyre: %s/assets/tyres/PacejkaBook_Defaults.tir\n' "$PWD" > "$tmp/cwd/...yaml"
( cd "$tmp/cwd" && timeout 20 "$RR" simulate ...yaml --quiet --set simulation.duration_s=0.2 ) \
    >"$tmp/out" 2>"$tmp/err" || { echo "FAIL: simulate ...yaml"; cat "$tmp/err"; fail=1; }
if [ -e "$tmp/cwd/trajectory.csv" ] || [ ! -e "$tmp/cwd/out/__/trajectory.csv" ]; then
    echo "FAIL: ...yaml wrote outside out/:"; find "$tmp/cwd" | head; fail=1
else
    echo "ok   ...yaml stays inside out/ (out/__)"
fi

echo "---"
[ "$fail" -eq 0 ] && echo "all hardening checks passed"
exit "$fail"
