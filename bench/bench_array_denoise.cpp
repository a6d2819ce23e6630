// The C++ calls the Python module wraps, on the caller's arrays, for bench/python_overhead.py:
// `denoise_keypoint_array` on a keypoint array (frames x 17 x 3) and `denoise_clip` on a clip
// with its default method. $MDN_BENCH_NPY names the array (.npy, read as `mdn denoise` reads it;
// coco-17; default: 1,800 synthetic frames), $MDN_BENCH_CLIP a motion file (default: none, the clip
// benchmark is skipped). The methods are the standard registry's, with the shipped models.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/denoise/default_method.hpp"
#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/io/clip_file.hpp"
#include "mdn/io/keypoint_files.hpp"
#include "mdn/util/install_paths.hpp"
#ifdef MDN_WITH_TORCH
#include "mdn/learned/register_learned.hpp"
#include "mdn/nn/torch_threads.hpp"
#endif

using namespace mdn;

namespace {

const MethodRegistry& registry() {
  static const MethodRegistry r = [] {
#ifdef MDN_WITH_TORCH
    set_torch_threads(1);
    return standard_registry(default_models_dir());
#else
    MethodRegistry x(default_models_dir());
    register_classical_methods(x);
    return x;
#endif
  }();
  return r;
}

Keypoints points() {
  if (const char* p = std::getenv("MDN_BENCH_NPY")) {
    KeypointReadOptions o;
    o.layout = "coco-17";
    return read_keypoints(p, o).clip;
  }
  Keypoints k(named_layout("coco-17", 3), 30, 1800);
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0, 8);
  for (int f = 0; f < k.num_frames(); ++f)
    for (int p = 0; p < 17; ++p)
      for (int c = 0; c < 3; ++c) k.point(f, p)[c] = 100 * p + 300 * std::sin(2 * f / 30.0 + 0.3 * p + c) + n(rng);
  return k;
}

void keypoint_array(benchmark::State& state, const char* spec) {
  const Keypoints k = points();
  const auto m = registry().make(spec);
  std::vector<double> out(static_cast<size_t>(k.num_frames()) * k.num_points() * k.dims());
  for (auto _ : state) {
    denoise_keypoint_array(*m, k.data(), out.data(), k.num_frames(), k.shared_layout(), k.fps(), false, "array");
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * k.num_frames());
}

}  // namespace

BENCHMARK_CAPTURE(keypoint_array, gaussian, "gaussian:sigma=1.75")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(keypoint_array, savgol, "savgol")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(keypoint_array, laplacian, "laplacian:lambda=0.5")->Unit(benchmark::kMillisecond);

static void clip_default(benchmark::State& state) {
  const char* path = std::getenv("MDN_BENCH_CLIP");
  if (!path) {
    state.SkipWithError("MDN_BENCH_CLIP names no clip");
    return;
  }
  const ClipFile in = read_clip(path);
  const auto m = registry().make(choose_default_method(registry(), in.clip).method);
  for (auto _ : state) benchmark::DoNotOptimize(denoise_clip(*m, in.clip, {}, {}, path));
  state.SetItemsProcessed(state.iterations() * in.clip.num_frames());
}
BENCHMARK(clip_default)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
