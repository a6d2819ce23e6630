#include "mdn/eval/pca.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace mdn {

Pca Pca::fit(const Eigen::MatrixXd& X, int k) {
  if (X.rows() < 2 || k < 1 || k > X.cols()) throw std::invalid_argument("PCA needs at least 2 rows and 1 <= k <= D");
  Pca p;
  p.mean = X.colwise().mean().transpose();
  const Eigen::MatrixXd C = X.rowwise() - p.mean.transpose();
  const Eigen::MatrixXd cov = (C.transpose() * C) / static_cast<double>(X.rows() - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov);
  const int D = static_cast<int>(X.cols());
  p.components.resize(D, k);
  p.variances.resize(k);
  for (int i = 0; i < k; ++i) {  // eigenvalues are ascending
    p.components.col(i) = es.eigenvectors().col(D - 1 - i);
    p.variances[i] = std::max(0.0, es.eigenvalues()[D - 1 - i]);
  }
  return p;
}

Eigen::MatrixXd Pca::project(const Eigen::MatrixXd& X) const { return (X.rowwise() - mean.transpose()) * components; }

Eigen::MatrixXd Pca::reconstruct(const Eigen::MatrixXd& Z) const { return (Z * components.transpose()).rowwise() + mean.transpose(); }

}  // namespace mdn
