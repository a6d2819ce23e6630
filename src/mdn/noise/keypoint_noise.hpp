// Noise for keypoint tracks that looks like pose-estimator output, seeded and reproducible.
//
// Contract. Applied to every point seen in the clip (missing points stay missing), in the
// track's units divided by `unit` (so that sigmas are given in mm for 3D tracks in metres or mm,
// in pixels for 2D; eval/keypoint_metrics.hpp's keypoint_unit):
//  - jitter: i.i.d. N(0, sigma) per coordinate and frame;
//  - drift: white N(0, 1) per coordinate filtered by a Gaussian of `drift_time` seconds and
//    rescaled to a stationary standard deviation `drift_sigma` (an estimator's slow error);
//  - outliers: with probability `outlier_probability` per point and frame, a displacement of
//    `outlier_magnitude` in a uniformly random direction;
//  - swaps: with probability `swap_probability` per frame a run of 1 to `swap_max_frames` frames
//    starts where the left and right points of one limb (arm or leg, by their names) trade places;
//  - missing: with probability `missing_probability` per point and frame a run of 1 to
//    `missing_max_frames` frames starts where the point is not detected (NaN, confidence 0).
// The "estimator" preset is drift 20, jitter 10, outliers 0.005 x 150, swaps 0.005, missing 0.01.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdn/core/keypoints.hpp"

namespace mdn {

struct KeypointNoiseSpec {
  double sigma = 20;
  double drift_sigma = 0, drift_time = 0.3;
  double outlier_probability = 0, outlier_magnitude = 150;
  double swap_probability = 0;
  int swap_max_frames = 5;
  double missing_probability = 0;
  int missing_max_frames = 5;
};

/// "gaussian" (jitter only) or "estimator" (the preset above); std::invalid_argument otherwise.
KeypointNoiseSpec keypoint_noise_preset(const std::string& name);
/// `spec` with its jitter and drift sigmas times `sigma_scale` and its outlier, swap and missing
/// rates times `rate_scale` (a noise level: the estimator preset at 1.5 gives an input MPJPE
/// near 60 mm on the shared clips).
KeypointNoiseSpec scaled_keypoint_noise(KeypointNoiseSpec spec, double sigma_scale, double rate_scale = 1.0);
std::string describe(const KeypointNoiseSpec& spec);

/// Pairs (left, right) of points of the layout that name the two sides of one limb joint.
std::vector<std::pair<int, int>> limb_pairs(const KeypointLayout& layout, bool arms);

/// `affected` (optional) receives frames x points flags: 1 where the point was swapped or missed.
Keypoints noisy_keypoints(const Keypoints& clean, const KeypointNoiseSpec& spec, double unit, unsigned long long seed,
                          std::vector<std::uint8_t>* affected = nullptr);

}  // namespace mdn
