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
echo "tests: all passed"
