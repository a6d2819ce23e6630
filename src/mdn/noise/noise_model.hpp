// Noise models for body-pose tracks, each seeded and reproducible.
//
// Contract. Noise is added to a pose matrix (frames x 3K, axis-angle radians, see
// data/pose_vector.hpp) sampled at `fps`:
//  - gaussian:   i.i.d. N(0, sigma) on every component (the paper's model, sigma 0.1);
//  - correlated: white N(0, 1) filtered by a Gaussian kernel of standard deviation
//                `correlation_time` seconds, rescaled to a stationary standard deviation sigma:
//                slow jitter as a pose estimator produces it;
//  - spikes:     with probability `spike_probability` per frame and joint, a rotation of
//                `spike_magnitude` radians about a uniformly random axis (outliers);
//  - dropout:    runs of frames held at the last good value (a tracker under occlusion): a run
//                starts at each frame with probability `dropout_probability` and lasts a number
//                of frames uniform in [1, dropout_max_frames]; applies to the whole pose;
//  - mixture:    one of the above per window, drawn uniformly (training only).
// Root noise (optional, `root_position_sigma` in file units, `root_rotation_sigma` radians) is
// applied to a Motion by `add_root_noise`.
//
// Space (PROTOCOL.md). "axis-angle": the perturbations are added to the axis-angle vectors (the
// paper's noise; spikes compose on the parent side). "rotation": each joint's rotation becomes
// R exp([e]x), the perturbation e (the same draws) applied in the joint's own frame, so that the
// noise is the same on every joint whatever rest rotation its local frame carries; the result is
// the axis-angle vector nearest the clean one. Dropout holds frames in either space.
// `default_noise_space` picks axis-angle on skeletons whose local frames are aligned with their
// parents' in the clip's poses (median body-joint rotation angle below 30 degrees: CMU, SMPL),
// rotation otherwise (Bandai's frames carry 90-180 degree rest rotations); on aligned skeletons the
// two agree to first order.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/data/pose_vector.hpp"

namespace mdn {

enum class NoiseKind { Gaussian, Correlated, Spikes, Dropout };
enum class NoiseSpace { AxisAngle, Rotation };

struct NoiseSpec {
  NoiseKind kind = NoiseKind::Gaussian;
  double sigma = 0.1;
  double correlation_time = 0.1;  // seconds
  double spike_probability = 0.02;
  double spike_magnitude = 0.5;   // radians
  double dropout_probability = 0.02;
  int dropout_max_frames = 10;
  double root_position_sigma = 0.0;
  double root_rotation_sigma = 0.0;
  NoiseSpace space = NoiseSpace::AxisAngle;
};

/// "axis-angle" | "rotation"; std::invalid_argument otherwise.
NoiseSpace parse_noise_space(const std::string& name);
std::string noise_space_name(NoiseSpace s);
/// See above: axis-angle where the median local rotation angle of `joints` over the clips' frames is below 30 degrees.
NoiseSpace default_noise_space(const std::vector<const Motion*>& clips, const std::vector<int>& joints);
/// The same from body-pose matrices (their rows' rotations).
NoiseSpace default_noise_space(const std::vector<PoseMatrix>& poses);

/// "gaussian" | "correlated" | "spikes" | "dropout"; std::invalid_argument otherwise.
NoiseKind parse_noise_kind(const std::string& name);
std::string noise_kind_name(NoiseKind k);
/// One line describing the model and its parameters.
std::string describe(const NoiseSpec& spec);

void add_noise(PoseMatrix& pose, double fps, const NoiseSpec& spec, std::mt19937_64& rng);
/// Root position and orientation noise on every frame of m (no-op when both sigmas are 0).
void add_root_noise(Motion& m, const NoiseSpec& spec, std::mt19937_64& rng);

/// The motion with noise on `joints` (and on the root when the spec asks), seeded.
Motion noisy_motion(const Motion& clean, const std::vector<int>& joints, const NoiseSpec& spec, unsigned long long seed);

}  // namespace mdn
