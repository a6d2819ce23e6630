// The leg IK that pins the feet on one frame: what `keep_contacts` (offline, feet/keep_contacts.hpp)
// and the stream's pinning (feet/foot_pin_stream.hpp) both do, each with its own weights and pins.
//
// Contract. `pin_legs` takes, per foot point of `rig` (feet/foot_rig.hpp), how strongly (0..1)
// it is held on frame f of `m`, where (file units), and where it is on that frame before pinning
// (file units, 3 values per point). Per leg: its ankle's point and the point the foot aims at
// (the first other point of the leg: the toe, else the tip). The ankle's target is its own pin
// blended with the aimed point's correction by the ankle's weight, so that where only the toe is
// held the ankle follows the toe's correction; a two-bone IK of hip and knee puts the ankle there
// in the plane through hip, knee and target (the knee's plane), the reach clamped to the leg's
// length. The foot keeps its world orientation, turned (the smallest rotation) to aim at the aimed
// point's target while that point is held. Only the legs' hip, knee and ankle rotations on frame f
// change. The result counts the legs pinned and, of them, those whose target was out of reach.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "mdn/core/motion.hpp"
#include "mdn/feet/foot_rig.hpp"

namespace mdn {

/// 0 below 0, 1 above 1, 3x^2 - 2x^3 between: the ease in and out of every pin.
inline double smoothstep(double x) { return x <= 0 ? 0 : x >= 1 ? 1 : x * x * (3 - 2 * x); }

struct LegsPinned {
  int pinned = 0, clamped = 0;
  /// File units: the most a fully held leg's ankle stood off its target (the target beyond the
  /// leg's reach, or a knee angle other than the one the target asks for).
  double shortfall = 0;
};

/// How a stream eases the knee, with no later frame to smooth its angle by (keep_contacts does):
/// the knee angle is blended from the estimate's to the one that holds the leg's points fully by
/// the leg's weight, not by the reach (which bends a nearly straight knee within a frame or two),
/// and that reach eases towards full extension over the last `soft` of the leg's length (a soft
/// IK: the foot falls short of a pin it could only reach with a locked knee).
struct KneeEase {
  double soft = 0.03;
};

/// `knee_change`, where given (radians, one per leg): each leg's knee angle is the estimate's
/// plus this, instead of the one its target asks for; the hip still aims the ankle at the target,
/// and a leg that no point holds but whose change is not 0 is bent by it, aimed at its own ankle.
/// `ease`, where given and `knee_change` is not: the knee eased as KneeEase says.
LegsPinned pin_legs(Motion& m, int f, const FootRig& rig, const std::vector<double>& weight, const std::vector<Vec3>& pin,
                    const Eigen::Ref<const Eigen::RowVectorXd>& points_now, const std::vector<double>* knee_change = nullptr,
                    const KneeEase* ease = nullptr);

/// Per leg, the change of knee angle (radians) from frame f's that pin_legs' target would ask for
/// with these weights and pins (0 where no point holds the leg); `m` is not changed. With
/// `ankle_per_radian`, per leg, how far (file units) the ankle moves along its aim per radian of
/// knee angle at that asked angle (0 where no point holds the leg): l1 l2 sin(angle) / reach,
/// which falls to 0 as the leg straightens.
std::vector<double> asked_knee_changes(const Motion& m, int f, const FootRig& rig, const std::vector<double>& weight,
                                       const std::vector<Vec3>& pin, const Eigen::Ref<const Eigen::RowVectorXd>& points_now,
                                       std::vector<double>* ankle_per_radian = nullptr);

/// The same on 3D keypoints (a rig of feet/foot_rig.hpp's keypoint overload, in the track's
/// units): the knee and ankle points move where the IK puts them, and the points of
/// `foot_of_leg[leg]` (the ankle's descendants in the layout: toes, heel) move with the foot,
/// rigidly about the ankle. Bones keep the frame's own lengths. A leg with a missing hip, knee or
/// ankle on frame f is left as it is. `knee_change` and `ease` as for pin_legs.
LegsPinned pin_keypoint_legs(Keypoints& k, int f, const FootRig& rig, const std::vector<std::vector<int>>& foot_of_leg,
                             const std::vector<double>& weight, const std::vector<Vec3>& pin, const Eigen::Ref<const Eigen::RowVectorXd>& points_now,
                             const std::vector<double>* knee_change = nullptr, const KneeEase* ease = nullptr);
std::vector<double> asked_knee_changes(const Keypoints& k, int f, const FootRig& rig, const std::vector<double>& weight,
                                       const std::vector<Vec3>& pin, const Eigen::Ref<const Eigen::RowVectorXd>& points_now,
                                       std::vector<double>* ankle_per_radian = nullptr);

}  // namespace mdn
