// The neural denoisers: networks that map a noisy body-pose window [B, T, D] to a clean one.
//
// Contract. `forward` returns the estimate [B, T, D] and an auxiliary penalty (a scalar, 0 when
// the architecture has none) that the trainer adds with its own weight.
//  - "lstm-sinusoid" (the paper, section 5.1, figure 10): a bidirectional LSTM of `layers` layers
//    over the normalised window, ELU, the hidden states of all T frames flattened and combined by
//    two fully connected layers with ELU, a head that predicts for every latent dimension Nh
//    amplitudes, Nh phases and a bias, the latent trajectory of equation (5), and the prior's
//    decoder, frozen. The penalty is the mean |amplitude| (equation 7's L1 term). T is fixed.
//  - "bigru": a bidirectional GRU over the normalised window and its Gaussian-smoothed copy
//    (`base_sigma` frames, half-sample reflection at the ends; 0 for none), whose per-frame
//    output, through a linear layer, is a correction added to that smoothed copy: the network
//    starts as the Gaussian filter and learns what it gets wrong; any T. No penalty.
//    With `gate` the estimate is base + g (noisy - base) + correction, g in (0, 1) per frame and
//    channel from a sigmoid read-out (a clean frame can pass through exactly, an outlier can be
//    dropped), and the GRU also sees log(1e-4 + mean_d |x_t - x_(t-1)|) of the normalised input
//    (frozen frames, where the pose does not move at all, and spikes stand out in it).
//  - "mixer": an MLP-mixer over the window (fixed T): the normalised window and its Gaussian-
//    smoothed copy embedded per frame to `hidden` channels, then `layers` blocks each mixing
//    along time (an MLP over the T frames, shared by the channels) and across channels (an MLP
//    per frame), with layer norms and residuals; a linear read-out is the correction added to the
//    smoothed copy, as in "bigru". Big matrix products instead of a recurrence: fast on a CPU.
//  - "gru-stream": the streaming denoiser. A unidirectional GRU reads one normalised frame per
//    step, so that its state after frame s has read frames 0..s only. The estimate of frame s is
//    frame s plus a correction from an MLP (`fc` wide) over that state (the past), the frames s ..
//    s + lookahead (the future a stream waits for) and a mask of which of those are real: at the
//    end of a stream (its flush) the missing ones repeat the last frame. With `skip`, a linear map
//    of that window (a learned filter, zero at the start) is added. The read-out starts at zero:
//    the network starts as the identity. `forward` computes exactly what a stream run
//    (`read_frame`, `estimate_frame`) hands out, so training and evaluation see the streaming
//    estimate; any T. No penalty.
//  - "bigru-prior": the same as "bigru", with the prior's decoder applied to a latent predicted per frame,
//    plus a per-frame pose residual (the decoder is fine-tuned at the trainer's rate); any T.
#pragma once

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <string>

#include "mdn/nn/sinusoid_basis.hpp"
#include "mdn/nn/vae.hpp"

namespace mdn {

struct DenoiserNetConfig {
  std::string arch = "bigru";
  int input_dim = 48;
  int window = 60;
  int hidden = 128;
  int layers = 2;
  int fc = 512;          // lstm-sinusoid: width of the two fully connected layers
  int latent = 28;       // lstm-sinusoid / bigru-prior: the prior's latent size
  double base_sigma = 2.0;  // bigru: Gaussian smoothing of the base the correction is added to
  bool gate = false;        // bigru with a base: gated pass-through of the noisy input, and a speed input
  int lookahead = 0;        // gru-stream: frames read past the estimated one
  bool skip = false;        // gru-stream: a linear path from the frames read to the corrections
  SinusoidSpec sinusoid;  // lstm-sinusoid
  /// lstm-sinusoid and bigru-prior carry the prior's decoder (and need its configuration).
  bool uses_prior_decoder() const { return arch == "lstm-sinusoid" || arch == "bigru-prior"; }
  nlohmann::json to_json() const;
  static DenoiserNetConfig from_json(const nlohmann::json& j);
};

class DenoiserNetImpl : public torch::nn::Module {
 public:
  DenoiserNetImpl(const DenoiserNetConfig& config, Vae decoder_source);
  const DenoiserNetConfig& config() const { return config_; }
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& noisy);
  /// gru-stream: one frame [1, D] (raw units) through the GRU from `state`
  /// (replaced; undefined starts a stream); returns its state h [H].
  torch::Tensor read_frame(const torch::Tensor& frame, torch::Tensor& state);
  /// The correction [D] (raw units) of frame s from h (its read_frame) and `window` [lookahead + 1, D]
  /// (raw units): frames s .. s + lookahead, of which the first `available` are real and the rest
  /// repeat the last real one (the end of a stream).
  torch::Tensor estimate_frame(const torch::Tensor& h, const torch::Tensor& window, int available);
  /// Normalisation of the input: per-channel mean and std of the training poses.
  void set_normalisation(const torch::Tensor& mean, const torch::Tensor& std);
  /// Parameters of the frozen or fine-tuned prior decoder (empty for bigru).
  std::vector<torch::Tensor> decoder_parameters();
  std::vector<torch::Tensor> network_parameters();

  torch::Tensor mean, std;  // buffers

 private:
  DenoiserNetConfig config_;
  torch::nn::LSTM lstm{nullptr};
  torch::nn::GRU gru{nullptr};
  torch::nn::Linear fc1{nullptr}, fc2{nullptr}, head{nullptr}, out{nullptr}, residual{nullptr}, embed{nullptr}, gate_out{nullptr}, skip{nullptr};
  torch::nn::ModuleList time_mlp{nullptr}, channel_mlp{nullptr}, norms{nullptr};
  Vae vae{nullptr};
  torch::Tensor basis, smoothing;  // buffers
  torch::Tensor smooth(const torch::Tensor& x) const;  // [B, T, D] Gaussian along T
  torch::Tensor window_correction(const torch::Tensor& h, const torch::Tensor& win, const torch::Tensor& mask);
};
TORCH_MODULE(DenoiserNet);

}  // namespace mdn
