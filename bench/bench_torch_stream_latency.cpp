// Per-frame latency of the learned streaming denoiser (issue 17): one push of the CMU body pose
// (16 joints, 48 values at 30 fps) into `mdn-stream` at lookaheads 0, 2 and 8, measured push by
// push over a long stream, p50 and p99 reported as counters (microseconds), one thread. Needs the
// shipped models (models/mdn-stream-L<k>.pt); skipped without them.
#include <benchmark/benchmark.h>

#include <string>

#include "mdn/learned/register_learned.hpp"
#include "stream_latency.hpp"

using namespace mdn;

namespace {

void learned_stream_latency(benchmark::State& state, int lookahead) {
  const MethodRegistry reg = standard_registry(MDN_SOURCE_DIR "/models");
  std::unique_ptr<const Method> method;
  try {
    method = reg.make("mdn-stream:lookahead=" + std::to_string(lookahead));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  constexpr int kChannels = 48;
  TrackInfo info;
  info.kind = TrackKind::BodyPose;
  info.fps = 30;
  auto stream = method->open_stream(info, kChannels);
  measure_pushes(state, *stream, kChannels, 0.5);
}

}  // namespace

BENCHMARK_CAPTURE(learned_stream_latency, mdn_stream_l0, 0);
BENCHMARK_CAPTURE(learned_stream_latency, mdn_stream_l2, 2);
BENCHMARK_CAPTURE(learned_stream_latency, mdn_stream_l8, 8);

BENCHMARK_MAIN();
