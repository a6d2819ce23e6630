// The leg IK that pins a foot: what `keep_contacts` (offline, feet/keep_contacts.hpp) and the
// stream's pinning (feet/foot_pin_stream.hpp) both do to one leg on one frame.
//
// Contract. `pin` says, for one leg on frame f of `m`, how strongly (0..1) its ankle and the point
// the foot aims at (the toe, else the tip) are held, where (file units), and where the aimed point
// is on that frame before pinning. The ankle's target is its own pin blended with the aimed
// point's correction by the ankle's weight, so that where only the toe is held the ankle follows
// the toe's correction; a two-bone IK of hip and knee puts the ankle there in the plane through
// hip, knee and target (the knee's plane), the reach clamped to the leg's length. The foot keeps
// its world orientation, turned (the smallest rotation) to aim at the aimed point's target while
// that point is held. Only the leg's hip, knee and ankle rotations on frame f change.
#pragma once

#include "mdn/core/motion.hpp"
#include "mdn/feet/foot_rig.hpp"

namespace mdn {

struct LegPin {
  double ankle_weight = 0, aim_weight = 0;
  Vec3 ankle_pin = Vec3::Zero(), aim_pin = Vec3::Zero();
  Vec3 aim_now = Vec3::Zero();
  bool has_ankle = false, has_aim = false;
  bool held() const { return (has_ankle && ankle_weight > 0) || (has_aim && aim_weight > 0); }
};

/// 0 below 0, 1 above 1, 3x^2 - 2x^3 between: the ease in and out of every pin.
inline double smoothstep(double x) { return x <= 0 ? 0 : x >= 1 ? 1 : x * x * (3 - 2 * x); }

enum class LegPinResult { Untouched, Pinned, Clamped };

LegPinResult pin_leg(Motion& m, int f, const Leg& leg, const LegPin& pin);

/// The foot points of leg `li` that pin it: its ankle's, and the first other one (toe, else tip); -1 where absent.
void leg_points(const FootRig& rig, int li, int* ankle_point, int* aim_point);

}  // namespace mdn
