// Reconstruction figures of a pose prior (or of PCA) on one split: pose MSE (axis-angle),
// MPJPE in millimetres, and the distribution of latent distances between successive frames.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mdn/data/pose_vector.hpp"
#include "mdn/eval/pca.hpp"

namespace mdn {

struct ReconstructionFigures {
  double mse = 0;
  double mpjpe_mm = 0;
  double latent_step_mean = 0;  // mean latent distance between successive frames
  double latent_step_cv = 0;    // its coefficient of variation
  long frames = 0;
};

/// Mean and coefficient of variation of |z[t+1] - z[t]| over the clips' latent tracks.
std::pair<double, double> latent_step_stats(const std::vector<Eigen::MatrixXd>& latent_tracks);

/// PCA of `k` components fitted on `train`, measured on `clips`; `positions` maps a pose matrix
/// to joint positions (frames x 3J, mm) for MPJPE.
ReconstructionFigures pca_figures(const Pca& pca, const std::vector<PoseMatrix>& clips,
                                  const std::function<Eigen::MatrixXd(const PoseMatrix&)>& positions_mm);

/// Mean Euclidean distance per joint between two frames x 3J position matrices.
double mean_joint_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace mdn
