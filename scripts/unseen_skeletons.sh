#!/usr/bin/env bash
# The skeleton-agnostic model on skeletons it never saw in training: every humanoid BVH of
# other/ that is neither the CMU (cgspeed Daz) nor the Bandai dataset-1 skeleton, noised with
# `mdn noise` (sigma 0.1, seed 0, the noise space mdn chooses for the skeleton), denoised by the best
# classical filter of both datasets' validation (laplacian:lambda=0.5), by the agnostic model and
# by the default `mdn denoise`, each measured against the clean file as one window of the whole
# clip (`mdn eval --clean`). Writes a markdown table to stdout.
# Usage: scripts/unseen_skeletons.sh [MODEL] (default: models/mdn-agnostic.pt)
set -euo pipefail
cd "$(dirname "$0")/.."
mdn=./build/release/mdn
model=${1:-models/mdn-agnostic.pt}
other="${MDN_DATA:-../shared/data}/other"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
files="animated_drawings/cmu1_jumping_jacks.bvh animated_drawings/fair1_dab.bvh animated_drawings/fair1_zombie.bvh
animated_drawings/rokoko_jesse_dance.bvh assimp/Boxing_Toes.bvh blender_export/01-01_v01.bvh cgspeed_max/131_01.bvh
cgspeed_mb/01_01.bvh cgspeed_mb/05_20.bvh cgspeed_mb/94_01.bvh bandai_namco/dataset-2_walk_normal_001.bvh
bandai_namco/dataset-2_run_elderly_001.bvh bandai_namco/dataset-2_wave-both-hands_normal_001.bvh"
echo "| file | joints moving | fps | frames | noisy MPJPE | laplacian:lambda=0.5 | agnostic | default (chosen) | agnostic / laplacian | accel: noisy, laplacian, agnostic |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for f in $files; do
  in="$other/$f"
  [ -f "$in" ] || continue
  "$mdn" -q noise "$in" "$tmp/noisy.bvh" --sigma 0.1 --seed 0 2> /dev/null
  "$mdn" -q denoise "$tmp/noisy.bvh" "$tmp/lap.bvh" --method laplacian:lambda=0.5 2> /dev/null
  "$mdn" -q denoise "$tmp/noisy.bvh" "$tmp/agn.bvh" --method neural --model "$model" 2> /dev/null
  chosen=$("$mdn" denoise "$tmp/noisy.bvh" "$tmp/def.bvh" 2>&1 | sed -n 's/^denoise: \([^ ]*\) (default.*/\1/p' | head -1)
  "$mdn" -q eval --clean "$in" --noisy "$tmp/noisy.bvh" --denoised "$tmp/lap.bvh" "$tmp/agn.bvh" "$tmp/def.bvh" \
    --labels laplacian agnostic default --json "$tmp/e.json" > /dev/null 2>&1
  info=$("$mdn" info "$in" 2> /dev/null)
  joints=$(echo "$info" | sed -n 's/^joints: .*; \([0-9]*\) animated.*/\1/p')
  fps=$(echo "$info" | sed -n 's/^fps: *\([0-9.]*\).*/\1/p')
  frames=$(echo "$info" | sed -n 's/^frames: *\([0-9]*\).*/\1/p')
  /usr/bin/python3 - "$tmp/e.json" "$f" "$joints" "$fps" "$frames" "$chosen" <<'PY'
import json, sys
rows = {r["method"]: r for r in json.load(open(sys.argv[1]))["rows"]}
m = lambda k: rows[k]["mpjpe_mm"]
a = lambda k: rows[k]["accel"]
print(f"| {sys.argv[2]} | {sys.argv[3]} | {float(sys.argv[4]):g} | {sys.argv[5]} | {m('noisy'):.3g} | {m('laplacian'):.3g} | {m('agnostic'):.3g} | "
      f"{m('default'):.3g} ({sys.argv[6]}) | {m('agnostic') / m('laplacian'):.2f} | {a('noisy'):.3g}, {a('laplacian'):.3g}, {a('agnostic'):.3g} |")
PY
done
