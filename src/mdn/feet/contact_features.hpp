// What the learned contact detector (feet/contact_net.hpp) reads of a clip's foot points.
//
// Contract. `positions` is frames x (3 * points) in mm at `kContactNetFps` (feet/foot_rig.hpp),
// `point_leg[k]` the leg of point k. The result holds, per point, a kContactFeatures x frames
// matrix, one row per channel, frame by frame (h: height along `up`, v: velocity by central
// differences, one-sided at the ends, in mm/frame; the floor of a point is the 5th percentile of
// its height over the clip, linearly interpolated; the ground the lowest floor; jitter the robust
// white-noise level of all coordinates, median |third difference| / (0.6745 sqrt 20)):
//   0 (h - floor) / 100      1 (h - ground) / 100     2 |v horizontal| / 30    3 v up / 30
//   4 jitter / 30            5 min over all points of (h - ground) / 100
//   6, 7 min over the points of this leg, of the other legs, of (h - ground) / 100
//   8, 9 min over the points of this leg, of the other legs, of |v| / 30
// With one leg, "the other legs" is that leg. No frame reads anything but the clip's own values.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "mdn/feet/foot_rig.hpp"

namespace mdn {

inline constexpr int kContactFeatures = 10;
inline constexpr double kContactNetFps = 30;

std::vector<Eigen::MatrixXf> contact_features(const Eigen::MatrixXd& positions, const std::vector<int>& point_leg, UpAxis up);

/// Robust white-noise level of the coordinates (mm): median |third difference| / (0.6745 sqrt 20).
double coordinate_jitter_mm(const Eigen::MatrixXd& positions);

}  // namespace mdn
