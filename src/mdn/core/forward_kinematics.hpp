// Forward kinematics: world positions (and rotations) of every joint and End Site.
//
// Contract. world(j) = world(parent) * [translation(f, j), rotation(f, j)], i.e. a joint's
// position is its parent's world transform applied to its local translation, and its rotation
// acts on its children. Positions are in the skeleton's file units.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "mdn/core/motion.hpp"

namespace mdn {

/// World positions of the joints (and, when `end_sites` is given, of the End Sites) of one pose.
void forward_kinematics(const Skeleton& skeleton, const Quat* rotations, const Vec3* translations,
                        Vec3* joint_positions, Vec3* end_site_positions = nullptr,
                        Quat* world_rotations = nullptr);

/// Joint positions of every frame: (frames * joints) x 3, frame-major.
Eigen::MatrixX3d joint_positions(const Motion& m);

}  // namespace mdn
