// Per-frame latency of the learned streaming denoisers (issue 17): one push of the CMU body pose
// (16 joints, 48 values at 30 fps) into `mdn-stream` at lookaheads 0, 2 and 8, and of the Bandai
// body pose (20 joints, the skeleton the Bandai prior's sidecar records) into the any-skeleton
// `mdn-agnostic-stream`, measured push by push over a long stream, p50 and p99 reported as
// counters (microseconds), one thread. Needs the shipped models; skipped without them.
#include <benchmark/benchmark.h>

#include <string>

#include "mdn/io/skeleton_json.hpp"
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

void agnostic_stream_latency(benchmark::State& state, int lookahead) {
  const MethodRegistry reg = standard_registry(MDN_SOURCE_DIR "/models");
  std::unique_ptr<const Method> method;
  TrackInfo info;
  try {
    method = reg.make("mdn-agnostic-stream:lookahead=" + std::to_string(lookahead));
    const auto side = read_json_file(MDN_SOURCE_DIR "/models/bandai_prior.json");
    auto skeleton = std::make_shared<const Skeleton>(skeleton_from_json(side.at("skeleton"), "bandai_prior.json"));
    for (const auto& name : side.at("body_joints")) info.joints.push_back(skeleton->find(name.get<std::string>()));
    info.skeleton = skeleton;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  info.kind = TrackKind::BodyPose;
  info.fps = 30;
  const int channels = 3 * static_cast<int>(info.joints.size());
  auto stream = method->open_stream(info, channels);
  measure_pushes(state, *stream, channels, 0.5);
}

}  // namespace

BENCHMARK_CAPTURE(agnostic_stream_latency, mdn_agnostic_stream_l0, 0);
BENCHMARK_CAPTURE(agnostic_stream_latency, mdn_agnostic_stream_l2, 2);
BENCHMARK_CAPTURE(learned_stream_latency, mdn_stream_l0, 0);
BENCHMARK_CAPTURE(learned_stream_latency, mdn_stream_l2, 2);
BENCHMARK_CAPTURE(learned_stream_latency, mdn_stream_l8, 8);

BENCHMARK_MAIN();
