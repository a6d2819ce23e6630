#!/usr/bin/env bash
# The test suite: configure and build the release preset (if needed), run every test, then run
# each benchmark briefly (they must build and run; their figures live in docs/performance.md).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release > /dev/null
cmake --build --preset release
ctest --preset release -j 2
for b in build/release/bench/bench_*; do
  [ -x "$b" ] || continue
  "$b" --benchmark_min_time=0.01 --benchmark_filter="${MDN_BENCH_FILTER:-.}" > /dev/null
done
bash bench/viewer_open.sh 2 > /dev/null  # the viewer's page-size and open-time benchmark, briefly
bash bench/batch_denoise.sh 40 > /dev/null  # batch denoising: a fortieth of the files, checked against one-file runs
bash bench/ddp_training.sh 1 3 > /dev/null  # data-parallel training: one epoch of three steps, 1 and 2 ranks
bash bench/cache_memory.sh 1 -- 2 > /dev/null  # training memory through the pose cache, briefly
echo "tests: all passed"
