// The foot metrics of keypoint tracks measured against a clean one (`mdn eval --clean`, `mdn
// report` on keypoint files): docs/feet.md's skate, skating ratio and penetration on the foot
// points of the layout (feet/foot_rig.hpp's keypoint overload), against the contacts detected on
// the clean track, in mm (the track's unit from its legs' length).
//
// Contract. `clean_feet_of` is empty (no rig) for 2D tracks and layouts without legs; `measure`
// then is never called. The estimate has the clean track's layout, dimension and frames.
#pragma once

#include <Eigen/Core>

#include "mdn/core/keypoints.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/feet/foot_metrics.hpp"

namespace mdn {

struct KeypointFeet {
  FootRig rig;
  double unit_mm = 1;
  Eigen::MatrixXd clean_mm;
  FootContacts contacts;
  bool empty() const { return rig.empty(); }
  FootMetrics measure(const Keypoints& estimate) const;
};

KeypointFeet clean_feet_of(const Keypoints& clean);

}  // namespace mdn
