// The Laplacian-L1 objective of the paper's section 4.2 on one 60-frame window of the 48-value
// body pose: the paper's Adam procedure (10000 iterations) against the exact solver.
#include <benchmark/benchmark.h>

#include <random>

#include "mdn/filters/laplacian_l1.hpp"

using namespace mdn;

namespace {
Track window() {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0, 0.1);
  Track y(60, 48);
  for (int t = 0; t < 60; ++t)
    for (int c = 0; c < 48; ++c) y(t, c) = 0.5 * std::sin(0.08 * t + c) + n(rng);
  return y;
}
}  // namespace

static void BM_LaplacianAdamPaper(benchmark::State& state) {
  const Track y = window();
  double obj = 0;
  for (auto _ : state) obj = laplacian_l1_adam(y, 0.1, 10000, 0.05).objective;
  state.counters["objective"] = obj;
}
BENCHMARK(BM_LaplacianAdamPaper)->Unit(benchmark::kMillisecond);

static void BM_LaplacianExact(benchmark::State& state) {
  const Track y = window();
  double obj = 0;
  for (auto _ : state) obj = laplacian_l1_exact(y, 0.1).objective;
  state.counters["objective"] = obj;
}
BENCHMARK(BM_LaplacianExact)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
