#include "mdn/denoise/outlier_repair.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mdn/core/rotation.hpp"

namespace mdn {

namespace {

bool same_pose(const Track& pose, Eigen::Index a, Eigen::Index b) { return (pose.row(a) - pose.row(b)).cwiseAbs().maxCoeff() <= kHeldTolerance; }

int repair_held_frames(Track& pose, double fps) {
  const Eigen::Index T = pose.rows();
  const Eigen::Index longest = std::max<Eigen::Index>(1, std::lround(fps));
  int repaired = 0;
  Eigen::Index r = 1;
  while (r < T) {
    if (!same_pose(pose, r, r - 1)) {
      ++r;
      continue;
    }
    const Eigen::Index first = r;
    while (r < T && same_pose(pose, r, r - 1)) ++r;
    const Eigen::Index a = first - 1, b = r;  // the last good frame and the next one
    if (b >= T || b - first > longest) continue;
    const double n = static_cast<double>(b - a);
    const Eigen::RowVectorXd xa = pose.row(a), xb = pose.row(b);
    const Eigen::RowVectorXd chord = (xb - xa) / n;
    const Eigen::RowVectorXd va = a >= 1 ? Eigen::RowVectorXd(xa - pose.row(a - 1)) : chord;
    const Eigen::RowVectorXd vb = b + 1 < T ? Eigen::RowVectorXd(pose.row(b + 1) - xb) : chord;
    for (Eigen::Index t = first; t < b; ++t) {
      const double s = static_cast<double>(t - a) / n, s2 = s * s, s3 = s2 * s;
      pose.row(t) = (2 * s3 - 3 * s2 + 1) * xa + (s3 - 2 * s2 + s) * n * va + (-2 * s3 + 3 * s2) * xb + (s3 - s2) * n * vb;
      ++repaired;
    }
  }
  return repaired;
}

// The rotation an inner frame t is expected to have from its neighbours.
Quat expected_rotation(const std::vector<Quat>& q, size_t t) { return slerp(q[t - 1], q[t + 1], 0.5); }

int repair_joint_spikes(Track& pose, Eigen::Index col) {
  const size_t T = static_cast<size_t>(pose.rows());
  std::vector<Quat> q(T);
  for (size_t t = 0; t < T; ++t) q[t] = axis_angle_to_quat(pose.block<1, 3>(static_cast<Eigen::Index>(t), col).transpose());
  // r[t]: how far and which way frame t's rotation is off its neighbours' halfway rotation; d its
  // angle. The ends stay 0: one side cannot tell a spike from a turn.
  std::vector<Vec3> r(T, Vec3::Zero());
  std::vector<double> d(T, 0.0);
  const auto measure = [&] {
    for (size_t t = 1; t + 1 < T; ++t) {
      r[t] = quat_to_axis_angle(expected_rotation(q, t).conjugate() * q[t]);
      d[t] = r[t].norm();
    }
  };
  measure();
  std::vector<double> sorted(d.begin() + 1, d.end() - 1);
  const size_t mid = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(mid), sorted.end());
  const double threshold = std::max(kSpikeRatio * sorted[mid], kSpikeFloor);
  // A spike pulls both neighbours' halfway rotations its way, so their r point back against its
  // own by about half its angle; a burst of real acceleration bends its neighbours the same way,
  // and a kink in the velocity (a stop, a hold that ends) leaves them straight.
  const auto echoes = [&](size_t t, size_t n) { return -r[n].dot(r[t]) > kSpikeEcho * d[t] * d[t]; };
  int repaired = 0;
  for (int pass = 0; pass < kSpikePasses; ++pass) {
    std::vector<size_t> spikes;
    for (size_t t = 1; t + 1 < T; ++t) {
      if (!(d[t] > threshold) || d[t - 1] > d[t] || d[t + 1] > d[t]) continue;
      if ((t > 1 && !echoes(t, t - 1)) || (t + 2 < T && !echoes(t, t + 1))) continue;
      if (!spikes.empty() && spikes.back() + 1 == t) continue;
      spikes.push_back(t);
    }
    if (spikes.empty()) break;
    std::vector<Quat> replacement;
    for (const size_t t : spikes) replacement.push_back(expected_rotation(q, t));
    for (size_t k = 0; k < spikes.size(); ++k) {
      const size_t t = spikes[k];
      const Eigen::Index row = static_cast<Eigen::Index>(t);
      const Vec3 reference = pose.block<1, 3>(row - 1, col).transpose();
      pose.block<1, 3>(row, col) = axis_angle_near(replacement[k], reference).transpose();
      q[t] = replacement[k];
    }
    repaired += static_cast<int>(spikes.size());
    measure();
  }
  return repaired;
}

}  // namespace

OutlierRepairCount repair_pose_outliers(Track& pose, double fps) {
  OutlierRepairCount count;
  if (pose.rows() < 4) return count;
  count.held_frames = repair_held_frames(pose, fps);
  for (Eigen::Index col = 0; col + 3 <= pose.cols(); col += 3) count.spikes += repair_joint_spikes(pose, col);
  return count;
}

}  // namespace mdn
