// Metrics of whole clips against their clean version, for `mdn report` and `mdn eval --clean`:
// the same definitions as the protocol's windows (eval/metrics.hpp) applied to every frame (MSE
// geodesic on skeletons whose frames carry large rest rotations, as PROTOCOL.md's tables), with
// the clean clip's root and non-body joints used for both, plus the curves a report draws, and
// the foot metrics (feet/foot_metrics.hpp) on the clean clip's contacts where it has legs, on the
// estimate as it is (its own root: skating is a fact of the world positions a user sees).
#pragma once

#include <string>
#include <vector>

#include "mdn/eval/metrics.hpp"
#include "mdn/eval/protocol.hpp"

namespace mdn {

struct ClipComparison {
  MethodRow row;                      // method = the label
  WindowMetrics metrics;
  std::vector<double> speed_mm, accel_mm;  // per frame: mean over joints of |dp| and |d2p| (mm/frame, mm/frame^2)
  std::vector<double> accel_error_mm;      // per frame: the accel metric (eval/metrics.hpp), mm/frame^2
  bool has_feet = false;                   // row.feet holds the foot metrics
};

/// InputError naming `name` when `estimate` does not have the clean clip's joints, frames or rate.
void check_comparable(const Motion& clean, const Motion& estimate, const std::string& name);
ClipComparison compare_clip(const Motion& clean, const Motion& estimate, const std::vector<int>& joints, const std::string& label);

/// Speed and acceleration magnitude curves of a motion (positions in mm).
void motion_speed_accel(const Motion& m, std::vector<double>& speed, std::vector<double>& accel);

}  // namespace mdn
