#!/usr/bin/env bash
# test_docs_examples: every example of README.md and docs/*.md runs as written, in order.
# usage: test_docs_examples.sh ROLLREPLAY BUILD_DIR WORK [FILE.md ...]   (from the source root)
#
# The convention (README.md, "Examples in the docs are tested"):
# - a ```sh block is a runnable example: its lines run with `bash -euo pipefail` in a fresh copy
#   of the source tree, the file's blocks in order in the same copy (each file starts clean);
# - a ```console block is a transcript: each `$ ` line (with its `\` continuations) runs, and the
#   lines under it must appear in its standard output + error (whitespace runs compared as one
#   space, so the docs may wrap them); a command shown without output must exit 0;
# - `<!-- docs-test: skip (REASON) -->` on the line before a fence skips that block (printed with
#   its reason); every other block (```text, ```yaml, none) is not an example; ```bash and
#   ```shell are refused (use ```sh), so that no example goes untested by its label.
# In the copy `rollreplay` on PATH and `./build/rollreplay` are ROLLREPLAY, `./build/bench` is
# BUILD_DIR/bench. The first failing block ends the test, naming file, line and its output.
# RR_DOCS_KEEP=1 keeps WORK after a pass (it is always kept after a failure).
set -euo pipefail
RR=$(readlink -f "$1")
BUILD=$(readlink -f "$2")
WORK=$3
shift 3
SRC=$PWD
if [ $# -gt 0 ]; then
    files=("$@")
else
    files=(README.md docs/*.md)
fi

rm -rf "$WORK"
mkdir -p "$WORK/bin" "$WORK/blocks"
ln -s "$RR" "$WORK/bin/rollreplay"
export PATH="$WORK/bin:$PATH"

# The source tree as a clone has it: tracked files plus new ones git would add (no build or out).
copy_tree() {
    local dst=$1
    mkdir -p "$dst"
    if git -C "$SRC" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
        (cd "$SRC" && git ls-files -z --cached --others --exclude-standard |
            tar --null -T - --ignore-failed-read -cf - 2>/dev/null) | tar -C "$dst" -xf -
    else
        (cd "$SRC" && tar --exclude=./.git --exclude='./build*' --exclude=./out -cf - .) |
            tar -C "$dst" -xf -
    fi
    rm -rf "$dst/build"
    mkdir -p "$dst/build"
    ln -s "$RR" "$dst/build/rollreplay"
    [ -d "$BUILD/bench" ] && ln -s "$BUILD/bench" "$dst/build/bench"
    return 0
}

# Split FILE into blocks: WORK/blocks/<n>.{kind,line,reason,body}, in order; prints the count.
# A marker that is not right before a fence, or without a reason, is an error.
extract() {
    local file=$1 out=$2
    awk -v out="$out" -v file="$file" '
        function fail(msg) { printf "%s:%d: %s\n", file, NR, msg > "/dev/stderr"; bad = 1; exit 2 }
        BEGIN { n = 0; inblock = 0; marker = ""; markerline = 0 }
        inblock {
            if ($0 ~ /^[ \t]*```[ \t]*$/) {
                inblock = 0; close(body); next
            }
            line = $0
            if (indent != "" && substr(line, 1, length(indent)) == indent)
                line = substr(line, length(indent) + 1)
            print line > body
            next
        }
        /^[ \t]*<!--[ \t]*docs-test:/ {
            if (marker != "") fail("two docs-test markers in a row")
            if ($0 !~ /<!--[ \t]*docs-test: skip \([^)]+\)[ \t]*-->[ \t]*$/)
                fail("a docs-test marker reads <!-- docs-test: skip (REASON) -->")
            marker = $0
            sub(/^.*docs-test: skip \(/, "", marker); sub(/\)[ \t]*-->[ \t]*$/, "", marker)
            markerline = NR
            next
        }
        /^[ \t]*```/ {
            match($0, /^[ \t]*/); indent = substr($0, 1, RLENGTH)
            lang = substr($0, RLENGTH + 4); sub(/[ \t].*$/, "", lang)
            if (lang == "bash" || lang == "shell" || lang == "zsh" || lang == "shell-session")
                fail("```" lang " is neither run nor checked: ```sh for an example, ```console for a transcript, ```text for a synopsis")
            kind = (lang == "sh" || lang == "console") ? lang : "other"
            if (marker != "" && kind == "other") fail("a docs-test marker before a block that is not ```sh or ```console")
            if (marker != "") kind = "skip"
            n++
            prefix = sprintf("%s/%03d", out, n)
            printf "%s\n", kind > (prefix ".kind"); close(prefix ".kind")
            printf "%d\n", NR > (prefix ".line"); close(prefix ".line")
            printf "%s\n", marker > (prefix ".reason"); close(prefix ".reason")
            body = prefix ".body"
            printf "" > body
            inblock = 1; marker = ""
            next
        }
        /^[ \t]*$/ { next }
        { if (marker != "") fail("a docs-test marker must be right before a fence (line " markerline ")") }
        END {
            if (bad) exit 2
            if (inblock) { printf "%s: a fence is not closed\n", file > "/dev/stderr"; exit 2 }
            if (marker != "") { printf "%s:%d: a docs-test marker before no block\n", file, markerline > "/dev/stderr"; exit 2 }
            print n
        }' "$file"
}

norm() { tr -s ' \t\n' '   ' | sed -e 's/^ //' -e 's/ $//'; }

failed() { # file line log
    echo "FAIL $1:$2: this example failed (its output below; the copy it ran in: $3)" >&2
    sed -e 's/^/    /' "$4" >&2
    exit 1
}

# A console block: `$ cmd` lines (continued by a trailing backslash), the rest expected output.
run_console() {
    local file=$1 line=$2 body=$3 dir=$4 log=$5
    local n=0 cmd="" expect="" cont=0 status
    run_one() {
        [ -n "$cmd" ] || return 0
        n=$((n + 1))
        set +e
        (cd "$dir" && bash -o pipefail -c "$cmd") </dev/null >"$log.$n" 2>&1
        status=$?
        set -e
        if [ -z "$expect" ]; then
            if [ $status -ne 0 ]; then
                { echo "\$ $cmd"; echo "(exit status $status, no output shown in the docs)"; cat "$log.$n"; } >"$log"
                failed "$file" "$line" "$dir" "$log"
            fi
        elif ! norm <"$log.$n" | grep -qF -- "$(printf '%s' "$expect" | norm)"; then
            { echo "\$ $cmd"; echo "--- the docs show:"; printf '%s\n' "$expect";
              echo "--- it printed (exit status $status):"; cat "$log.$n"; } >"$log"
            failed "$file" "$line" "$dir" "$log"
        fi
        cmd=""; expect=""
    }
    while IFS= read -r l || [ -n "$l" ]; do
        if [ $cont -eq 1 ]; then
            cmd+=$'\n'"$l"
        elif [[ $l == '$ '* ]]; then
            run_one
            cmd=${l#\$ }
        else
            expect+="$l"$'\n'
        fi
        if [[ $l == *\\ ]] && { [ $cont -eq 1 ] || [[ $l == '$ '* ]]; }; then cont=1; else cont=0; fi
    done <"$body"
    run_one
}

total_run=0
total_skip=0
total_cpu=0
TIMEFORMAT='%R %U %S'  # each block's wall and CPU time (user + system, its children included)
t0=$SECONDS
for file in "${files[@]}"; do
    [ -f "$file" ] || { echo "$file: no such file" >&2; exit 2; }
    tag=$(echo "$file" | tr '/.' '__')
    bdir="$WORK/blocks/$tag"
    mkdir -p "$bdir"
    count=$(extract "$file" "$bdir")
    runnable=$(cat "$bdir"/*.kind 2>/dev/null | grep -cxE 'sh|console' || true)
    skipped=$(cat "$bdir"/*.kind 2>/dev/null | grep -cx skip || true)
    if [ "$runnable" -eq 0 ] && [ "$skipped" -eq 0 ]; then
        echo "$file: no examples"
        continue
    fi
    dir="$WORK/tree_$tag"
    copy_tree "$dir"
    for ((i = 1; i <= count; i++)); do
        p=$(printf '%s/%03d' "$bdir" "$i")
        kind=$(cat "$p.kind")
        line=$(cat "$p.line")
        case $kind in
        skip)
            echo "$file:$line: skipped ($(cat "$p.reason"))"
            total_skip=$((total_skip + 1))
            ;;
        sh)
            s=$SECONDS
            # on failure: the command and its line in the docs (the fence is line $line)
            trap_cmd="trap 'echo \"exit status \$? from line \$((LINENO + $line)) of $file: \$BASH_COMMAND\"' ERR"
            rc=0
            { time { (cd "$dir" && bash -euo pipefail -c "$trap_cmd; . \"\$0\"" "$p.body") \
                </dev/null >"$p.log" 2>&1; }; } 2>"$p.time" || rc=$?
            [ $rc -eq 0 ] || failed "$file" "$line" "$dir" "$p.log"
            read -r wall cpu < <(awk '{ printf "%.1f %.1f\n", $1, $2 + $3 }' "$p.time")
            echo "$file:$line: ok ($wall s, CPU $cpu s)"
            total_cpu=$(awk -v a="$total_cpu" -v b="$cpu" 'BEGIN { printf "%.1f", a + b }')
            total_run=$((total_run + 1))
            ;;
        console)
            s=$SECONDS
            run_console "$file" "$line" "$p.body" "$dir" "$p.log"
            echo "$file:$line: ok, transcript matches ($((SECONDS - s)) s)"
            total_run=$((total_run + 1))
            ;;
        esac
    done
    rm -rf "$dir"
done
echo "docs examples: $total_run blocks ran, $total_skip skipped, in $((SECONDS - t0)) s" \
    "(sh blocks: CPU $total_cpu s; load average now $(cut -d' ' -f1-3 /proc/loadavg))"
[ "${RR_DOCS_KEEP:-0}" = 1 ] || rm -rf "$WORK"
