#include "mdn/core/motion_analysis.hpp"

#include <cmath>

namespace mdn {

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
