// The skeleton-agnostic denoiser network: one set of weights for any skeleton, any joint count,
// names, order and local-frame convention.
//
// Contract. `denoise(windows, graph)` maps windows of body-joint rotations (each T x 3K axis-angle,
// radians, the K joints of `graph`) to their estimates as unit quaternions [B, T, K, 4] (w, x, y, z).
// The representation frees it from each skeleton's conventions:
//  - each joint's rotations are taken relative to their window mean: r_t = log(mean^-1 R_t), so a
//    rest rotation a skeleton's frame carries (Bandai's 90-180 degrees) drops out;
//  - r is expressed in the principal axes of its own window (PCA of the r_t, signs fixed by the
//    third moment, right-handed), so a joint's local frame, however its exporter oriented it, drops
//    out as well: re-expressing a frame by any fixed rotation leaves the network's input unchanged;
//  - the network sees, per joint and frame, those three coordinates, the principal spreads, and the
//    joint's graph descriptors (nn/joint_graph.hpp: depth, children, leaf, bone lengths);
//  - `blocks` blocks each run a temporal layer along the window (`temporal`: a dilated depthwise
//    convolution, or a T x T mixing of the whole window) followed by a pointwise layer (the same
//    for every joint), then a message-passing step along the kinematic
//    tree (the joint, its parent plus the mean of its children, the mean of the whole body, through
//    one linear layer), both residual, SiLU; depthwise-separable, so that a frame of 22 joints
//    costs about 1.5 M multiply-adds at hidden 64;
//  - a zero-initialised read-out adds a correction to the coordinates, which are mapped back
//    through the same axes and mean: a fresh network returns its input, or, with `base_sigma`
//    > 0, its input smoothed along time by a Gaussian of that many frames (half-sample
//    reflection at the window's ends, filters/gaussian_filter.hpp), which it then sees as well:
//    the network starts as that filter and learns what it gets wrong.
// The same network reads keypoint windows (nn/keypoint_windows.hpp: coordinates in each window's
// own frame, the layout's bone tree as the graph). Windows of any length work; the model is trained and run on `window` frames at `fps`. A model
// trained for streams (`stream_lookahead`) is run on the window that ends `l` frames after the
// frame it estimates.
#pragma once

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <vector>

#include "mdn/data/pose_vector.hpp"
#include "mdn/nn/joint_graph.hpp"

namespace mdn {

struct AgnosticNetConfig {
  int hidden = 64;
  int blocks = 4;
  int kernel = 5;
  int window = 60;
  /// The temporal layer of each block: "conv" (a dilated depthwise convolution of `kernel` taps,
  /// any window length) or "fc" (a learned T x T mixing of the whole window, shared by every joint
  /// and channel, as SmoothNet's temporal layers; windows of exactly `window` frames).
  std::string temporal = "conv";
  double base_sigma = 0.0;
  double fps = 30.0;
  /// -1: an offline model (every position of a window estimated alike). L >= 0: trained for
  /// streams (learned/agnostic_stream.hpp): the estimate of the frame at position T - 1 - l of a
  /// window, l = 0..L, is the one a stream of lookahead l hands out.
  int stream_lookahead = -1;
  nlohmann::json to_json() const;
  static AgnosticNetConfig from_json(const nlohmann::json& j);
};

/// Each joint's window in its own frame (see above), computed in double precision with Eigen.
struct CanonicalWindows {
  torch::Tensor mean;    // [B, K, 4] the window's mean rotation
  torch::Tensor axes;    // [B, K, 3, 3] principal axes (columns), right-handed
  torch::Tensor z;       // [B, T, K, 3] coordinates of log(mean^-1 R_t) in those axes
  torch::Tensor spread;  // [B, K, 3] standard deviation along each axis
  torch::Tensor features;  // [B, K, kFeatures] per window, replacing the graph's; undefined: the graph's
};
CanonicalWindows canonical_windows(const std::vector<PoseMatrix>& windows);
/// The rotations [B, T, K, 4] of coordinates `z` in the frames of `c` (differentiable in z).
torch::Tensor rotations_in(const CanonicalWindows& c, const torch::Tensor& z);

/// Stream training (stream_lookahead L, N = L + 1 positions). `stream_windows` reads each sample
/// of T + 2 frames as the three windows of T frames that end at its frames T - 1, T and T + 1, as
/// a stream reads them on three consecutive pushes. `stream_estimates` takes, from rotations
/// [3B, T, K, 4] estimated on those windows, each one's last N positions as [B N, 3, K, 4]: per
/// sample and position T - 1 - l (index N - 1 - l), the three consecutive frames a stream of
/// lookahead l hands out, whose second difference is the stream's own acceleration.
/// `stream_targets` arranges the clean rotations [B, T + 2, K, 4] of the samples alike.
std::vector<PoseMatrix> stream_windows(const std::vector<PoseMatrix>& samples, int T);
/// A sample that starts a stream at row `first`: the rows before it repeat it, as a stream's
/// window does before it is full (learned/agnostic_stream.hpp).
void start_stream_at(PoseMatrix& sample, int first);
torch::Tensor stream_estimates(const torch::Tensor& q, int N);
torch::Tensor stream_targets(const torch::Tensor& clean_q, int N);

class AgnosticNetImpl : public torch::nn::Module {
 public:
  explicit AgnosticNetImpl(const AgnosticNetConfig& config);
  const AgnosticNetConfig& config() const { return config_; }
  /// The estimated coordinates [B, T, K, 3] in the frames of `c`.
  torch::Tensor forward(const CanonicalWindows& c, const JointGraph& graph);
  torch::Tensor denoise(const std::vector<PoseMatrix>& windows, const JointGraph& graph);

 private:
  AgnosticNetConfig config_;
  torch::nn::Linear in_proj{nullptr}, out_proj{nullptr};
  torch::nn::ParameterList taps{nullptr};  // per block: depthwise temporal kernel [kernel, H] ("conv")
  torch::nn::ModuleList time_fc{nullptr};   // per block: T x T mixing ("fc")
  torch::nn::ModuleList pointwise{nullptr}, self_tree_mix{nullptr}, body_mix{nullptr};
  torch::Tensor smoothing;  // [T, T] Gaussian smoothing along the window (base_sigma > 0)
};
TORCH_MODULE(AgnosticNet);

}  // namespace mdn
