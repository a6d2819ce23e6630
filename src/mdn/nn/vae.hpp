// The VAE pose prior of the paper's section 3, as the seed code reads it.
//
// Contract. Encoder: D -> 256 -> 512 -> 512, three residual blocks x + lrelu(W x) of width 512,
// -> 2 x latent (mean, log-variance). Decoder mirrored: latent -> 256 -> 512 -> 512, three
// residual blocks, -> D. Leaky ReLU (slope 0.01). Poses enter and leave in radians; inside, they
// are centred by `mean` and divided by the scalar `scale`.
// With `linear_path` (an addition to the paper, measured in docs/models.md), the latent mean and
// the decoded pose each add a linear map of their input, initialised from a whitened linear
// autoencoder of the training poses (PCA, or PCA in a metric that also weighs joint positions,
// see train/linear_init.hpp) while the networks' last layers start at zero: training starts from
// that linear reconstruction and the networks learn what it misses.
#pragma once

#include <torch/torch.h>

#include <nlohmann/json.hpp>

namespace mdn {

struct VaeConfig {
  int input_dim = 48;
  int latent = 28;
  int hidden = 512;
  int blocks = 3;
  bool linear_path = true;
  nlohmann::json to_json() const;
  /// nlohmann::json::exception for a missing field, std::invalid_argument for sizes out of range.
  static VaeConfig from_json(const nlohmann::json& j);
};

class ResidualBlockImpl : public torch::nn::Module {
 public:
  explicit ResidualBlockImpl(int width);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Linear linear() const { return fc; }

 private:
  torch::nn::Linear fc{nullptr};
};
TORCH_MODULE(ResidualBlock);

class VaeImpl : public torch::nn::Module {
 public:
  explicit VaeImpl(const VaeConfig& config);
  const VaeConfig& config() const { return config_; }

  /// Posterior mean and log-variance of poses [..., D].
  std::pair<torch::Tensor, torch::Tensor> encode(const torch::Tensor& pose);
  /// Poses [..., D] of latent codes [..., latent].
  torch::Tensor decode(const torch::Tensor& z);
  /// Poses [T, D] of codes [T, latent] and the decoder's Jacobian at each, [T, D, latent]
  /// (forward-mode through the layers: about `latent` forward passes; no autograd graph).
  std::pair<torch::Tensor, torch::Tensor> decode_with_jacobian(const torch::Tensor& z);

  /// Sets the normalisation and, with the linear path, its initialisation: latent = encoder
  /// (pose - mean), pose = mean + decoder latent, in radians (`encoder` latent x D, `decoder` D x latent).
  void initialise(const torch::Tensor& mean, double scale, const torch::Tensor& encoder, const torch::Tensor& decoder);

  torch::Tensor mean, scale;  // buffers

 private:
  VaeConfig config_;
  torch::nn::Sequential enc{nullptr}, dec{nullptr};
  torch::nn::Linear enc_out{nullptr}, dec_out{nullptr};
  torch::nn::Linear enc_linear{nullptr}, dec_linear{nullptr};
};
TORCH_MODULE(Vae);

}  // namespace mdn
