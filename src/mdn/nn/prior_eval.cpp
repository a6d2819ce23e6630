#include "mdn/nn/prior_eval.hpp"

namespace mdn {

Eigen::MatrixXd prior_positions_mm(const Prior& prior, const PoseMatrix& pose) {
  torch::NoGradGuard ng;
  const auto p = prior.fk.positions(to_tensor(pose));  // [F, J, 3] metres
  return to_matrix(p.reshape({p.size(0), -1})) * 1000.0;
}

ReconstructionFigures prior_figures(const Prior& prior, const std::vector<PoseMatrix>& clips) {
  ReconstructionFigures f;
  double se = 0, pe = 0;
  long values = 0;
  std::vector<Eigen::MatrixXd> tracks;
  for (const auto& c : clips) {
    const Eigen::MatrixXd z = prior.encode_mean(c);
    tracks.push_back(z);
    const PoseMatrix rec = prior.decode(z);
    se += (rec - c).array().square().sum();
    values += c.size();
    pe += mean_joint_distance(prior_positions_mm(prior, rec), prior_positions_mm(prior, c)) * c.rows();
    f.frames += c.rows();
  }
  f.mse = values ? se / values : 0;
  f.mpjpe_mm = f.frames ? pe / f.frames : 0;
  std::tie(f.latent_step_mean, f.latent_step_cv) = latent_step_stats(tracks);
  return f;
}

}  // namespace mdn
