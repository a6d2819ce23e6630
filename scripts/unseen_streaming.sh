#!/usr/bin/env bash
# The learned streaming denoiser for any skeleton on skeletons it never saw in training: the
# 30 fps humanoid BVH files of other/ that are neither the CMU nor the Bandai dataset-1 skeleton,
# noised with `mdn noise` (sigma 0.1, seed 0), streamed by One-Euro (lookahead 0; its parameters
# as tuned on Bandai validation), the Kalman smoother (lookahead 2 and 8, likewise) and
# mdn-agnostic-stream at the same lookaheads, each measured against the clean file as one window
# of the whole clip (`mdn eval --clean`; a streaming method's offline run is its stream).
# Writes a markdown table to stdout. Usage: scripts/unseen_streaming.sh [MODEL]
set -euo pipefail
cd "$(dirname "$0")/.."
mdn=./build/release/mdn
model=${1:-models/mdn-agnostic-stream.pt}
other="${MDN_DATA:-../shared/data}/other"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
files="animated_drawings/cmu1_jumping_jacks.bvh animated_drawings/fair1_dab.bvh animated_drawings/fair1_zombie.bvh
bandai_namco/dataset-2_walk_normal_001.bvh bandai_namco/dataset-2_run_elderly_001.bvh bandai_namco/dataset-2_wave-both-hands_normal_001.bvh"
methods=("one-euro:min_cutoff=2:beta=1" "kalman:model=cv:q=3000:lookahead=2" "kalman:model=cv:q=3000:lookahead=8"
  "mdn-agnostic-stream:lookahead=0" "mdn-agnostic-stream:lookahead=2" "mdn-agnostic-stream:lookahead=8")
labels=(euro0 kalman2 kalman8 learned0 learned2 learned8)
echo "| file | frames | noisy MPJPE | One-Euro (0) | learned (0) | Kalman (2) | learned (2) | Kalman (8) | learned (8) | accel: noisy, One-Euro, learned 0, learned 2 |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for f in $files; do
  in="$other/$f"
  [ -f "$in" ] || continue
  rm -f "$tmp/noisy.bvh"
  "$mdn" -q noise "$in" "$tmp/noisy.bvh" --sigma 0.1 --seed 0 2> /dev/null
  outs=()
  for i in "${!methods[@]}"; do
    extra=(); [[ ${methods[$i]} == mdn-* ]] && extra=(--model "$model")
    rm -f "$tmp/${labels[$i]}.bvh"
    "$mdn" -q denoise "$tmp/noisy.bvh" "$tmp/${labels[$i]}.bvh" --method "${methods[$i]}" "${extra[@]}" 2> /dev/null
    outs+=("$tmp/${labels[$i]}.bvh")
  done
  "$mdn" -q eval --clean "$in" --noisy "$tmp/noisy.bvh" --denoised "${outs[@]}" --labels "${labels[@]}" --json "$tmp/e.json" > /dev/null 2>&1
  frames=$("$mdn" info "$in" 2> /dev/null | sed -n 's/^frames: *\([0-9]*\).*/\1/p')
  /usr/bin/python3 - "$tmp/e.json" "$f" "$frames" <<'PY'
import json, sys
rows = {r["method"]: r for r in json.load(open(sys.argv[1]))["rows"]}
m = lambda k: f"{rows[k]['mpjpe_mm']:.3g}"
a = lambda k: f"{rows[k]['accel']:.3g}"
print(f"| {sys.argv[2]} | {sys.argv[3]} | {m('noisy')} | {m('euro0')} | {m('learned0')} | {m('kalman2')} | {m('learned2')} | {m('kalman8')} | "
      f"{m('learned8')} | {a('noisy')}, {a('euro0')}, {a('learned0')}, {a('learned2')} |")
PY
done
