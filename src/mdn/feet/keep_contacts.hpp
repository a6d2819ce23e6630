// `--keep-contacts`: after denoising, each foot is pinned where it touches the ground.
//
// Contract. For each foot point (feet/foot_rig.hpp) and each run of contact in `contacts` (same
// frames as `estimate`), the pin is the mean of the estimate's positions of that point over the
// run. The point's target is the pin inside the run and, over `blend_s` seconds on either side,
// a smoothstep blend from its own position to the pin, so that nothing pops at a contact's edges.
// Per leg and frame, the two-bone IK of feet/leg_ik.hpp puts the ankle on its target (the
// ankle's pin blended with the toe's or tip's correction) and aims the foot. Only the hip, knee
// and ankle rotations of the legs change: bone lengths, the root and every other joint are the
// estimate's. The knee angle each frame's IK asks for changes fastest where the leg is nearly
// straight (a heel strike), and would pop there: its change from the estimate's is smoothed over
// time (a second-difference penalty of time scale `knee_smooth_s`, no smoothing at 0). On frames
// where a point of the leg is fully held, the asked change weighs as the ankle's miss in
// millimetres that departing from it costs, so that a held foot stays on its pin where the knee
// is bent and a nearly straight knee, which moves the ankle little, is smoothed; frames just
// outside a blend may bend the knee slightly, aimed at the estimate's own ankle.
// A stream pins by feet/foot_pin_stream.hpp instead, which needs no later frame. 3D keypoints are
// pinned alike (the overload below). With `report`, it also says what the pins did.
#pragma once

#include "mdn/feet/contacts.hpp"

namespace mdn {

struct KeepContactsReport {
  long frames_pinned = 0;   // leg-frames the IK changed
  long unreachable = 0;     // of them, where the target lay beyond the leg's reach
  /// Leg-frames where a point of the leg was fully held and its ankle stood over 1 mm off its
  /// target (the target beyond the leg's reach, or a nearly straight knee smoothed), and the most
  /// it did (mm).
  long held_short = 0;
  double max_shortfall_mm = 0;
  int points = 0;           // foot points
  long contact_frames = 0;  // point-frames in contact
  long point_frames = 0;
  /// Foot skate (feet/foot_metrics.hpp: the mean horizontal step, mm per frame, over consecutive
  /// frames of a contact) of the estimate, and of the result, on `contacts`.
  double skate_before_mm = 0, skate_after_mm = 0;
};

Motion keep_contacts(const Motion& estimate, const FootRig& rig, const FootContacts& contacts, double blend_s = 0.15,
                     KeepContactsReport* report = nullptr, double knee_smooth_s = 0.06);

/// The same on 3D keypoints (no missing point) with a rig of the layout (feet/foot_rig.hpp),
/// `unit_mm` millimetres per unit of the track: the knee and ankle points move where the leg IK
/// puts them, the ankle's descendants in the layout (toes, heel) with the foot; every other
/// point, and every bone's length on each frame, stays the estimate's.
Keypoints keep_contacts(const Keypoints& estimate, const FootRig& rig, const FootContacts& contacts, double unit_mm, double blend_s = 0.15,
                        KeepContactsReport* report = nullptr, double knee_smooth_s = 0.06);

}  // namespace mdn
