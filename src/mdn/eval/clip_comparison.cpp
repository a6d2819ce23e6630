#include "mdn/eval/clip_comparison.hpp"

#include <algorithm>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/feet/foot_metrics.hpp"
#include "mdn/noise/noise_model.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

void check_comparable(const Motion& clean, const Motion& est, const std::string& name) {
  const std::string diff = clean.skeleton().topology_difference(est.skeleton());
  if (!diff.empty()) throw InputError(name, "skeleton differs from the clean clip's: " + diff);
  if (clean.num_frames() != est.num_frames())
    throw InputError(name, "has " + std::to_string(est.num_frames()) + " frames, the clean clip " + std::to_string(clean.num_frames()));
  if (!same_fps(clean.fps(), est.fps())) throw InputError(name, "has another frame rate than the clean clip");
}

void motion_speed_accel(const Motion& m, std::vector<double>& speed, std::vector<double>& accel) {
  const Eigen::MatrixX3d p = joint_positions(m) * (m.skeleton().unit_mm() > 0 ? m.skeleton().unit_mm() : 1.0);
  const int J = m.num_joints(), T = m.num_frames();
  speed.assign(T, 0.0);
  accel.assign(T, 0.0);
  for (int f = 0; f < T; ++f)
    for (int j = 0; j < J; ++j) {
      if (f > 0) speed[f] += (p.row(f * J + j) - p.row((f - 1) * J + j)).norm() / J;
      if (f > 0 && f + 1 < T) accel[f] += (p.row((f + 1) * J + j) - 2 * p.row(f * J + j) + p.row((f - 1) * J + j)).norm() / J;
    }
}

ClipComparison compare_clip(const Motion& clean, const Motion& est, const std::vector<int>& joints, const std::string& label) {
  ClipComparison c;
  const PoseMatrix pc = body_pose(clean, joints), pe = body_pose(est, joints);
  const Eigen::MatrixX3d clean_mm = positions_mm(clean, joints, pc);
  Eigen::MatrixX3d est_mm;
  c.metrics = measure_window(clean, joints, pc, pe, &clean_mm, default_noise_space({&clean}, joints) == NoiseSpace::Rotation, &est_mm);
  c.accel_error_mm = accel_error_per_frame(est_mm, clean_mm, clean.num_frames(), clean.num_joints());
  c.row.method = label;
  c.row.mse = c.metrics.mse;
  c.row.grad = c.metrics.grad;
  c.row.lap = c.metrics.lap;
  c.row.mpjpe_mm = c.metrics.mpjpe_mm;
  c.row.accel = c.metrics.accel;
  std::vector<double> frames = c.metrics.per_frame_mpjpe;
  std::sort(frames.begin(), frames.end());
  if (!frames.empty()) {
    c.row.mpjpe_max = frames.back();
    c.row.worst_window_mpjpe = c.row.mpjpe_mm;  // the clip is the one window
    c.row.mpjpe_p95 = frames[std::min(frames.size() - 1, static_cast<size_t>(0.95 * (frames.size() - 1) + 0.5))];
  }
  // The estimate's body joints on the clean root: the curves show only what the method changed.
  Motion shown = clean;
  set_body_pose(shown, joints, pe);
  motion_speed_accel(shown, c.speed_mm, c.accel_mm);
  const FootRig rig = find_foot_rig(clean.skeleton());
  c.has_feet = !rig.empty();
  if (c.has_feet) {
    const Eigen::MatrixXd cp = foot_point_positions_mm(clean, rig);
    // The feet are where the estimate puts them, its own root included: skating is a fact of the
    // world positions a user sees.
    c.row.feet = measure_feet(cp, detect_contacts(cp, clean.fps(), find_up_axis(clean, rig)), foot_point_positions_mm(est, rig), clean.fps());
  }
  return c;
}

}  // namespace mdn
