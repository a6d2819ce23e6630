// Left/right mirroring of body poses, for augmentation.
//
// Contract. Joints are paired by name (lShldr/rShldr, LeftArm/RightArm, left_hip/right_hip,
// Foot_L/Foot_R, ...); unpaired joints map to themselves. The mirror plane is found from the rest
// offsets: the axis along which paired offsets are opposite while the other components agree.
// Mirroring reflects every local rotation through that plane (axis-angle v -> -M v, M the
// reflection) and swaps the paired joints. A skeleton whose pairs are not symmetric within 10% of
// their offset lengths has no mirror (`valid` false).
#pragma once

#include <string>
#include <vector>

#include "mdn/core/skeleton.hpp"
#include "mdn/data/pose_vector.hpp"

namespace mdn {

struct Mirror {
  bool valid = false;
  int axis = 0;                  // 0 = X, 1 = Y, 2 = Z
  std::vector<int> partner;      // per position in the selection: the mirrored position
  std::string reason;            // why it is not valid
};

/// The mirror of a body-joint selection.
Mirror find_mirror(const Skeleton& skeleton, const std::vector<int>& body_joints);
/// The name of the mirror partner ("" when none).
std::string mirrored_name(const std::string& name);
PoseMatrix mirror_pose(const PoseMatrix& pose, const Mirror& mirror);

}  // namespace mdn
