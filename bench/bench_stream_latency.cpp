// Per-frame latency of the streaming methods (issue 17): one push on the CMU skeleton's body
// pose and root (48 + 3 + 4 = 55 channels at 30 fps), measured push by push over a long stream,
// p50 and p99 reported as counters (microseconds), one thread.
#include <benchmark/benchmark.h>


#include "mdn/denoise/registry.hpp"
#include "stream_latency.hpp"

using namespace mdn;

namespace {

void stream_latency(benchmark::State& state, const char* spec) {
  MethodRegistry reg;
  register_classical_methods(reg);
  const auto method = reg.make(spec);
  constexpr int kChannels = 55;
  TrackInfo info;
  info.kind = TrackKind::Coordinates;
  info.fps = 30;
  auto stream = method->open_stream(info, kChannels);
  measure_pushes(state, *stream, kChannels, 1.0);
}

}  // namespace

BENCHMARK_CAPTURE(stream_latency, one_euro, "one-euro");
BENCHMARK_CAPTURE(stream_latency, butterworth_online, "butterworth-online:cutoff=3:order=2");
BENCHMARK_CAPTURE(stream_latency, kalman_cv_l0, "kalman:model=cv:lookahead=0");
BENCHMARK_CAPTURE(stream_latency, kalman_ca_l8, "kalman:model=ca:q=1e6:lookahead=8");
BENCHMARK_CAPTURE(stream_latency, savgol_online_l0, "savgol-online:window=13:order=2:lookahead=0");
BENCHMARK_CAPTURE(stream_latency, savgol_online_l8, "savgol-online:window=17:order=2:lookahead=8");

BENCHMARK_MAIN();
