// Reconstruction figures of a trained prior on pose clips (posterior mean, no sampling), and the
// joint-position function both the prior rows and the PCA rows use, so that they are measured
// by the same forward kinematics.
#pragma once

#include "mdn/eval/reconstruction.hpp"
#include "mdn/nn/prior.hpp"

namespace mdn {

ReconstructionFigures prior_figures(const Prior& prior, const std::vector<PoseMatrix>& clips);
/// Joint positions in mm (frames x 3J) of body poses through the prior's FK (root at the origin).
Eigen::MatrixXd prior_positions_mm(const Prior& prior, const PoseMatrix& pose);

}  // namespace mdn
