#include "mdn/nn/agnostic_net.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "mdn/filters/gaussian_filter.hpp"
#include "mdn/nn/prior.hpp"
#include "mdn/nn/torch_rotations.hpp"

namespace mdn {

namespace {

// A linear layer over the last dimension as one matrix product with its bias fused (addmm).
torch::Tensor linear(torch::nn::Module& m, const torch::Tensor& x) {
  auto shape = x.sizes().vec();
  auto& lin = *m.as<torch::nn::Linear>();
  shape.back() = lin.weight.size(0);
  return lin.forward(x.reshape({-1, x.size(-1)})).reshape(shape);
}

}  // namespace

nlohmann::json AgnosticNetConfig::to_json() const {
  nlohmann::json j = {{"arch", "graph"}, {"hidden", hidden}, {"blocks", blocks}, {"kernel", kernel}, {"window", window}, {"fps", fps}, {"temporal", temporal}, {"base_sigma", base_sigma}};
  if (stream_lookahead >= 0) j["stream_lookahead"] = stream_lookahead;
  return j;
}

AgnosticNetConfig AgnosticNetConfig::from_json(const nlohmann::json& j) {
  AgnosticNetConfig c;
  c.hidden = j.at("hidden").get<int>();
  c.blocks = j.at("blocks").get<int>();
  c.kernel = j.at("kernel").get<int>();
  c.window = j.at("window").get<int>();
  c.fps = j.at("fps").get<double>();
  c.temporal = j.value("temporal", "conv");
  c.base_sigma = j.value("base_sigma", 0.0);
  c.stream_lookahead = j.value("stream_lookahead", -1);
  if (c.stream_lookahead >= c.window - 1) throw std::invalid_argument("graph denoiser: stream_lookahead must be below the window minus one");
  if (c.temporal != "conv" && c.temporal != "fc") throw std::invalid_argument("graph denoiser: temporal is conv or fc, not '" + c.temporal + "'");
  if (c.hidden < 1 || c.blocks < 1 || c.kernel < 1 || c.kernel % 2 == 0 || c.window < 3 || !(c.fps > 0))
    throw std::invalid_argument("graph denoiser: hidden, blocks > 0, an odd kernel, a window of 3 frames or more and a positive fps");
  return c;
}

AgnosticNetImpl::AgnosticNetImpl(const AgnosticNetConfig& c) : config_(c) {
  const int H = c.hidden;
  in_proj = register_module("in_proj", torch::nn::Linear((c.base_sigma > 0 ? 9 : 6) + JointGraph::kFeatures, H));
  if (c.base_sigma > 0) {
    // Row t of S @ z is the Gaussian-smoothed z at t: the filter of an impulse at each frame.
    const Track S = gaussian_filter(Track::Identity(c.window, c.window), c.base_sigma);
    smoothing = register_buffer("smoothing", to_tensor(S));
  }
  // Only the temporal layers of the configured kind are registered: archives hold those alone.
  if (c.temporal == "fc")
    time_fc = register_module("time_fc", torch::nn::ModuleList());
  else
    taps = register_module("taps", torch::nn::ParameterList());
  pointwise = register_module("pointwise", torch::nn::ModuleList());
  self_tree_mix = register_module("self_tree_mix", torch::nn::ModuleList());
  body_mix = register_module("body_mix", torch::nn::ModuleList());
  for (int b = 0; b < c.blocks; ++b) {
    if (c.temporal == "fc")
      time_fc->push_back(torch::nn::Linear(c.window, c.window));
    else
      taps->append(torch::randn({c.kernel, H}) / std::sqrt(static_cast<double>(c.kernel)));
    pointwise->push_back(torch::nn::Linear(H, H));
    self_tree_mix->push_back(torch::nn::Linear(H, 2 * H));  // the joint's own term and what it sends along the tree
    body_mix->push_back(torch::nn::Linear(torch::nn::LinearOptions(H, H).bias(false)));
  }
  out_proj = register_module("out_proj", torch::nn::Linear(H, 3));
  torch::NoGradGuard ng;
  out_proj->weight.zero_();
  out_proj->bias.zero_();
}

CanonicalWindows canonical_windows(const std::vector<PoseMatrix>& windows) {
  const int64_t B = static_cast<int64_t>(windows.size()), T = windows.at(0).rows(), K = windows[0].cols() / 3;
  CanonicalWindows c;
  c.mean = torch::empty({B, K, 4});
  c.axes = torch::empty({B, K, 3, 3});
  c.z = torch::empty({B, T, K, 3});
  c.spread = torch::empty({B, K, 3});
  auto mean = c.mean.accessor<float, 3>();
  auto axes = c.axes.accessor<float, 4>();
  auto z = c.z.accessor<float, 4>();
  auto spread = c.spread.accessor<float, 3>();
  std::vector<Quat> q(T);
  std::vector<Vec3> r(T);
  for (int64_t b = 0; b < B; ++b)
    for (int64_t k = 0; k < K; ++k) {
      for (int64_t t = 0; t < T; ++t) q[t] = axis_angle_to_quat(windows[b].block<1, 3>(t, 3 * k).transpose());
      Eigen::Vector4d sum = Eigen::Vector4d::Zero();
      for (int64_t t = 0; t < T; ++t) sum += same_hemisphere(q[t], q[T / 2]).coeffs();
      const Quat m = sum.norm() > 1e-12 ? Quat(Eigen::Vector4d(sum.normalized())) : q[T / 2];
      Mat3 cov = Mat3::Zero();
      for (int64_t t = 0; t < T; ++t) {
        r[t] = quat_to_axis_angle(m.conjugate() * q[t]);
        cov += r[t] * r[t].transpose();
      }
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(cov / static_cast<double>(T));
      Mat3 U;
      Vec3 s;
      for (int i = 0; i < 3; ++i) {  // descending
        U.col(i) = eig.eigenvectors().col(2 - i);
        s[i] = std::sqrt(std::max(0.0, eig.eigenvalues()[2 - i]));
      }
      for (int i = 0; i < 2; ++i) {  // signs by the third moment; the third axis makes it right-handed
        double skew = 0;
        for (int64_t t = 0; t < T; ++t) skew += std::pow(r[t].dot(U.col(i)), 3);
        if (skew < 0) U.col(i) = -U.col(i);
      }
      U.col(2) = U.col(0).cross(U.col(1));
      mean[b][k][0] = static_cast<float>(m.w());
      for (int i = 0; i < 3; ++i) {
        mean[b][k][1 + i] = static_cast<float>(m.vec()[i]);
        spread[b][k][i] = static_cast<float>(s[i]);
        for (int j = 0; j < 3; ++j) axes[b][k][i][j] = static_cast<float>(U(i, j));
      }
      for (int64_t t = 0; t < T; ++t) {
        const Vec3 zt = U.transpose() * r[t];
        for (int i = 0; i < 3; ++i) z[b][t][k][i] = static_cast<float>(zt[i]);
      }
    }
  return c;
}

torch::Tensor rotations_in(const CanonicalWindows& c, const torch::Tensor& z) {
  // r_i = sum_j axes_ij z_j, per window and joint.
  const auto r = (c.axes.unsqueeze(1) * z.unsqueeze(-2)).sum(-1);  // [B, T, K, 3]
  const int64_t T = z.size(1);
  return quat_multiply(c.mean.unsqueeze(1).expand({c.mean.size(0), T, c.mean.size(1), 4}), quat_from_axis_angle(r));
}

std::vector<PoseMatrix> stream_windows(const std::vector<PoseMatrix>& samples, int T) {
  std::vector<PoseMatrix> out;
  for (const auto& w : samples)
    for (int k = 0; k < 3; ++k) out.push_back(w.middleRows(k, T));
  return out;
}

void start_stream_at(PoseMatrix& sample, int first) {
  for (int f = 0; f < first; ++f) sample.row(f) = sample.row(first);
}

torch::Tensor stream_estimates(const torch::Tensor& q, int N) {
  const int64_t T = q.size(1), K = q.size(2);
  return q.narrow(1, T - N, N).reshape({-1, 3, N, K, 4}).permute({0, 2, 1, 3, 4}).reshape({-1, 3, K, 4});
}

torch::Tensor stream_targets(const torch::Tensor& clean_q, int N) {
  const int64_t T = clean_q.size(1) - 2, K = clean_q.size(2);
  return clean_q.narrow(1, T - N, N + 2).unfold(1, 3, 1).permute({0, 1, 4, 2, 3}).reshape({-1, 3, K, 4});
}

torch::Tensor AgnosticNetImpl::denoise(const std::vector<PoseMatrix>& windows, const JointGraph& graph) {
  const CanonicalWindows c = canonical_windows(windows);
  return rotations_in(c, forward(c, graph));
}

torch::Tensor AgnosticNetImpl::forward(const CanonicalWindows& c, const JointGraph& g) {
  const torch::Tensor& z = c.z;
  const int64_t B = z.size(0), T = z.size(1), K = z.size(2), H = config_.hidden;
  if (K != g.size) throw std::invalid_argument("graph denoiser: the window has " + std::to_string(K) + " joints, the graph " + std::to_string(g.size));
  const torch::Tensor& spread = c.spread;
  if (config_.temporal == "fc" && T != config_.window)
    throw std::invalid_argument("graph denoiser: windows of " + std::to_string(T) + " frames, the fc layers take " + std::to_string(config_.window));
  if (config_.base_sigma > 0 && T != config_.window)
    throw std::invalid_argument("graph denoiser: windows of " + std::to_string(T) + " frames, its Gaussian base takes " + std::to_string(config_.window));
  const torch::Tensor base = config_.base_sigma > 0 ? torch::matmul(smoothing, z.reshape({B, T, K * 3})).reshape({B, T, K, 3}) : z;
  std::vector<torch::Tensor> parts = {z};
  if (config_.base_sigma > 0) parts.push_back(base);
  parts.push_back(spread.unsqueeze(1).expand({B, T, K, 3}));
  parts.push_back(c.features.defined() ? c.features.unsqueeze(1).expand({B, T, K, JointGraph::kFeatures})
                                       : g.features.unsqueeze(0).unsqueeze(0).expand({B, T, K, JointGraph::kFeatures}));
  auto feat = torch::cat(parts, -1);
  auto h = linear(*in_proj, feat);                                        // [B, T, K, H]
  const auto zero_row = torch::zeros({B, T, 1, H});
  const int64_t R = config_.kernel / 2;
  // Children scatter into their parents' rows; a joint without a body parent into a spare row K.
  const auto scale = g.child_scale;
  for (int b = 0; b < config_.blocks; ++b) {
    torch::Tensor temporal;
    if (config_.temporal == "fc") {
      // The whole window mixed by one T x T matrix: [T, T] @ [B, T, K H], no layout changes.
      const auto& fc = *time_fc[b]->as<torch::nn::Linear>();
      temporal = (torch::matmul(fc.weight, h.reshape({B, T, K * H})) + fc.bias.view({1, T, 1})).reshape({B, T, K, H});
    } else {
      // Depthwise temporal convolution as a sum of shifted copies (zero padding): no layout changes.
      const int64_t d = int64_t{1} << (b % 3);
      const auto& w = taps[b];
      const auto padded = torch::constant_pad_nd(h, {0, 0, 0, 0, R * d, R * d});  // pads T
      temporal = padded.narrow(1, 0, T) * w[0];
      for (int64_t i = 1; i < config_.kernel; ++i) temporal.addcmul_(padded.narrow(1, i * d, T), w[i]);
    }
    h = h + torch::silu(linear(*pointwise[b], temporal));
    const auto u = linear(*self_tree_mix[b], h);  // [B, T, K, 2H]
    const auto own = u.narrow(-1, 0, H), send = u.narrow(-1, H, H);
    const auto from_parent = torch::cat({send, zero_row}, 2).index_select(2, g.parent);
    const auto from_children = torch::zeros({B, T, K + 1, H}).index_add_(2, g.parent, send).narrow(2, 0, K) * scale;
    const auto body = linear(*body_mix[b], h.mean(2, true));  // [B, T, 1, H]
    auto sum = own + from_parent;
    sum.add_(from_children).add_(body);
    h = h + torch::silu(sum);
  }
  return base + linear(*out_proj, h);
}

}  // namespace mdn
