// Linear PCA of pose vectors: the baseline every pose prior must beat, and the initialisation of
// the prior's linear path.
//
// Contract. Fitted on a frames x D matrix; `components` are the top eigenvectors of the sample
// covariance (columns, unit norm, by decreasing variance); `variances` their eigenvalues.
#pragma once

#include <Eigen/Core>

namespace mdn {

struct Pca {
  Eigen::VectorXd mean;
  Eigen::MatrixXd components;  // D x k
  Eigen::VectorXd variances;   // k

  static Pca fit(const Eigen::MatrixXd& data, int k);
  Eigen::MatrixXd project(const Eigen::MatrixXd& data) const;       // frames x k
  Eigen::MatrixXd reconstruct(const Eigen::MatrixXd& codes) const;  // frames x D
};

}  // namespace mdn
