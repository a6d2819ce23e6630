// The sparse sinusoidal dictionary (paper 4.3) on one 60-frame window through the shipped prior:
// the paper's procedure (Adam, 2000 iterations) against the fast solver (warm start + FISTA).
// The window is a noisy (sigma 0.1) copy of a pose track decoded from a smooth latent trajectory,
// so the benchmark needs only the shipped prior; both objectives are reported as counters.
#include <benchmark/benchmark.h>

#include <random>

#include "mdn/learned/latent_methods.hpp"
#include "mdn/learned/prior_cache.hpp"
#include "mdn/nn/torch_threads.hpp"

using namespace mdn;

namespace {

struct Window {
  std::shared_ptr<const Prior> prior;
  PoseMatrix y;
  SinusoidSpec spec;
};

const Window& window() {
  static Window w = [] {
    set_torch_threads(1);
    Window x;
    x.prior = shared_prior("", std::string(MDN_SOURCE_DIR) + "/models");
    Eigen::MatrixXd z(60, x.prior->latent_dim());
    for (int t = 0; t < 60; ++t)
      for (int k = 0; k < z.cols(); ++k) z(t, k) = 0.8 * std::sin(2 * M_PI * (0.5 + 0.05 * k) * t / 30.0 + k);
    x.y = x.prior->decode(z);
    std::mt19937 rng(2);
    std::normal_distribution<double> n(0, 0.1);
    for (int i = 0; i < x.y.size(); ++i) x.y.data()[i] += n(rng);
    x.spec.harmonics = 12;
    x.spec.f0 = 0.25;
    return x;
  }();
  return w;
}

}  // namespace

static void BM_DictionaryPaper2000(benchmark::State& state) {
  const auto& w = window();
  double obj = 0;
  for (auto _ : state) obj = dictionary_paper(*w.prior, w.y, w.spec, 0.02, 2000, 1e-3, 0).objective;
  state.counters["objective"] = obj;
}
BENCHMARK(BM_DictionaryPaper2000)->Unit(benchmark::kMillisecond)->Iterations(1);

static void BM_DictionaryFast(benchmark::State& state) {
  const auto& w = window();
  double obj = 0;
  int passes = 0;
  for (auto _ : state) {
    const auto r = dictionary_fast(*w.prior, w.y, w.spec, 0.02, static_cast<int>(state.range(0)));
    obj = r.objective;
    passes = r.decoder_passes;
  }
  state.counters["objective"] = obj;
  state.counters["decoder_passes"] = passes;
}
BENCHMARK(BM_DictionaryFast)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
