#!/usr/bin/env bash
# Batch denoising throughput (docs/performance.md, "Batch denoising"): every BVH under the shared
# data, default methods, with -j 1 and with -j 2, then each file again as its own `mdn denoise`
# run, whose bytes the batch's outputs must equal. Prints files/s and frames/s per -j.
# Usage: bash bench/batch_denoise.sh [N]: only the first of N slices (--shard 1/N) of the files
# (test.sh runs a brief slice). Skips, saying so, without the shared data.
set -euo pipefail
cd "$(dirname "$0")/.."
slices="${1:-1}"
data="${MDN_DATA:-../shared/data}"
mdn="$PWD/build/release/mdn"
[ -d "$data" ] || { echo "batch_denoise: skipped ($data is absent)"; exit 0; }
work="$(mktemp -d)"
trap '[ -n "${MDN_KEEP:-}" ] || rm -rf "$work"' EXIT
for j in 1 2; do
  OPENBLAS_NUM_THREADS=1 "$mdn" -q denoise "$data" "$work/j$j" --ext bvh -j "$j" --shard "1/$slices" --summary "$work/j$j.json"
  /usr/bin/python3 - "$work/j$j.json" "$j" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"batch_denoise -j {sys.argv[2]}: {s['files']} files, {s['frames']} frames in {s['seconds']:.1f} s: "
      f"{s['files_per_s']:.2f} files/s, {s['frames_per_s']:.0f} frames/s, {s['failed']} failed")
PY
done
cmp -s <(cd "$work/j1" && find . -type f -name '*.bvh' -exec sha256sum {} + | sort -k2) \
       <(cd "$work/j2" && find . -type f -name '*.bvh' -exec sha256sum {} + | sort -k2) || { echo "batch_denoise: -j 1 and -j 2 differ"; exit 1; }
start=$EPOCHREALTIME
n=0
while IFS= read -r rel; do
  mkdir -p "$work/one/$(dirname "$rel")"
  OPENBLAS_NUM_THREADS=1 "$mdn" -q denoise "$data/$rel" "$work/one/$rel"
  cmp -s "$work/one/$rel" "$work/j2/$rel" || { echo "batch_denoise: $rel differs from its one-file run"; exit 1; }
  n=$((n + 1))
done < <(/usr/bin/python3 -c "import json,sys; [print(f['output'][len(sys.argv[2]) + 1:]) for f in json.load(open(sys.argv[1]))['per_file']]" "$work/j2.json" "$work/j2")
echo "batch_denoise: one file per call: $n files in $(/usr/bin/python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$start" "$EPOCHREALTIME") s, every output equal to the batch's"
