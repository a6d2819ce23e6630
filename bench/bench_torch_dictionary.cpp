// The sparse sinusoidal dictionary (paper 4.3) on one 60-frame window through the shipped prior:
// the paper's procedure (Adam, 2000 iterations) against the fast solver (warm start,
// Levenberg-Marquardt through the decoder's Jacobian, FISTA polish; the argument is the number
// of Levenberg-Marquardt iterations).
// The window is a noisy (sigma 0.1) copy of a pose track decoded from a smooth latent trajectory,
// so the benchmark needs only the shipped prior; both objectives are reported as counters.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <random>

#include "mdn/data/dataset.hpp"
#include "mdn/eval/protocol.hpp"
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
    x.prior = std::make_shared<const Prior>(Prior::load(std::string(MDN_SOURCE_DIR) + "/models/cmu_prior.pt"));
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
BENCHMARK(BM_DictionaryFast)->Arg(2)->Arg(3)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

// The protocol's own windows (paper protocol, test split, seed 0): the first N of the 100, both
// solvers on each; mean objectives and the speed ratio as counters. Needs the shared data, and
// takes about 25 s per window for the paper's procedure, so it runs only when
// MDN_BENCH_PROTOCOL_WINDOWS=N is set (scripts/test.sh leaves it unset).
static void BM_DictionaryProtocolWindows(benchmark::State& state) {
  const char* n_env = std::getenv("MDN_BENCH_PROTOCOL_WINDOWS");
  const int n = n_env ? std::atoi(n_env) : 0;
  std::string data = std::getenv("MDN_DATA") ? std::getenv("MDN_DATA") : std::string(MDN_SOURCE_DIR) + "/../shared/data";
  if (n <= 0) {
    state.SkipWithError("set MDN_BENCH_PROTOCOL_WINDOWS=N to run");
    return;
  }
  const auto& w = window();
  std::vector<ClipRef> train, test;
  for (const auto& r : scan_clips(data + "/cmu")) (r.split == Split::Test ? test : train).push_back(r);
  const auto train_clips = load_clips(train, DatasetOptions{});
  const auto set = build_window_set(load_clips(test, DatasetOptions{}), select_moving_joints(train_clips), WindowSetSpec{});
  SinusoidSpec spec = w.spec;
  spec.fs = 30;
  double obj_paper = 0, obj_fast = 0, t_paper = 0, t_fast = 0;
  int fast_not_higher = 0;
  for (auto _ : state) {
    for (int i = 0; i < n && i < static_cast<int>(set.windows.size()); ++i) {
      const auto& y = set.windows[i].noisy;
      auto t0 = std::chrono::steady_clock::now();
      const double p = dictionary_paper(*w.prior, y, spec, 0.02, 2000, 1e-3, 0).objective;
      auto t1 = std::chrono::steady_clock::now();
      const double f = dictionary_fast(*w.prior, y, spec, 0.02, 3).objective;
      auto t2 = std::chrono::steady_clock::now();
      obj_paper += p / n;
      obj_fast += f / n;
      fast_not_higher += f <= p;
      t_paper += std::chrono::duration<double>(t1 - t0).count();
      t_fast += std::chrono::duration<double>(t2 - t1).count();
    }
  }
  state.counters["objective_paper"] = obj_paper;
  state.counters["objective_fast"] = obj_fast;
  state.counters["windows_fast_not_higher"] = fast_not_higher;
  state.counters["seconds_paper_per_window"] = t_paper / n;
  state.counters["seconds_fast_per_window"] = t_fast / n;
  state.counters["speedup"] = t_paper / std::max(1e-9, t_fast);
}
BENCHMARK(BM_DictionaryProtocolWindows)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
