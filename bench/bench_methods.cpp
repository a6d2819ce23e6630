// The method layer (denoise/method.hpp) on the protocol's window shape (60 frames, 48 body-pose
// values): each classical method made from its string and run through Method::denoise, against
// the bare filter call, so that the interface's cost shows (through caller views, and through the
// value-returning call); and One-Euro pushed frame by frame
// as a stream (per-frame latency); and the outlier repair that mdn-denoiser and mdn-agnostic run
// first (denoise/outlier_repair.hpp), on a 1800-frame track of 20 joints with the protocol's
// spikes and held frames in it.
#include <benchmark/benchmark.h>

#include <random>

#include "mdn/denoise/outlier_repair.hpp"
#include "mdn/denoise/registry.hpp"
#include "mdn/filters/gaussian_filter.hpp"
#include "mdn/filters/one_euro.hpp"

using namespace mdn;

namespace {

Track window(int frames = 60) {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0, 0.1);
  Track y(frames, 48);
  for (int t = 0; t < frames; ++t)
    for (int c = 0; c < 48; ++c) y(t, c) = 0.5 * std::sin(0.08 * t + c) + n(rng);
  return y;
}

const MethodRegistry& registry() {
  static const MethodRegistry r = [] {
    MethodRegistry x;
    register_classical_methods(x);
    return x;
  }();
  return r;
}

void run_method(benchmark::State& state, const char* spec) {
  const auto m = registry().make(spec);
  const Track y = window();
  Track out(y.rows(), y.cols());
  TrackInfo info;
  for (auto _ : state) {
    m->denoise(view_of(y), span_of(out), info);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * y.rows());
}

// The value-returning entry point the clip driver and the evaluation use.
void run_method_track(benchmark::State& state, const char* spec) {
  const auto m = registry().make(spec);
  const Track y = window();
  TrackInfo info;
  for (auto _ : state) benchmark::DoNotOptimize(m->denoise(y, info));
  state.SetItemsProcessed(state.iterations() * y.rows());
}

}  // namespace

static void BM_GaussianFilterBare(benchmark::State& state) {
  const Track y = window();
  for (auto _ : state) benchmark::DoNotOptimize(gaussian_filter(y, 1.75));
  state.SetItemsProcessed(state.iterations() * y.rows());
}
BENCHMARK(BM_GaussianFilterBare)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_method, gaussian, "gaussian")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_method_track, gaussian, "gaussian")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_method, savgol, "savgol")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_method, butterworth, "butterworth")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_method, laplacian, "laplacian")->Unit(benchmark::kMicrosecond);

static void BM_OneEuroFilterBare(benchmark::State& state) {
  const Track y = window();
  for (auto _ : state) benchmark::DoNotOptimize(one_euro_filter(y, 30, 3, 1));
  state.SetItemsProcessed(state.iterations() * y.rows());
}
BENCHMARK(BM_OneEuroFilterBare)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_method, one_euro, "one-euro")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_method_track, one_euro, "one-euro")->Unit(benchmark::kMicrosecond);

// One frame of 48 values pushed through an open One-Euro stream.
static void BM_OneEuroStreamPush(benchmark::State& state) {
  const auto m = registry().make("one-euro");
  TrackInfo info;
  auto s = m->open_stream(info, 48);
  const Track y = window(600);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = y;
  std::vector<double> out(48);
  long t = 0;
  for (auto _ : state) {
    s->push(rows.data() + (t++ % 600) * 48, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OneEuroStreamPush)->Unit(benchmark::kNanosecond);

static void BM_OutlierRepair(benchmark::State& state) {
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0, 0.01);
  std::uniform_real_distribution<double> u(0, 1);
  const int T = 1800, D = 60;
  Track y(T, D);
  for (int t = 0; t < T; ++t)
    for (int c = 0; c < D; ++c) y(t, c) = 0.5 * std::sin(0.05 * t * (1 + c % 5) + c) + n(rng);
  for (int t = 1; t < T; ++t) {
    if (u(rng) < 0.01) y.row(t) = y.row(t - 1);  // held frames
    for (int c = 0; c < D; ++c)
      if (u(rng) < 0.02 / 3) y(t, c) += 0.5;  // spikes
  }
  for (auto _ : state) {
    Track x = y;
    benchmark::DoNotOptimize(repair_pose_outliers(x, 30.0));
  }
  state.SetItemsProcessed(state.iterations() * T);
  state.SetLabel("20 joints");
}
BENCHMARK(BM_OutlierRepair)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
