#!/usr/bin/env bash
# test_hardening.sh - issue 14 regressions through the command as a user runs it: inputs that hung,
# crashed or ate the machine, options with junk, outputs refused without --force, temp files that
# cannot be hijacked, messages that name the input (and never echo it).
# usage: test_hardening.sh ROLLREPLAY_BINARY   (run from the source root)
set -u
RR="$1"
case "$RR" in /*) ;; *) RR="$PWD/$RR" ;; esac
tmp=$(mktemp -d)
mkdir -p "$tmp/tiny"
trap 'rm -rf "$tmp"' EXIT
# every check runs under a 10 s limit: a hang is status 124
RR_TEST_TIMEOUT=10
. "$(dirname "$0")/rr_test_lib.sh"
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
# and as a figure spec or a scene standing for its run (plot reads YAML as checked text too)
printf '%%\xff\nfigures: []\n' >"$tmp/spec.yaml"
check "figure spec with a non-UTF-8 directive" 2 "$RR" figures "$tmp/spec.yaml" -o "$tmp/fig"
expect_err "spec.yaml:1: expected UTF-8 text, got a byte that is not UTF-8 \(byte 0xFF\) at column 2"
check "figures of a scene with a non-UTF-8 directive" 2 "$RR" figures tests/data/bad/scenes/directive_not_utf8.yaml -o "$tmp/fig"
expect_err "run not found"

# junk after a --set value is an error, and libfyaml's raw lines are never printed
check "--set list with junk" 2 "$RR" simulate "$SCENE" -o "$tmp/j" $SHORT \
    --set 'vehicle.ks=[20000,20000,18000,18000]junk'
expect_err "vehicle.ks: expected a number or list"
refute_err "memory-@|^\[ERR\]|<memory"
check "--set broken flow list" 2 "$RR" simulate "$SCENE" -o "$tmp/j" --set 'speed_kmh=[1,'
refute_err "memory-@|<memory"
[ -e "$tmp/j" ] && { bad "a refused run wrote $tmp/j"; }

# --size: the whole string, no int overflow
check "--size with junk" 2 "$RR" render tests/data/good/traj_partial_crlf.csv -o "$tmp/s" --size 160x90abc
expect_err "--size: expected WxH"
check "--size overflowing int" 2 "$RR" render tests/data/good/traj_partial_crlf.csv -o "$tmp/s" --size 4294967312x16
expect_err "--size: expected WxH"
check "render.size overflowing int" 2 "$RR" run "$SCENE" -o "$tmp/s" --set render.size=4294967312x16
expect_err "render.size: expected even width and height from 16 to 8192, got 4294967312x16"

# every number of an option is read whole by rr_parse (no hex, no leading space, no junk, no
# overflow, no inf), with its range, and the message names the option
printf 't_s,phi_rad\n0,0\n0.1,0.01\n' > "$tmp/two.csv"
for bad_tol in 'phi=0.1abc' 'phi=1e999' 'phi=0x10' 'phi=0.1:1e999' 'phi=0.1:' 'phi=nan'; do
    check "compare --tol $bad_tol" 2 "$RR" compare "$tmp/two.csv" "$tmp/two.csv" --tol "$bad_tol"
    expect_err "^rollreplay: compare: --tol: phi: expected a (relative )?tolerance >= 0 \(a finite number\)"
done
for opt in --threshold --max-diff-ratio --alpha; do
    for v in 0x0.1 ' 0.5' 1e999 0.5x; do
        check "compare $opt '$v'" 2 "$RR" compare "$tmp/two.csv" "$tmp/two.csv" $opt "$v"
        expect_err "^rollreplay: compare: $opt: expected .*0..1, got '$v'"
    done
done
for v in '' 99999999999999999999 -1 1.5; do
    check "compare --max-diff-pixels '$v'" 2 "$RR" compare "$tmp/two.csv" "$tmp/two.csv" --max-diff-pixels "$v"
    expect_err "^rollreplay: compare: --max-diff-pixels: expected a whole number N >= 0"
done
for v in 4294967297,0,1,1 1,2,3 1,2,3,4,5 ' 1,2,3,4' 1,2,-3,4 1,2,3,4x; do
    check "compare --mask '$v'" 2 "$RR" compare "$tmp/two.csv" "$tmp/two.csv" --mask "$v"
    expect_err "^rollreplay: compare: --mask: expected X,Y,W,H"
done
mkdir -p "$tmp/figrun" && cp "$tmp/two.csv" "$tmp/figrun/trajectory.csv"
for v in 1e999 0x100 ' 300' 300dpi; do
    check "figures --dpi '$v'" 2 "$RR" figures "$tmp/figrun" -o "$tmp/fd" --dpi "$v"
    expect_err "--dpi: expected a resolution from 10 to 2400"
done
for v in 0x10x4 6.4x4abc 6.4x 1e999x4 6.4x4x2; do
    check "figures --size '$v'" 2 "$RR" figures "$tmp/figrun" -o "$tmp/fd" --size "$v"
    expect_err "--size: expected WxH in inches"
done
check "figures --font 1e999" 2 "$RR" figures "$tmp/figrun" -o "$tmp/fd" --font 1e999
expect_err "--font: expected a size from 3 to 72 pt"
check "figures --max-pixels junk" 2 "$RR" figures "$tmp/figrun" -o "$tmp/fd" --max-pixels 12abc
expect_err "^rollreplay: --max-pixels: expected a pixel count 1..67108864, got '12abc'"
[ -e "$tmp/fd" ] && bad "a refused figures command wrote $tmp/fd"
# a PNG figure's pixels (inches x dpi, each within its own range) are under the pixel budget,
# checked before the surface is made: 19.9 x 19.9 in at 1000 dpi took 1.56 GB and 30 s
check "figures: a PNG over the pixel budget" 2 "$RR" figures "$tmp/figrun" -o "$tmp/fb" -c phi -f png \
    --dpi 1000 --size 19.9x19.9
expect_err "fb/phi.png: a frame of 19900x19900 is 396010000 pixels, more than the budget of 16777216 pixels per frame \(--max-pixels N raises it\)"
[ -e "$tmp/fb/phi.png" ] && bad "the refused figure was written"
for v in 0:99999999999999999999 1:0 0:5x -1:3 0:; do
    check "render --frames '$v'" 2 "$RR" render "$tmp/two.csv" -o "$tmp/fr" --frames "$v"
    expect_err "^rollreplay: --frames: expected A:B"
done
for v in 4294967297/2 1/4294967298 0/2x 0/0 2/2 /2; do
    check "render --shard '$v'" 2 "$RR" render "$tmp/two.csv" -o "$tmp/fr" --shard "$v"
    expect_err "^rollreplay: --shard: expected I/N"
    check "sweep --shard '$v'" 2 "$RR" sweep tests/data/good/fishhook.yaml -o "$tmp/fr" --shard "$v"
    expect_err "--shard: expected I/N"
done
[ -e "$tmp/fr" ] && bad "a refused --frames/--shard wrote $tmp/fr"

# infinite trajectory values: an error naming file, line and column ("nan" is the trajectory's
# "not defined here", written after a tip-over)
check "inf in a trajectory" 2 "$RR" render tests/data/bad/traj/inf_roll.csv -o "$tmp/n" --size 64x48
expect_err "inf_roll.csv:4: ay_mps2: expected a finite number, got \"inf\": column 3"

# "nan" renders, with a warning naming every such channel and its times (inf is an error)
printf 't_s,phi_rad,ay_mps2\n0,0,0\n0.1,nan,0.1\n0.2,nan,nan\n0.3,0.01,0.2\n' > "$tmp/nan.csv"
check "nan in a trajectory: a warning" 0 "$RR" render "$tmp/nan.csv" -o "$tmp/nan" --size 64x48 --msaa 0
expect_err "nan.csv: warning: not-a-number values \(nan\), drawn as 0 \(at rest\): phi at t = 0.1..0.2 s \(2 rows\), ay at t = 0.2 s"
# figures draw them as gaps and say so the same way (rr_traj_nan_report), for the plotted channels
mkdir -p "$tmp/nanrun"
printf 't_s,phi_rad,ay_mps2,r_radps,p_radps\n0,0,0,0,0\n0.1,nan,0.1,0,0\n0.2,nan,nan,0,0\n0.3,0.01,0.2,0,0\n' >"$tmp/nanrun/trajectory.csv"
check "nan in a figure's run: a warning" 0 "$RR" figures "$tmp/nanrun" -o "$tmp/nanfig" --format png
expect_err "figures: run .*nan.*: warning: not-a-number values \(nan\), drawn as gaps: phi at t = 0.1..0.2 s \(2 rows\), ay at t = 0.2 s"

# finite but huge values (1e308 rad of roll, 1e308 m away): the HUD's tick loops ran for ever
# (a hang that SIGTERM does not end: the frame never finishes); now the frames are drawn at once
printf 't_s,phi_rad,x_m,y_m\n0,1e308,1e308,-1e308\n0.1,-1e308,1e308,1e308\n' > "$tmp/huge.csv"
check "1e308 values render without hanging" 0 "$RR" render "$tmp/huge.csv" -o "$tmp/hg" --size 320x180 --msaa 0 --quiet
[ -s "$tmp/hg/frames/frame_000003.png" ] || bad "no frames for the 1e308 trajectory"

# a FIFO where an input is expected: open() waited for a writer for ever (SIGTERM did not end
# it); now every reader opens without waiting and refuses what is not a regular file
mkfifo "$tmp/fifo.csv" "$tmp/fifo.yaml"
check "render of a FIFO trajectory" 2 "$RR" render "$tmp/fifo.csv" -o "$tmp/ff1" --quiet
expect_err "fifo.csv: expected a regular file, got a FIFO"
check "simulate of a FIFO scene" 2 "$RR" simulate "$tmp/fifo.yaml" -o "$tmp/ff1" --quiet
expect_err "fifo.yaml: expected a regular file, got a FIFO"
check "figures of a FIFO spec" 2 "$RR" figures "$tmp/fifo.yaml" -o "$tmp/ff1" --quiet
mkdir -p "$tmp/fa" "$tmp/fb" && printf 't_s,phi_rad\n0,0\n0.1,0.01\n' > "$tmp/fa.csv"
"$RR" render "$tmp/fa.csv" -o "$tmp/far" --size 64x48 --msaa 0 --quiet --no-keyframes &&
    cp "$tmp/far/frames/frame_000000.png" "$tmp/fa/" || bad "render for the FIFO checks"
mkfifo "$tmp/fb/frame_000000.png"
check "compare with a FIFO frame" 2 "$RR" compare "$tmp/fa" "$tmp/fb" --quiet
expect_err "fb/frame_000000.png: expected a regular file, got a FIFO"
check "compare --mask-image FIFO" 2 "$RR" compare "$tmp/fa" "$tmp/fa" --mask-image "$tmp/fb/frame_000000.png"
expect_err "expected a regular file, got a FIFO"
rm "$tmp/far/journal/"*.log && mkfifo "$tmp/far/journal/part_000000-000003.log"
check "frames --check with a FIFO journal log" 2 "$RR" frames "$tmp/far" --check
expect_err "part_000000-000003.log: expected a regular file, got a FIFO"

# a journal is data too: a frame count of 1e15 is refused naming it, before anything is allocated
# (it said only "out of memory")
if command -v python3 >/dev/null; then
    cp -r "$tmp/far" "$tmp/fj" && rm -f "$tmp/fj/journal/"*.log
    python3 -c 'import json,sys; p=sys.argv[1]; j=json.load(open(p)); j["render"]["count"]=10**15; json.dump(j,open(p,"w"))' \
        "$tmp/fj/journal/part_000000-000003.json"
    check "frames --check: a journal count of 1e15" 2 "$RR" frames "$tmp/fj" --check
    expect_err "fj: count: the journal says 1000000000000000 frames, more than any render draws \(--max-frames is at most 2000000000\)"
fi

# budgets, checked before any work: the 1e12-second two-row trajectory is refused at once, and
# nothing is drawn or created
check "1e12 s trajectory refused before drawing" 2 "$RR" render tests/data/bad/traj/far_future.csv \
    -o "$tmp/ff" --size 64x48 --quiet
expect_err "far_future.csv: t = 0..1e\+12 s at 30 fps \(slow motion 1\) would draw 30000000000001 frames, more than the budget of 100000 frames per render"
expect_err "--max-frames N raises it"
[ -e "$tmp/ff/frames" ] && { bad "the refused render created $tmp/ff/frames"; }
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
[ -e "$tmp/px" ] && { bad "the refused render created $tmp/px"; }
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
[ -e "$tmp/big" ] && { bad "the refused simulation created $tmp/big"; }
check "run: the simulation budget too" 2 "$RR" run "$SCENE" -o "$tmp/big" --quiet --max-samples 10
expect_err "more than the budget of 10;"

# the mesh import limits are in the one limits table: the same parser and words
check "--mesh-memory junk" 2 "$RR" render tests/data/good/traj_partial_crlf.csv -o "$tmp/mm" --mesh-memory 2048abc
expect_err "^rollreplay: --mesh-memory: expected MiB, an integer 16..1048576, got '2048abc'"
check "--mesh-cpu overflowing" 2 "$RR" run "$SCENE" -o "$tmp/mm" --mesh-cpu 99999999999999999999
expect_err "^rollreplay: --mesh-cpu: expected seconds, an integer 1..86400"
[ -e "$tmp/mm" ] && bad "a refused option created $tmp/mm"
"$RR" render --help | grep -q -- "--mesh-cpu S        CPU seconds a mesh import may take (default 60)" &&
    grep -q '| CPU time of a mesh import | 60 s | `--mesh-cpu S` |' docs/budgets.md &&
    ok "--mesh-cpu: --help and docs/budgets.md from the table" || bad "--mesh-cpu help or docs"

# a header-only trajectory says so
printf 't_s,phi_rad\n' > "$tmp/header_only.csv"
check "header-only trajectory" 2 "$RR" render "$tmp/header_only.csv" -o "$tmp/ho" --size 64x48 --quiet
expect_err "header_only.csv: expected at least one data row after the header, got none: a header only, nothing to replay"
refute_err "invalid argument"

# the default output directory never leaves out/: a scene file named "...yaml" without name:
mkdir -p "$tmp/cwd"
printf 'tyre: %s/assets/tyres/PacejkaBook_Defaults.tir\n' "$PWD" > "$tmp/cwd/...yaml"
( cd "$tmp/cwd" && timeout 20 "$RR" simulate ...yaml --quiet --set simulation.duration_s=0.2 ) \
    >"$tmp/out" 2>"$tmp/err" || { bad "simulate ...yaml"; cat "$tmp/err"; }
if [ -e "$tmp/cwd/trajectory.csv" ] || [ ! -e "$tmp/cwd/out/__/trajectory.csv" ]; then
    bad "...yaml wrote outside out/:"; find "$tmp/cwd" | head
else
    ok "...yaml stays inside out/ (out/__)"
fi

# messages name the failing input: a .tir value out of range names the tyre file, line and key
# (not the scene's all-zero state at t = 0); a wheel too light for the step, and a tolerance
# below what a double holds, get their own words; --set is named as the source of a value
sed 's/^FNOMIN *=.*/FNOMIN = 1e308/' assets/tyres/mf_185_80R14.tir > "$tmp/fnomin.tir"
check "FNOMIN = 1e308" 2 "$RR" simulate "$SCENE" -o "$tmp/m" --quiet --set "tyre.file=$tmp/fnomin.tir"
expect_err "fnomin.tir:[0-9]+: FNOMIN: expected a nominal load in \(0, 1e6\] N, got 1e\+308"
refute_err "non-finite state|x=0 y=0"
check "mu = 1e-9" 2 "$RR" simulate "$SCENE" -o "$tmp/m" --quiet --set vehicle.mu=1e-9
expect_err "^rollreplay: --set: vehicle.mu: expected an unsprung mass of at least 0.5[0-9]* kg at dt_s = 0.001 s"
expect_err "needs \|lambda\| dt <= 2.5 for RK4"
check "dt too large for the wheels" 2 "$RR" simulate "$SCENE" -o "$tmp/m" --quiet \
    --set simulation.dt_s=0.05 --set simulation.output_dt_s=0.05
expect_err "^rollreplay: --set: simulation.dt_s: expected an unsprung mass of at least [0-9.]+ kg at dt_s = 0.05 s \(or dt_s <= 0.03[0-9]* s\)"
check "rtol = 1e-300" 2 "$RR" simulate "$SCENE" -o "$tmp/m" --quiet --set simulation.integrator=dopri5 \
    --set simulation.rtol=1e-300
expect_err "^rollreplay: --set: simulation.rtol: expected a finite number >= 1e-14 and < 1, got 1e-300"
check "cs_scale = 0 (docs and simulator agree: > 0)" 2 "$RR" simulate "$SCENE" -o "$tmp/m" --quiet \
    --set vehicle.cs_scale=0
expect_err "^rollreplay: --set: vehicle.cs_scale: expected a finite number > 0, got 0"
grep -q '| `vehicle.cs_scale` | number |  | > 0 |' docs/scene-format.md &&
    grep -q '| `maneuver.cycles` | integer |  | >= 1, <= 64 |' docs/scene-format.md &&
    ok "docs/scene-format.md: cs_scale > 0, cycles 1..64 (from the one table)" ||
    { bad "docs/scene-format.md limits"; }
[ -e "$tmp/m" ] && { bad "a refused scene wrote $tmp/m"; }

# a full disk reads "No space left on device" (test_safe_write does /dev/full): a 64 KiB tmpfs,
# in a private mount namespace where the system allows one, as the output directory
if unshare -r -m true 2>/dev/null; then
    check "full disk: a 64 KiB tmpfs" 2 unshare -r -m sh -c \
        "mount -t tmpfs -o size=64k tmpfs '$tmp/tiny' && exec '$RR' simulate '$SCENE' -o '$tmp/tiny/run' --quiet"
    expect_err "No space left on device"
    refute_err "[Ii]nput/output error"
else
    echo "skip full disk on a tmpfs: no private mount namespace here"
fi

# every output is refused if it exists, unless --force or --resume: frames.json, frames.csv,
# keyframes.png (a directory whose frames were removed), the --video file, frames.csv of a
# video-only render
R3="render $tmp/three.csv --size 64x48 --msaa 0 --no-shadows --quiet"
check "first render" 0 "$RR" $R3 -o "$tmp/o1"
rm -rf "$tmp/o1/frames" "$tmp/o1/journal"
check "frames.json refused without --force" 2 "$RR" $R3 -o "$tmp/o1"
expect_err "o1/frames.json: already exists; use --force to overwrite it"
rm "$tmp/o1/frames.json"
check "frames.csv refused without --force" 2 "$RR" $R3 -o "$tmp/o1"
expect_err "o1/frames.csv: already exists"
rm "$tmp/o1/frames.csv"
check "keyframes.png refused without --force" 2 "$RR" $R3 -o "$tmp/o1"
expect_err "o1/keyframes.png: already exists"
: > "$tmp/taken.mp4"
check "--video FILE refused without --force" 2 "$RR" $R3 -o "$tmp/o2" --video "$tmp/taken.mp4"
expect_err "taken.mp4: already exists; use --force"
[ -s "$tmp/taken.mp4" ] && { bad "the refused render wrote $tmp/taken.mp4"; }
[ -e "$tmp/o2/frames" ] && { bad "the refused render drew into $tmp/o2"; }
mkdir -p "$tmp/o3" && echo keep > "$tmp/o3/frames.csv"
check "video-only render: frames.csv refused" 2 "$RR" $R3 -o "$tmp/o3" --no-frames --video "$tmp/o3/v.gif"
expect_err "o3/frames.csv: already exists"
grep -qx keep "$tmp/o3/frames.csv" || { bad "frames.csv was overwritten"; }
check "--force overwrites them" 0 "$RR" $R3 -o "$tmp/o1" --force
[ -s "$tmp/o1/frames.json" ] && [ -s "$tmp/o1/keyframes.png" ] || { bad "--force wrote nothing"; }
# frames DIR --video FILE (assembling shards): an existing FILE is refused unless --force, before
# any work (a directory that is not a render still says "already exists", not "no journal")
mkdir -p "$tmp/not_a_render"
check "frames --video FILE refused before any check" 2 "$RR" frames "$tmp/not_a_render" --video "$tmp/taken.mp4"
expect_err "taken.mp4: already exists; use --force to overwrite it"
refute_err "no journal"
: > "$tmp/taken.gif"
check "frames --video FILE of a render refused without --force" 2 "$RR" frames "$tmp/o1" --video "$tmp/taken.gif" --quiet
expect_err "taken.gif: already exists; use --force"
[ -s "$tmp/taken.gif" ] && bad "the refused assembly wrote $tmp/taken.gif"
check "frames --video FILE --force" 0 "$RR" frames "$tmp/o1" --video "$tmp/taken.gif" --force --quiet
[ -s "$tmp/taken.gif" ] || bad "frames --force wrote no video"
check "frames --video into a new file" 0 "$RR" frames "$tmp/o1" --video "$tmp/new.gif" --quiet
[ -s "$tmp/new.gif" ] || bad "frames wrote no new video"
# render --slurm N --video FILE: the assemble job would write FILE after every shard ran, so an
# existing FILE is refused when the scripts are written; with --force the assemble job gets it
check "render --slurm: an existing video refused up front" 2 "$RR" $R3 -o "$tmp/sl" --slurm 2 --video "$tmp/taken.mp4"
expect_err "taken.mp4: already exists; use --force"
[ -e "$tmp/sl/slurm/assemble.sbatch" ] && bad "the refused --slurm wrote its scripts"
check "render --slurm --force" 0 "$RR" $R3 -o "$tmp/sl" --slurm 2 --video "$tmp/taken.mp4" --force
grep -q -- "--video .*taken.mp4.* --force" "$tmp/sl/slurm/assemble.sbatch" &&
    ok "the assemble job overwrites with --force" || bad "assemble.sbatch: no --force"
# grid: grid.json and frames.csv too
check "grid" 0 "$RR" grid "$tmp/three.csv" "$tmp/three.csv" -o "$tmp/g" --size 64x48 --msaa 0 --quiet
rm -rf "$tmp/g/frames"
check "grid.json refused without --force" 2 "$RR" grid "$tmp/three.csv" "$tmp/three.csv" -o "$tmp/g" \
    --size 64x48 --msaa 0 --quiet
expect_err "g/grid.json: already exists"

# compare: an earlier report (report.json / index.html) is replaced only with --force
check "compare report" 0 "$RR" compare "$tmp/three.csv" "$tmp/three.csv" -o "$tmp/cmp" --quiet
check "compare report refused without --force" 2 "$RR" compare "$tmp/three.csv" "$tmp/three.csv" \
    -o "$tmp/cmp" --quiet
expect_err "cmp/report.json: already exists \(an earlier report\); use --force"
rm "$tmp/cmp/report.json"
check "compare index.html refused without --force" 2 "$RR" compare "$tmp/three.csv" "$tmp/three.csv" \
    -o "$tmp/cmp" --quiet
expect_err "cmp/index.html: already exists"
check "compare --force" 0 "$RR" compare "$tmp/three.csv" "$tmp/three.csv" -o "$tmp/cmp" --quiet --force
# compare builds its report in a directory of its own beside DIFFDIR, under a hidden random name
# (the old "DIFFDIR.tmp.<pid>" was removed recursively if it existed, then reused): a directory and
# a symbolic link planted at the old names, for the very pid that runs, are left alone, and no
# temporary is left beside DIFFDIR after a success or a failure
mkdir -p "$tmp/cp" "$tmp/cp_victim"
echo precious > "$tmp/cp_victim/keep.txt"
check "compare with planted DIFFDIR.tmp.PID / DIFFDIR.old.PID" 0 sh -c \
    'mkdir "$1.tmp.$$" && echo mine > "$1.tmp.$$/keep.txt" && ln -s "$2" "$1.old.$$" &&
     echo $$ > "$1.pid" && exec "$3" compare "$4" "$4" -o "$1" --quiet' \
    sh "$tmp/cp/rep" "$tmp/cp_victim" "$RR" "$tmp/three.csv"
cp_pid=$(cat "$tmp/cp/rep.pid" 2>/dev/null)
[ -s "$tmp/cp/rep/report.json" ] || bad "compare wrote no report"
grep -qx mine "$tmp/cp/rep.tmp.$cp_pid/keep.txt" 2>/dev/null && [ -L "$tmp/cp/rep.old.$cp_pid" ] &&
    grep -qx precious "$tmp/cp_victim/keep.txt" && ok "the planted entries are untouched" ||
    bad "compare touched what was planted at rep.tmp.$cp_pid / rep.old.$cp_pid"
check "compare --force replaces the report" 0 "$RR" compare "$tmp/three.csv" "$tmp/three.csv" -o "$tmp/cp/rep" --quiet --force
printf 't_s,phi_rad\n0,0\n0.1,0.5\n0.2,0.02\n' > "$tmp/three_b.csv"
cp -r "$tmp/cp/rep" "$tmp/cp_victim/report" && cp "$tmp/cp/rep/report.json" "$tmp/victim_report.json"
check "compare --force into a symbolic link: the link is replaced, not followed" 1 sh -c \
    'ln -s "$2" "$1" && exec "$3" compare "$4" "$5" -o "$1" --quiet --force' \
    sh "$tmp/cp/linked" "$tmp/cp_victim/report" "$RR" "$tmp/three.csv" "$tmp/three_b.csv"
[ -d "$tmp/cp/linked" ] && [ ! -L "$tmp/cp/linked" ] && [ -s "$tmp/cp/linked/report.json" ] &&
    cmp -s "$tmp/cp_victim/report/report.json" "$tmp/victim_report.json" &&
    ok "the link's target is untouched" || bad "compare followed a symbolic link at DIFFDIR"
check "compare failing after the report was begun" 2 "$RR" compare "$tmp/o1" "$tmp/o2" -o "$tmp/cp/failed" --quiet
[ -e "$tmp/cp/failed" ] && bad "a failed compare left $tmp/cp/failed"
left=$(find "$tmp/cp" -maxdepth 1 -name '.*.tmp' | wc -l)
[ "$left" -eq 0 ] && ok "no temporary directory left beside DIFFDIR" ||
    { bad "temporaries left:"; find "$tmp/cp" -maxdepth 1 -name '.*.tmp'; }
# compare reads a PNG's size from its header and refuses one over the pixel budget before
# decoding it (a 1 MB PNG of 16384 x 16384 zeros took 3 GB and 32 s); --max-pixels raises it
HUGE=tests/data/bad/png/huge_16384x16384.png
check "compare: a PNG over the pixel budget" 2 "$RR" compare "$HUGE" "$HUGE"
expect_err "huge_16384x16384.png: a frame of 16384x16384 is 268435456 pixels, more than the budget of 16777216 pixels per frame \(--max-pixels N raises it\)"
mkdir -p "$tmp/hd1" "$tmp/hd2" && cp "$HUGE" "$tmp/hd1/frame_000000.png" && cp "$HUGE" "$tmp/hd2/frame_000000.png"
check "compare: frames over the pixel budget" 2 "$RR" compare "$tmp/hd1" "$tmp/hd2" --quiet
expect_err "frame_000000.png: a frame of 16384x16384 is 268435456 pixels"
check "compare --mask-image over the pixel budget" 2 "$RR" compare "$tmp/hd1" "$tmp/hd2" --mask-image "$HUGE"
expect_err "^rollreplay: --mask-image: .*huge_16384x16384.png: a frame of 16384x16384"
check "compare --max-pixels junk" 2 "$RR" compare "$HUGE" "$HUGE" --max-pixels 1e9
expect_err "^rollreplay: --max-pixels: expected a pixel count 1..67108864, got '1e9'"
# a report that cannot be written (a full disk) names DIFFDIR's file, not the temporary, and the
# verdict is "error"
mkdir -p "$tmp/run0" && cp "$tmp/three.csv" "$tmp/run0/trajectory.csv"
if unshare -r -m true 2>/dev/null; then
    check "compare: a report on a full disk" 2 unshare -r -m sh -c \
        "mount -t tmpfs -o size=4k tmpfs '$tmp/tiny' && exec '$RR' compare '$tmp/run0' '$tmp/run0' -o '$tmp/tiny/cmp' --quiet"
    expect_err "tiny/cmp/(report.json|index.html): writing failed: No space left on device"
    refute_err "\.tmp/"
    grep -qx "compare: error" "$tmp/out" && ok "the verdict is error" || { bad "verdict"; cat "$tmp/out"; }
else
    echo "skip compare on a full disk: no private mount namespace here"
fi

# figures: every figure file and the report
mkdir -p "$tmp/run1" && cp "$tmp/three.csv" "$tmp/run1/trajectory.csv"
FIG="figures $tmp/run1 -c phi -f png --dpi 30 --size 3x2 --report R.md --quiet"
check "figures" 0 "$RR" $FIG -o "$tmp/fig"
check "figures refused without --force" 2 "$RR" $FIG -o "$tmp/fig"
expect_err "fig/phi.png: already exists; use --force"
rm "$tmp/fig/phi.png"
check "figure report refused without --force" 2 "$RR" $FIG -o "$tmp/fig"
expect_err "fig/R.md: already exists"
check "figures --force" 0 "$RR" $FIG -o "$tmp/fig" --force
[ -s "$tmp/fig/phi.png" ] || { bad "figures --force wrote no phi.png"; }

# two renders into one directory: the first holds the lock (flock on its journal range) while
# it writes, the second refuses, naming the holder, even with --force
printf 't_s,phi_rad\n0,0\n4,0.1\n' > "$tmp/four_s.csv"
"$RR" render "$tmp/four_s.csv" -o "$tmp/lk" --size 320x240 --quiet >"$tmp/lk.out" 2>&1 &
lk_pid=$!
for _ in $(seq 100); do [ -e "$tmp/lk/frames.json" ] && break; sleep 0.1; done
check "second render into the same directory refuses" 2 "$RR" render "$tmp/four_s.csv" -o "$tmp/lk" \
    --size 320x240 --quiet --force
expect_err "another rollreplay \(pid $lk_pid\) is drawing frames 0\.\.120 into"
kill -TERM "$lk_pid" 2>/dev/null
wait "$lk_pid" 2>/dev/null
# disjoint shards may run at once
"$RR" render "$tmp/three.csv" -o "$tmp/sh" --size 64x48 --msaa 0 --quiet --shard 0/2 >"$tmp/sh0" 2>&1 &
sh_pid=$!
check "a disjoint shard runs beside another" 0 "$RR" render "$tmp/three.csv" -o "$tmp/sh" --size 64x48 \
    --msaa 0 --quiet --shard 1/2
wait "$sh_pid" || { bad "shard 0 beside shard 1"; cat "$tmp/sh0"; }

echo "---"
[ "$fail" -eq 0 ] && echo "all hardening checks passed"
exit "$fail"
