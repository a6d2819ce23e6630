// `--keep-contacts`: after denoising, each foot is pinned where it touches the ground.
//
// Contract. For each foot point (feet/foot_rig.hpp) and each run of contact in `contacts` (same
// frames as `estimate`), the pin is the mean of the estimate's positions of that point over the
// run. The point's target is the pin inside the run and, over `blend_s` seconds on either side,
// a smoothstep blend from its own position to the pin, so that nothing pops at a contact's edges.
// Per leg and frame, the two-bone IK of feet/leg_ik.hpp puts the ankle on its target (the
// ankle's pin blended with the toe's or tip's correction) and aims the foot. Only the hip, knee
// and ankle rotations of the legs change: bone lengths, the root and every other joint are the
// estimate's. A stream pins by feet/foot_pin_stream.hpp instead, which needs no later frame.
#pragma once

#include "mdn/feet/contacts.hpp"

namespace mdn {

struct KeepContactsReport {
  long frames_pinned = 0;   // leg-frames the IK changed
  long unreachable = 0;     // of them, where the target lay beyond the leg's reach
};

Motion keep_contacts(const Motion& estimate, const FootRig& rig, const FootContacts& contacts, double blend_s = 0.15,
                     KeepContactsReport* report = nullptr);

}  // namespace mdn
