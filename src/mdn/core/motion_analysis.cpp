#include "mdn/core/motion_analysis.hpp"

#include <cmath>

namespace mdn {

int motion_root(const Motion& m) {
  const Skeleton& sk = m.skeleton();
  auto still = [&](int j, bool rotation_too) {
    for (int f = 1; f < m.num_frames(); ++f)
      if ((rotation_too && m.rotation(f, j).coeffs() != m.rotation(0, j).coeffs()) || m.translation(f, j) != m.translation(0, j)) return false;
    return true;
  };
  int r = 0;
  while (r < sk.num_joints() && m.num_frames() > 1 && still(r, true)) {
    const auto kids = sk.children(r);
    if (kids.size() != 1 || still(kids.front(), false)) break;
    r = kids.front();
  }
  return r;
}

bool joint_moved(const Motion& a, int fa, const Motion& ref, int fr, int j, double tolerance_rad) {
  const double tol_t = 1e-6 * std::max(1e-9, ref.skeleton().rest_height());
  return rotation_angle_between(a.rotation(fa, j), ref.rotation(fr, j)) > tolerance_rad || (a.translation(fa, j) - ref.translation(fr, j)).norm() > tol_t;
}

std::vector<int> animated_joints(const Motion& m, int begin, int end, double tolerance_rad) {
  if (end < 0) end = m.num_frames();
  std::vector<int> out;
  if (end <= begin) return out;
  for (int j = 0; j < m.num_joints(); ++j) {
    bool moves = false;
    for (int f = begin + 1; f < end && !moves; ++f) moves = joint_moved(m, f, m, begin, j, tolerance_rad);
    if (moves) out.push_back(j);
  }
  return out;
}

}  // namespace mdn
