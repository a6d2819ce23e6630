// The feet over time: per foot point, its height above the ground and its speed, one series per
// clip, with the contacts detected on the first clip shaded (`mdn plot --feet`, the report).
//
// Contract. Every clip has the skeleton of the first (InputError naming `labels[i]` otherwise)
// and `rig` is found on it (feet/foot_rig.hpp). Heights are in mm above the first clip's ground
// (feet/contacts.hpp), speeds the 3D speed by central differences, mm/s. 3D keypoints alike:
// every clip in the first one's layout (a rig of it, feet/foot_rig.hpp), in the first one's unit
// (keypoint_unit_mm), a missing point a gap in its lines.
#pragma once

#include <string>
#include <vector>

#include "mdn/feet/contacts.hpp"
#include "mdn/viz/plot.hpp"

namespace mdn {

Figure foot_figure(const std::vector<Motion>& clips, const std::vector<std::string>& labels, const FootRig& rig);
Figure foot_figure(const std::vector<Keypoints>& clips, const std::vector<std::string>& labels, const FootRig& rig);

}  // namespace mdn
