#include "mdn/io/reference_pose.hpp"

#include <algorithm>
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

int frames_before_take(const Motion& m) {
  if (!has_reference_tpose(m)) return 0;
  return std::min(m.num_frames(), 1 + static_cast<int>(std::lround(m.fps() / 15.0)));
}

}  // namespace mdn
