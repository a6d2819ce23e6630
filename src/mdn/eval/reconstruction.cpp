#include "mdn/eval/reconstruction.hpp"

#include <cmath>

namespace mdn {

std::pair<double, double> latent_step_stats(const std::vector<Eigen::MatrixXd>& tracks) {
  double s = 0, s2 = 0;
  long n = 0;
  for (const auto& z : tracks)
    for (Eigen::Index t = 1; t < z.rows(); ++t) {
      const double d = (z.row(t) - z.row(t - 1)).norm();
      s += d;
      s2 += d * d;
      ++n;
    }
  if (n == 0) return {0, 0};
  const double mean = s / n;
  return {mean, mean > 0 ? std::sqrt(std::max(0.0, s2 / n - mean * mean)) / mean : 0};
}

double mean_joint_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::Index J = a.cols() / 3;
  double s = 0;
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index j = 0; j < J; ++j) s += (a.block<1, 3>(r, 3 * j) - b.block<1, 3>(r, 3 * j)).norm();
  return a.rows() && J ? s / (a.rows() * J) : 0.0;
}

ReconstructionFigures pca_figures(const Pca& pca, const std::vector<PoseMatrix>& clips,
                                  const std::function<Eigen::MatrixXd(const PoseMatrix&)>& positions_mm) {
  ReconstructionFigures f;
  double se = 0, pe = 0;
  long values = 0;
  std::vector<Eigen::MatrixXd> tracks;
  for (const auto& c : clips) {
    const Eigen::MatrixXd z = pca.project(c);
    // Whitened codes, as the prior's linear path uses them, so the step statistics compare.
    Eigen::MatrixXd zw = z;
    for (Eigen::Index k = 0; k < z.cols(); ++k) zw.col(k) /= std::sqrt(std::max(1e-12, pca.variances[k]));
    tracks.push_back(zw);
    const PoseMatrix rec = pca.reconstruct(z);
    se += (rec - c).array().square().sum();
    values += c.size();
    pe += mean_joint_distance(positions_mm(rec), positions_mm(c)) * c.rows();
    f.frames += c.rows();
  }
  f.mse = values ? se / values : 0;
  f.mpjpe_mm = f.frames ? pe / f.frames : 0;
  std::tie(f.latent_step_mean, f.latent_step_cv) = latent_step_stats(tracks);
  return f;
}

}  // namespace mdn
