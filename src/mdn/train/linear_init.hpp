// The linear autoencoder that initialises the prior's linear path: the top `latent` principal
// directions of the training poses in the metric G = I + w M, where M = E[J^T J] is the mean
// Gram matrix of the Jacobian of joint positions (metres) with respect to the pose, so that
// w = 0 is plain PCA and w > 0 also keeps the directions that move joints far. Codes are
// whitened (unit variance on the training poses).
// Measured on the CMU test split (docs/models.md): plain PCA-28 reconstructs with MSE 0.00123
// and MPJPE 42.5 mm, the metric with w = 0.5 with MSE 0.00175 and MPJPE 17.1 mm.
#pragma once

#include <Eigen/Core>

#include "mdn/data/pose_vector.hpp"
#include "mdn/nn/torch_fk.hpp"

namespace mdn {

struct LinearAutoencoder {
  Eigen::VectorXd mean;     // D
  Eigen::MatrixXd encoder;  // latent x D
  Eigen::MatrixXd decoder;  // D x latent
};

/// E[J^T J] over up to `samples` poses of `poses` (D x D).
Eigen::MatrixXd position_metric(const TorchFk& fk, const PoseMatrix& poses, int samples, unsigned long long seed);
LinearAutoencoder fit_linear_autoencoder(const PoseMatrix& poses, int latent, const Eigen::MatrixXd& metric, double weight);

}  // namespace mdn
