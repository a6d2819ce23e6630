#include "mdn/core/motion_analysis.hpp"

#include <cmath>

namespace mdn {

bool has_reference_tpose(const Motion& m) {
  const auto& src = m.source();
  if (!src || src->format != "bvh" || m.num_frames() < 2 || m.source_row(0) != 0 || m.source_row(1) != 1) return false;
  const Skeleton& sk = m.skeleton();
  const Joint& root = sk.joint(0);
  bool root_zero0 = true, root_zero1 = true, any_rot = false;
  for (size_t i = 0; i < root.channels.size(); ++i) {
    if (!is_rotation(root.channels[i])) continue;
    any_rot = true;
    root_zero0 = root_zero0 && src->values(0, sk.channel_offset(0) + i) == 0.0;
    root_zero1 = root_zero1 && src->values(1, sk.channel_offset(0) + i) == 0.0;
  }
  if (!any_rot || !root_zero0 || root_zero1) return false;
  for (int j = 0; j < sk.num_joints(); ++j)
    for (size_t i = 0; i < sk.joint(j).channels.size(); ++i)
      if (is_rotation(sk.joint(j).channels[i]) && std::abs(src->values(0, sk.channel_offset(j) + i)) > 15.0) return false;
  return true;
}

std::vector<int> animated_joints(const Motion& m, int begin, int end, double tolerance_rad) {
  if (end < 0) end = m.num_frames();
  std::vector<int> out;
  if (end <= begin) return out;
  const double tol_t = 1e-6 * std::max(1e-9, m.skeleton().rest_height());
  for (int j = 0; j < m.num_joints(); ++j) {
    bool moves = false;
    for (int f = begin + 1; f < end && !moves; ++f)
      moves = rotation_angle_between(m.rotation(f, j), m.rotation(begin, j)) > tolerance_rad ||
              (m.translation(f, j) - m.translation(begin, j)).norm() > tol_t;
    if (moves) out.push_back(j);
  }
  return out;
}

}  // namespace mdn
