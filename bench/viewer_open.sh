#!/usr/bin/env bash
# The 3D viewer's budget (docs/viewer.md): a report of a one-minute clip with five methods, its
# page size and the time to its first drawn frame in headless Chromium (viewer/test/open_time.mjs).
# Usage: bash bench/viewer_open.sh [SECONDS [CLIP]]: the first SECONDS (default 60) of CLIP, from
# 1 s in, at its own rate (default: a Bandai Namco dance, 63 s at 30 fps).
# Needs the shared data, Chromium and viewer/node_modules: skips, saying so, without them.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
data="${MDN_DATA:-../shared/data}"
clip="${2:-$data/bandai/dataset-1_dance-short_normal_001.bvh}"
mdn=build/release/mdn
for need in "$clip" /usr/bin/chromium viewer/node_modules/playwright-core; do
  [ -e "$need" ] || { echo "viewer_open: skipped ($need is absent)"; exit 0; }
done
work="$(mktemp -d)"
trap '[ -n "${MDN_KEEP:-}" ] || rm -rf "$work"' EXIT
# The clip's first SECONDS at its own rate, from 1 s in (past a CMU exporter's lead-in).
/usr/bin/python3 - "$clip" "$work/clean.bvh" "$seconds" <<'PY'
import sys
src, dst, seconds = sys.argv[1], sys.argv[2], float(sys.argv[3])
text = open(src).read().splitlines()
m = text.index("MOTION")
dt = float(text[m + 2].split(":")[1])
rows = text[m + 3:]
lead, n = round(1 / dt), round(seconds / dt)
if lead + n > len(rows):
    sys.exit(f"{src} holds {len(rows) * dt:.1f} s, fewer than {seconds + 1:g}")
open(dst, "w").write("\n".join(text[:m + 1] + [f"Frames: {n}", text[m + 2]] + rows[lead:lead + n]) + "\n")
PY
"$mdn" -q noise "$work/clean.bvh" "$work/noisy.bvh" --sigma 0.1 --seed 1
methods=(default gaussian:sigma=2 laplacian savgol one-euro)  # default: the shipped model the file gets
files=()
for m in "${methods[@]}"; do
  f="$work/${m%%:*}.bvh"
  if [ "$m" = default ]; then "$mdn" -q denoise "$work/noisy.bvh" "$f"; else "$mdn" -q denoise "$work/noisy.bvh" "$f" --method "$m"; fi
  files+=("$f")
done
labels="$(IFS=,; echo "${methods[*]}")"
"$mdn" -q report --clean "$work/clean.bvh" --noisy "$work/noisy.bvh" --denoised "${files[@]}" --labels "${labels//:/ }" --out "$work/report"
node viewer/test/open_time.mjs "$work/report/report.html" "$(basename "$clip"), ${seconds} s, ${#methods[@]} methods"
