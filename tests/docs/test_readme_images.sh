#!/usr/bin/env bash
# test_readme_images: the README's pictures (docs/img/) are what the current code makes.
# tools/readme-images.sh regenerates them into a scratch directory; each is compared with the
# committed file through the golden frames' gate (YIQ threshold 0.1, at most 20 counted pixels).
# A drift fails with the command that refreshes them.
set -euo pipefail
RR=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
RR=$RR bash tools/readme-images.sh "$work/img" >/dev/null
status=0
for f in suv_fishhook_keyframes.png fig07_phi.png; do
    if ! "$RR" compare "docs/img/$f" "$work/img/$f" --threshold 0.1 --max-diff-pixels 20 \
        -o "$work/diff_${f%.png}"; then
        echo "docs/img/$f differs from what the code makes now: look at $work/diff_${f%.png}," \
            "then run: bash tools/readme-images.sh" >&2
        status=1
    fi
done
exit $status
