#include "mdn/nn/keypoint_windows.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace mdn {

namespace {

using V3 = Eigen::Vector3d;

V3 point_of(const Track& w, int t, int k, int dims) {
  V3 p = V3::Zero();
  for (int i = 0; i < dims; ++i) p[i] = w(t, k * dims + i);
  return p;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

KeypointFrames canonical_keypoints(const std::vector<Track>& windows, int dims, const JointGraph& graph) {
  if (windows.empty()) throw std::invalid_argument("keypoint windows: none given");
  if (dims != 2 && dims != 3) throw std::invalid_argument("keypoint windows: 2 or 3 dimensions");
  const int64_t B = static_cast<int64_t>(windows.size()), T = windows[0].rows(), K = graph.size;
  for (const auto& w : windows)
    if (w.rows() != T || w.cols() != K * dims) throw std::invalid_argument("keypoint windows: every window must be T x (points x dims) of the graph's points");
  KeypointFrames c;
  c.dims = dims;
  c.origin = torch::empty({B, 3});
  c.axes = torch::empty({B, 3, 3});
  c.scale = torch::empty({B});
  c.windows.z = torch::empty({B, T, K, 3});
  c.windows.spread = torch::empty({B, K, 3});
  c.windows.features = graph.features.unsqueeze(0).repeat({B, 1, 1}).contiguous();
  auto origin = c.origin.accessor<float, 2>();
  auto axes = c.axes.accessor<float, 3>();
  auto scale = c.scale.accessor<float, 1>();
  auto z = c.windows.z.accessor<float, 4>();
  auto spread = c.windows.spread.accessor<float, 3>();
  auto feat = c.windows.features.accessor<float, 3>();
  const auto parent_t = graph.parent.contiguous();
  const int64_t* parent = parent_t.data_ptr<int64_t>();
  std::vector<V3> centroid(T);
  for (int64_t b = 0; b < B; ++b) {
    const Track& w = windows[b];
    V3 o = V3::Zero();
    for (int64_t t = 0; t < T; ++t) {
      centroid[t].setZero();
      for (int64_t k = 0; k < K; ++k) centroid[t] += point_of(w, t, k, dims);
      centroid[t] /= static_cast<double>(K);
      o += centroid[t] / static_cast<double>(T);
    }
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int64_t t = 0; t < T; ++t)
      for (int64_t k = 0; k < K; ++k) {
        const V3 d = point_of(w, t, k, dims) - centroid[t];
        cov += d * d.transpose();
      }
    cov /= static_cast<double>(T * K);
    double s = std::sqrt(std::max(0.0, cov.trace()));
    if (!(s > 1e-12)) s = 1.0;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Matrix3d U;
    for (int i = 0; i < 3; ++i) U.col(i) = eig.eigenvectors().col(2 - i);  // descending
    for (int i = 0; i < 2; ++i) {  // signs by the third moment; the third axis makes it right-handed
      double skew = 0;
      for (int64_t t = 0; t < T; ++t)
        for (int64_t k = 0; k < K; ++k) {
          const double a = (point_of(w, t, k, dims) - centroid[t]).dot(U.col(i));
          skew += a * a * a;
        }
      if (skew < 0) U.col(i) = -U.col(i);
    }
    U.col(2) = U.col(0).cross(U.col(1));
    scale[b] = static_cast<float>(s);
    for (int i = 0; i < 3; ++i) {
      origin[b][i] = static_cast<float>(o[i]);
      for (int j = 0; j < 3; ++j) axes[b][i][j] = static_cast<float>(U(i, j));
    }
    std::vector<V3> zk(T);
    std::vector<double> bone(K, 0.0), child_sum(K, 0.0), lengths(T);
    std::vector<int> nchild(K, 0);
    for (int64_t k = 0; k < K; ++k) {
      V3 mean = V3::Zero();
      for (int64_t t = 0; t < T; ++t) {
        zk[t] = U.transpose() * (point_of(w, t, k, dims) - o) / s;
        mean += zk[t] / static_cast<double>(T);
        for (int i = 0; i < 3; ++i) z[b][t][k][i] = static_cast<float>(zk[t][i]);
      }
      V3 var = V3::Zero();
      for (int64_t t = 0; t < T; ++t) var += (zk[t] - mean).cwiseAbs2() / static_cast<double>(T);
      for (int i = 0; i < 3; ++i) spread[b][k][i] = static_cast<float>(std::sqrt(var[i]));
      if (parent[k] < K) {
        for (int64_t t = 0; t < T; ++t) lengths[t] = (point_of(w, t, k, dims) - point_of(w, t, parent[k], dims)).norm() / s;
        bone[k] = median(lengths);
        child_sum[parent[k]] += bone[k];
        ++nchild[parent[k]];
      }
    }
    for (int64_t k = 0; k < K; ++k) {
      feat[b][k][4] = static_cast<float>(bone[k]);
      feat[b][k][5] = static_cast<float>(nchild[k] ? child_sum[k] / nchild[k] : 0.0);
    }
  }
  return c;
}

torch::Tensor canonical_coordinates(const KeypointFrames& c, const std::vector<Track>& windows) {
  const int64_t B = c.origin.size(0), T = c.windows.z.size(1), K = c.windows.z.size(2);
  if (static_cast<int64_t>(windows.size()) != B) throw std::invalid_argument("keypoint windows: as many windows as the frames were made of");
  auto out = torch::empty({B, T, K, 3});
  auto z = out.accessor<float, 4>();
  auto origin = c.origin.accessor<float, 2>();
  auto axes = c.axes.accessor<float, 3>();
  auto scale = c.scale.accessor<float, 1>();
  for (int64_t b = 0; b < B; ++b) {
    Eigen::Matrix3d U;
    V3 o;
    for (int i = 0; i < 3; ++i) {
      o[i] = origin[b][i];
      for (int j = 0; j < 3; ++j) U(i, j) = axes[b][i][j];
    }
    for (int64_t t = 0; t < T; ++t)
      for (int64_t k = 0; k < K; ++k) {
        const V3 v = U.transpose() * (point_of(windows[b], t, k, c.dims) - o) / scale[b];
        for (int i = 0; i < 3; ++i) z[b][t][k][i] = static_cast<float>(v[i]);
      }
  }
  return out;
}

std::vector<Track> keypoints_from_canonical(const KeypointFrames& c, const torch::Tensor& z_in) {
  // x = origin + scale U z, per window, in double precision.
  const auto z = z_in.to(torch::kDouble).contiguous();
  const auto U = c.axes.to(torch::kDouble), o = c.origin.to(torch::kDouble), s = c.scale.to(torch::kDouble);
  const auto x = (torch::matmul(z, U.transpose(1, 2).unsqueeze(1)) * s.view({-1, 1, 1, 1}) + o.view({-1, 1, 1, 3})).contiguous();
  const int64_t B = x.size(0), T = x.size(1), K = x.size(2);
  auto a = x.accessor<double, 4>();
  std::vector<Track> out;
  for (int64_t b = 0; b < B; ++b) {
    Track w(T, K * c.dims);
    for (int64_t t = 0; t < T; ++t)
      for (int64_t k = 0; k < K; ++k)
        for (int i = 0; i < c.dims; ++i) w(t, k * c.dims + i) = a[b][t][k][i];
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace mdn
