#include "mdn/train/linear_init.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <random>

#include "mdn/nn/prior.hpp"

namespace mdn {

Eigen::MatrixXd position_metric(const TorchFk& fk, const PoseMatrix& poses, int samples, unsigned long long seed) {
  const int D = static_cast<int>(poses.cols());
  const int n = std::min<int>(samples, static_cast<int>(poses.rows()));
  std::mt19937_64 rng(seed);
  std::vector<int> idx(poses.rows());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  std::shuffle(idx.begin(), idx.end(), rng);
  PoseMatrix pick(n, D);
  for (int i = 0; i < n; ++i) pick.row(i) = poses.row(idx[i]);
  auto x = to_tensor(pick).set_requires_grad(true);
  const auto pos = fk.positions(x).reshape({n, -1});  // [n, 3J]
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(D, D);
  for (int64_t c = 0; c < pos.size(1); ++c) {
    auto g = torch::autograd::grad({pos.select(1, c).sum()}, {x}, {}, true)[0];  // row c of each sample's Jacobian
    const Eigen::MatrixXd G = to_matrix(g);
    M += G.transpose() * G;
  }
  return M / n;
}

LinearAutoencoder fit_linear_autoencoder(const PoseMatrix& X, int k, const Eigen::MatrixXd& metric, double w) {
  const int D = static_cast<int>(X.cols());
  LinearAutoencoder a;
  a.mean = X.colwise().mean().transpose();
  const Eigen::MatrixXd C0 = X.rowwise() - a.mean.transpose();
  const Eigen::MatrixXd C = C0.transpose() * C0 / static_cast<double>(std::max<Eigen::Index>(1, X.rows() - 1));
  Eigen::MatrixXd G = Eigen::MatrixXd::Identity(D, D);
  if (w > 0 && metric.rows() == D) G += w * metric;
  const Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(G).matrixL();  // G = L L^T
  const Eigen::MatrixXd A = L.transpose() * C * L;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
  Eigen::MatrixXd U(D, k);
  Eigen::VectorXd sd(k);
  for (int i = 0; i < k; ++i) {
    U.col(i) = es.eigenvectors().col(D - 1 - i);
    sd[i] = std::sqrt(std::max(1e-12, es.eigenvalues()[D - 1 - i]));
  }
  // z = diag(1/sd) U^T L^T (x - mean); x - mean = L^-T U diag(sd) z.
  a.encoder = sd.cwiseInverse().asDiagonal() * U.transpose() * L.transpose();
  a.decoder = L.transpose().triangularView<Eigen::Upper>().solve(U * sd.asDiagonal());
  return a;
}

}  // namespace mdn
