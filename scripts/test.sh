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
echo "tests: all passed"
