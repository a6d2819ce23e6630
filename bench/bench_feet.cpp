// The feet on a minute of motion (1800 frames at 30 fps) of a 9-joint two-legged figure whose legs
// swing with noise: contact detection (feet/contacts.hpp) and `--keep-contacts`'s pinning (detection
// included, feet/keep_contacts.hpp), in frames per second. With 2 degrees of noise per joint the
// thresholds decide; with 6 (about the protocol's sigma 0.1) the clip is noisy and the learned
// detector (feet/contact_net.hpp) does. BM_FootPinStream pins 10 s of the same motion as a stream does
// (feet/foot_pin_stream.hpp, lookahead 0: one input frame pushed, one estimate pinned), at 30 and
// 120 fps, and reports the p50 / p99 of a frame's push and pin (microseconds) as counters.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "mdn/feet/foot_pin_stream.hpp"
#include "mdn/feet/keep_contacts.hpp"
#include "mdn/io/bvh.hpp"
#include "stream_latency.hpp"

using namespace mdn;

namespace {

Motion swinging_minute(double noise_degrees, int fps = 30, int seconds = 60) {
  std::ostringstream s;
  s << "HIERARCHY\nROOT Hips\n{\nOFFSET 0 95 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (const char* side : {"Left", "Right"})
    s << "JOINT " << side << "UpLeg\n{\nOFFSET " << (side[0] == 'L' ? 10 : -10) << " 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "JOINT " << side << "Leg\n{\nOFFSET 0 -45 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "JOINT " << side << "Foot\n{\nOFFSET 0 -45 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -5 12\n}\n}\n}\n}\n";
  s << "JOINT Spine\n{\nOFFSET 0 10 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 50 0\n}\n}\n}\n";
  const int frames = seconds * fps;
  s << "MOTION\nFrames: " << frames << "\nFrame Time: " << 1.0 / fps << "\n";
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0, noise_degrees);
  for (int f = 0; f < frames; ++f) {
    const double phase = M_PI * f * 30.0 / (15.0 * fps);
    const double a = 35 * std::max(0.0, std::sin(phase)), b = 35 * std::max(0.0, -std::sin(phase));
    s << "0 95 " << 0.02 * f * 30.0 / fps << " 0 0 0  0 " << a + n(rng) << " 0  0 " << 20 + n(rng) << " 0  0 " << n(rng) << " 0  ";
    s << "0 " << b + n(rng) << " 0  0 " << 20 + n(rng) << " 0  0 " << n(rng) << " 0  0 0 0\n";
  }
  return parse_bvh(s.str(), "bench");
}

const Motion& minute() {
  static const Motion m = swinging_minute(2.0);
  return m;
}

}  // namespace

static void BM_DetectContacts(benchmark::State& state) {
  const Motion& m = minute();
  const FootRig rig = find_foot_rig(m.skeleton());
  for (auto _ : state) benchmark::DoNotOptimize(detect_contacts(m, rig).frames);
  state.SetItemsProcessed(state.iterations() * m.num_frames());
}
BENCHMARK(BM_DetectContacts)->Unit(benchmark::kMillisecond);

static void BM_KeepContacts(benchmark::State& state) {
  const Motion& m = minute();
  const FootRig rig = find_foot_rig(m.skeleton());
  long pinned = 0;
  for (auto _ : state) {
    KeepContactsReport report;
    benchmark::DoNotOptimize(keep_contacts(m, rig, detect_contacts(m, rig), 0.15, &report).num_frames());
    pinned = report.frames_pinned;
  }
  state.counters["leg_frames_pinned"] = static_cast<double>(pinned);
  state.SetItemsProcessed(state.iterations() * m.num_frames());
}
BENCHMARK(BM_KeepContacts)->Unit(benchmark::kMillisecond);

static void BM_DetectContactsLearned(benchmark::State& state) {
  static const Motion m = swinging_minute(6.0);
  const FootRig rig = find_foot_rig(m.skeleton());
  ContactOptions rule;
  rule.learned = false;
  const FootContacts learned = detect_contacts(m, rig);
  if (!shipped_contact_net() || learned.on == detect_contacts(m, rig, rule).on) {
    state.SkipWithError("the learned detector does not run on this clip (no models/contact-detector.json, or the clip is not noisy)");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(detect_contacts(m, rig).frames);
  state.SetItemsProcessed(state.iterations() * m.num_frames());
}
BENCHMARK(BM_DetectContactsLearned)->Unit(benchmark::kMillisecond);

// Args: noise in degrees (2: the thresholds decide; 6: the learned detector), frames per second.
static void BM_FootPinStream(benchmark::State& state) {
  const Motion m = swinging_minute(static_cast<double>(state.range(0)), static_cast<int>(state.range(1)), 10);
  const FootRig rig = find_foot_rig(m.skeleton());
  std::vector<Motion> frames;
  for (int f = 0; f < m.num_frames(); ++f) frames.push_back(m.slice(f, f + 1));
  std::vector<double> micros;
  for (auto _ : state) {
    FootPinStream stream(rig, m.fps());
    for (const Motion& frame : frames) {
      const auto t0 = std::chrono::steady_clock::now();
      stream.push_input(frame);
      benchmark::DoNotOptimize(stream.pin(frame).num_frames());
      micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  report_push_percentiles(state, micros);
  state.SetItemsProcessed(state.iterations() * m.num_frames());
}
BENCHMARK(BM_FootPinStream)->Args({2, 30})->Args({6, 30})->Args({2, 120})->Args({6, 120})->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
