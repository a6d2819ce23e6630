// A trained pose prior as a file pair: `NAME.pt` (LibTorch archive of the VAE) and `NAME.json`
// (the sidecar: skeleton, body-joint selection, fixed rotations of the other joints, fps,
// normalisation, configuration, alpha, the command line, the data it saw, its metrics).
//
// Contract. `load` checks that the archive and the sidecar agree and reports a file that is not a
// model, or a sidecar that does not describe one, as InputError (exit 2). `match_clip` (PoseSpace)
// checks a clip's skeleton against the prior's and names the first joint that differs.
// Encode/decode work on pose matrices (frames x 3K, radians) in float32, without gradients.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/data/pose_space.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/nn/torch_fk.hpp"
#include "mdn/nn/vae.hpp"

namespace mdn {

struct Prior : PoseSpace {
  Vae vae{nullptr};
  double alpha = 0.0;
  nlohmann::json sidecar;
  TorchFk fk;

  static std::string sidecar_path(const std::string& model_path);
  static Prior load(const std::string& model_path);
  /// Writes the archive and the sidecar atomically; `sidecar` gets the common fields filled in.
  void save(const std::string& model_path) const;
  /// Fills the sidecar's skeleton, joints, fixed rotations, fps, config and alpha fields.
  void describe_into_sidecar();


  Eigen::MatrixXd encode_mean(const PoseMatrix& pose) const;
  PoseMatrix decode(const Eigen::MatrixXd& latent) const;
  int latent_dim() const { return vae->config().latent; }
};

torch::Tensor to_tensor(const Eigen::MatrixXd& m);
Eigen::MatrixXd to_matrix(const torch::Tensor& t);

}  // namespace mdn
