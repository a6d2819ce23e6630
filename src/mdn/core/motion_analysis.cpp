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
