// The skeleton-agnostic denoiser as a file pair: `NAME.pt` (LibTorch archive of the network) and
// `NAME.json` (sidecar: kind "mdn-denoiser", "agnostic": true, the network configuration, the
// command line, the data folders, the training record and the measured metrics). Unlike a
// DenoiserModel it holds no pose space: it serves any skeleton.
//
// Contract. `denoise(noisy, skeleton, joints)` runs a body-pose track of any length (frames x 3K,
// continuous axis-angle of `joints` of `skeleton`, at the model's fps) through windows of the
// configured length with a third of overlap (or the sidecar's "inference": "overlap"), batched and cross-faded (denoise/windowing.hpp);
// tracks shorter than a window are reflected up to one. With test-time augmentation (`tta`,
// the sidecar's "inference"), each window also runs time-reversed and the two are averaged.
// The estimate of each joint and frame is the axis-angle vector nearest the noisy one.
// A keypoint model (sidecar "domain": "keypoints", `mdn train-denoiser --keypoints LAYOUT`) is the
// same network over keypoint windows (nn/keypoint_windows.hpp): `denoise_keypoints` runs a
// track of any layout (frames x points dims, 2D or 3D, no NaN) through the same windows.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mdn/core/keypoint_layout.hpp"
#include "mdn/core/skeleton.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/filters/track.hpp"
#include "mdn/nn/agnostic_net.hpp"

namespace mdn {

struct AgnosticModel {
  AgnosticNet net{nullptr};
  nlohmann::json sidecar;
  bool tta = false;
  bool keypoints = false;  // the sidecar's "domain": "keypoints"
  int overlap = -1;        // frames two windows share (the sidecar's "inference": "overlap"); -1: a third of the window

  const AgnosticNetConfig& config() const { return net->config(); }
  /// Frames two consecutive windows share: the sidecar's, else a third of the window.
  int window_overlap() const { return overlap >= 0 ? overlap : config().window / 3; }
  /// Whether the sidecar at `model_path`'s is an agnostic model's.
  static bool is_agnostic(const std::string& model_path);
  static AgnosticModel load(const std::string& model_path);
  void save(const std::string& model_path) const;
  PoseMatrix denoise(const PoseMatrix& noisy, const Skeleton& skeleton, const std::vector<int>& joints) const;
  Track denoise_keypoints(const Track& noisy, const KeypointLayout& layout) const;
};

}  // namespace mdn
