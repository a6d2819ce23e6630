// A trained neural denoiser as a file pair, `NAME.pt` (LibTorch archive of the network, including
// the prior's decoder where the architecture uses one) and `NAME.json` (the sidecar: kind
// "mdn-denoiser", the network configuration, the pose space, the command line, the data, the
// training record and the measured metrics). The archive is self-contained: no prior file is
// needed at inference.
//
// Contract. `denoise` runs whole tracks of any length: windows of the configured length with a
// third of overlap, batched, cross-faded (denoise/windowing.hpp); tracks shorter than a window
// are reflected up to one. No gradients; the network in eval mode. With test-time augmentation
// (`tta`, on unless the sidecar's "inference" says otherwise, and only where the skeleton has a
// left/right mirror), each window is also run time-reversed, mirrored, and both, and the four
// estimates, mapped back, are averaged: the training windows were augmented the same way.
//
// Ensembles. A model may hold several networks (`members`, built by `ensemble` from trained
// models of one pose space and one window length); every member runs on every window and their
// estimates are averaged. The sidecar then lists each member's own sidecar (less the pose space)
// under "members", and the archive holds member i as the nested archive "member<i>". A model of
// one member keeps the single-network format, so models saved before ensembles load unchanged.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "mdn/data/pose_space.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/nn/denoiser_nets.hpp"

namespace mdn {

struct DenoiserModel : PoseSpace {
  std::vector<DenoiserNet> members;
  nlohmann::json sidecar;
  bool tta = true;

  /// The first member's configuration; every member has the same window and input size.
  const DenoiserNetConfig& config() const;
  static std::string sidecar_path(const std::string& model_path);
  static DenoiserModel load(const std::string& model_path);
  void save(const std::string& model_path) const;
  /// The average of the models at `paths` (each loaded with `load`); InputError naming the first
  /// model whose pose space, window length or test-time augmentation differs from the first one's.
  static DenoiserModel ensemble(const std::vector<std::string>& paths);

  PoseMatrix denoise(const PoseMatrix& noisy) const;
  /// Windows [B, T, D] at once.
  torch::Tensor denoise_batch(const torch::Tensor& windows) const;
};

}  // namespace mdn
