// Facts about a clip that several commands need: which joints move, and per-joint rotation ranges.
// (Whether frame 0 is the cgspeed reference T-pose is a fact of the file: io/reference_pose.hpp.)
#pragma once

#include <vector>

#include "mdn/core/motion.hpp"

namespace mdn {

/// The joint that carries the body's place and heading: the root, or, where the root holds still
/// (rotation and translation the same in every frame) and has exactly one child joint whose
/// translation moves (it carries the body's position), that child, and so on down: Bandai's static
/// `joint_Root` above `Hips`. Its rotation is the root orientation
/// and its translation the root position of every protocol; the joints above it never move.
int motion_root(const Motion& m);

/// Joints whose local rotation moves by more than `tolerance_rad` (geodesic, from the first
/// frame) in frames [begin, end), or whose translation moves by more than 1e-6 of the rest height.
std::vector<int> animated_joints(const Motion& m, int begin = 0, int end = -1, double tolerance_rad = 1e-3);
/// The test `animated_joints` makes: joint j at frame fa of `a` against frame fr of `ref`.
bool joint_moved(const Motion& a, int fa, const Motion& ref, int fr, int j, double tolerance_rad = 1e-3);

}  // namespace mdn
