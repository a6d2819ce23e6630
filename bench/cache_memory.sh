#!/usr/bin/env bash
# Training memory against data size (docs/performance.md, "Training memory"): the CMU clips of the
# shared data repeated 1x, 4x and 16x (symbolic links under new names, split as the originals),
# `mdn train-denoiser` on each, twice: the first run builds the packed pose cache
# (data/pose_cache.hpp), the second reads it. Prints the cache's size and each run's peak RSS.
# Usage: bash bench/cache_memory.sh [REPEATS...] [-- STEPS] (default 1 4 16, 30 steps; test.sh runs 1 with 2 steps).
# Skips, saying so, without the shared data.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=()
steps=30
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then steps="$2"; shift 2; else repeats+=("$1"); shift; fi
done
[ ${#repeats[@]} -gt 0 ] || repeats=(1 4 16)
data="${MDN_DATA:-../shared/data}"
mdn="$PWD/build/release/mdn"
[ -d "$data/cmu" ] || { echo "cache_memory: skipped ($data/cmu is absent)"; exit 0; }
[[ "$("$mdn" methods)" == *mdn-denoiser* ]] || { echo "cache_memory: skipped (built without LibTorch)"; exit 0; }
work="$(mktemp -d)"
trap '[ -n "${MDN_KEEP:-}" ] || rm -rf "$work"' EXIT
export OPENBLAS_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE MDN_CACHE="$work/cache"
for r in "${repeats[@]}"; do
  folder="$work/cmu_x$r"
  mkdir -p "$folder"
  for k in $(seq 1 "$r"); do
    for f in $(find "$(cd "$data/cmu" && pwd)" -name '*.bvh' | sort); do
      name=$(basename "$f" .bvh)
      ln -s "$f" "$folder/${name}_r$k.bvh"  # the subject (before the first '_') and so the split stay
    done
  done
  for run in build cached; do
    /usr/bin/python3 - "$mdn" "$folder" "$work/m$r.pt" "$steps" "$r" "$run" "$MDN_CACHE" <<'PY'
import os, resource, subprocess, sys, time
mdn, folder, out, steps, r, run, cache = sys.argv[1:]
t0 = time.time()
subprocess.run([mdn, "-q", "train-denoiser", "--data", folder, "--out", out, "--arch", "bigru", "--layers", "2", "--hidden", "128",
                "--batch", "32", "--steps", steps, "--epochs", "1", "--threads", "1"], check=True)
rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
size = sum(os.path.getsize(os.path.join(cache, f)) for f in os.listdir(cache) if f.startswith(os.path.basename(folder)) and f.endswith(".poses"))
clips = len(os.listdir(folder))
print(f"cache_memory {r}x ({clips} clips, cache {size / 2**20:.0f} MiB), {run}: peak RSS {rss:.0f} MiB, {time.time() - t0:.1f} s")
PY
  done
done
