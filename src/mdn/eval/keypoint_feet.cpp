#include "mdn/eval/keypoint_feet.hpp"

namespace mdn {

KeypointFeet clean_feet_of(const Keypoints& clean) {
  KeypointFeet k;
  if (clean.dims() != 3) return k;
  k.rig = find_foot_rig(clean.layout());
  if (k.rig.empty()) return k;
  k.unit_mm = keypoint_unit_mm(clean, k.rig);
  k.clean_mm = foot_point_positions(clean, k.rig) * k.unit_mm;
  k.contacts = detect_contacts(k.clean_mm, clean.fps(), find_up_axis(clean, k.rig));
  return k;
}

FootMetrics KeypointFeet::measure(const Keypoints& estimate) const {
  return measure_feet(clean_mm, contacts, foot_point_positions(estimate, rig) * unit_mm, estimate.fps());
}

}  // namespace mdn
