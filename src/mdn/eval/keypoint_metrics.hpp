// Metrics of a keypoint track against its clean version, SmoothNet's definitions.
//
// Contract. `clean` and `estimate` have the same layout, frames and dimension. Over the points
// seen in the clean track (and finite in the estimate), in the tracks' unit times `unit`:
//  - MPJPE: the mean distance;
//  - PA-MPJPE: the same after each frame of the estimate is aligned to the clean frame by the
//    similarity (rotation, uniform scale, translation) that fits it best (Umeyama 1991);
//  - accel: the mean distance between second differences, per frame^2, on frames whose three
//    neighbours are seen;
//  - bone std: per bone of the layout, the standard deviation over frames of its length in the
//    estimate, averaged over bones (`clean_bone_std`: the same of the clean track).
// `keypoint_unit` gives the multiplier to report 3D tracks in mm: 1000 where the median bone of
// the clean track is shorter than 2 (metres), else 1; 2D tracks stay in pixels (1).
#pragma once

#include <cstdint>
#include <vector>

#include "mdn/core/keypoints.hpp"

namespace mdn {

struct KeypointMetrics {
  double mpjpe = 0, pa_mpjpe = 0, accel = 0, bone_std = 0, clean_bone_std = 0;
  long points = 0;  // point-frames measured
  std::vector<double> per_frame_mpjpe, per_frame_accel;  // times unit; NaN on frames with no usable point
};

double keypoint_unit(const Keypoints& clean);
KeypointMetrics measure_keypoints(const Keypoints& clean, const Keypoints& estimate, double unit);
/// MPJPE (times `unit`) over the point-frames flagged in `mask` (frames x points) and seen in the
/// clean track, and their count.
double masked_mpjpe(const Keypoints& clean, const Keypoints& estimate, const std::vector<std::uint8_t>& mask, double unit, long* count);

}  // namespace mdn
