#include "mdn/eval/protocol.hpp"

#include <algorithm>
#include <chrono>
#include <random>
#include <stdexcept>

namespace mdn {

WindowSet build_window_set(const std::vector<DatasetClip>& clips, const std::vector<int>& joints, const WindowSetSpec& spec) {
  WindowSet set;
  set.spec = spec;
  set.joints = joints;
  if (clips.empty()) throw std::invalid_argument("no clips to draw windows from");
  set.fps = clips.front().motion.fps();
  std::vector<int> lengths;
  for (const auto& c : clips) lengths.push_back(c.motion.num_frames());
  const auto refs = draw_windows(lengths, spec.length, spec.windows, spec.seed);
  if (refs.empty()) throw std::invalid_argument("no clip is long enough for the windows");
  for (size_t i = 0; i < refs.size(); ++i) {
    EvalWindow w;
    w.clip = refs[i].clip;
    w.start = refs[i].start;
    w.clean_motion = clips[w.clip].motion.slice(w.start, w.start + spec.length);
    w.clean = body_pose(w.clean_motion, joints);
    w.noisy = w.clean;
    std::mt19937_64 rng(spec.seed * 1000003ull + 17ull + i);
    add_noise(w.noisy, set.fps, spec.noise, rng);
    w.clean_positions_mm = positions_mm(w.clean_motion, joints, w.clean);
    set.windows.push_back(std::move(w));
  }
  return set;
}

MethodRow evaluate_method(const Method& method, const WindowSet& set) {
  MethodRow row;
  row.method = method.name();
  std::vector<double> frames;
  double seconds = 0;
  TrackInfo info;
  info.kind = TrackKind::BodyPose;
  info.fps = set.fps;
  info.joints = set.joints;
  info.name = "evaluation window";
  for (const auto& w : set.windows) {
    info.skeleton = w.clean_motion.shared_skeleton();
    const auto t0 = std::chrono::steady_clock::now();
    const PoseMatrix est = method.denoise(w.noisy, info);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const WindowMetrics m = measure_window(w.clean_motion, set.joints, w.clean, est, &w.clean_positions_mm, set.spec.noise.space == NoiseSpace::Rotation);
    if (m.mpjpe_mm > row.worst_window_mpjpe || row.worst_window < 0) {
      row.worst_window_mpjpe = m.mpjpe_mm;
      row.worst_window = static_cast<int>(&w - set.windows.data());
    }
    row.mse += m.mse;
    row.grad += m.grad;
    row.lap += m.lap;
    row.mpjpe_mm += m.mpjpe_mm;
    row.accel += m.accel;
    frames.insert(frames.end(), m.per_frame_mpjpe.begin(), m.per_frame_mpjpe.end());
  }
  const double n = static_cast<double>(set.windows.size());
  row.mse /= n;
  row.grad /= n;
  row.lap /= n;
  row.mpjpe_mm /= n;
  row.accel /= n;
  row.ms_per_clip = 1000.0 * seconds / n;
  std::sort(frames.begin(), frames.end());
  if (!frames.empty()) {
    row.mpjpe_max = frames.back();
    row.mpjpe_p95 = frames[std::min(frames.size() - 1, static_cast<size_t>(0.95 * (frames.size() - 1) + 0.5))];
  }
  return row;
}

}  // namespace mdn
