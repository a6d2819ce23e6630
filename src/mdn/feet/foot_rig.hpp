// The legs and feet of a skeleton, found by joint name and by the tree, and the foot points whose
// contacts with the ground every foot metric and `--keep-contacts` work on.
//
// Contract. A leg is hip -> knee -> ankle: the ankle is a joint named like a foot ("foot",
// "ankle", "toe", "ball", "heel", any case) whose parent is not, the knee its parent, the hip the
// knee's parent (a chain whose knee or ankle sits at zero offset from its parent, a twist joint,
// is refused); the toe is the ankle's first child joint named like a foot, if any; the tip is the
// End Site at the end of the foot (of the toe, else of the ankle), if any. Without such names, the
// two lowest leaf joints of the rest pose along +Y that lie at least three joints below the
// branching (the BVH convention) are the ankles. `ankles` given by the user (joint names) replace
// both rules; an unknown name is an InputError naming `file`. Foot points are, per leg, the
// ankle, the toe and the tip (those that exist), in leg order.
//
// The up axis of a motion is the world axis (0 x, 1 y, 2 z) nearest to the mean direction from the
// ankles to the hips over its frames, with its sign: Y for BVH, Z for AMASS.
// Keypoint layouts have legs by the same names over their bones (the overloads below).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mdn/core/keypoints.hpp"
#include "mdn/core/motion.hpp"

namespace mdn {

struct Leg {
  int hip = -1, knee = -1, ankle = -1, toe = -1;
  int tip = -1;  // End Site index, or -1
};

struct FootPoint {
  int leg = 0;
  int joint = -1;     // a joint, or -1 when the point is an End Site
  int end_site = -1;  // an End Site, or -1
  std::string name;   // the joint's name, or "<joint> tip"
};

struct FootRig {
  std::vector<Leg> legs;
  std::vector<FootPoint> points;
  bool empty() const { return legs.empty(); }
};

FootRig find_foot_rig(const Skeleton& skeleton, const std::vector<std::string>& ankles = {}, const std::string& file = "clip");

/// The rig `--keep-contacts` pins: find_foot_rig's, and an InputError naming `file` where it finds no legs.
FootRig legs_to_pin(const Skeleton& skeleton, const std::vector<std::string>& ankles, const std::string& file);

struct UpAxis {
  int axis = 1;
  double sign = 1;
  /// The two other axes, in increasing order.
  int h0() const { return axis == 0 ? 1 : 0; }
  int h1() const { return axis == 2 ? 1 : 2; }
};
UpAxis find_up_axis(const Motion& motion, const FootRig& rig);
/// Point p of frame f of 3D keypoints.
inline Vec3 keypoint_at(const Keypoints& k, int f, int p) { return Vec3(k.point(f, p)[0], k.point(f, p)[1], k.point(f, p)[2]); }

/// Of 3D keypoints (the default axis for 2D or without legs).
UpAxis find_up_axis(const Keypoints& keypoints, const FootRig& rig);

/// The legs of a keypoint layout by the same names, over its bones (a point's parent: the first
/// bone that ends at it): an ankle is a foot-like point whose parent is not, with a knee and a hip
/// above it; its toe the first foot-like point a bone leads to from it (a big toe, a heel, a foot
/// index). Joints index the layout's points; keypoints have no End Sites, so no tips. Layouts
/// without such names (coco-17 has ankles; a custom layout p0, p1, ... has none) have no legs.
FootRig find_foot_rig(const KeypointLayout& layout);

/// Per leg of a keypoint rig, the points a bone path leads to from its ankle in the layout (its
/// foot: toes, heel; the ankle excluded): what the leg IK carries with the foot.
std::vector<std::vector<int>> feet_of_legs(const KeypointLayout& layout, const FootRig& rig);

/// Foot point positions of keypoints, frames x (3 * points), in the track's own units (NaN where
/// a point is missing).
Eigen::MatrixXd foot_point_positions(const Keypoints& keypoints, const FootRig& rig);

/// Millimetres per unit of a 3D keypoint track, from its legs' median length (hip to knee to
/// ankle): under 5 units metres (1000), under 300 centimetres (10), else millimetres (1).
double keypoint_unit_mm(const Keypoints& keypoints, const FootRig& rig);

/// The rig `--keep-contacts` pins on keypoints: InputError naming `file` for 2D points (they have
/// no ground) or a layout without legs.
FootRig keypoint_legs_to_pin(const KeypointLayout& layout, const std::string& file);

/// Foot point positions in mm (file units where the unit is unknown): frames x (3 * points).
Eigen::MatrixXd foot_point_positions_mm(const Motion& motion, const FootRig& rig);

}  // namespace mdn
