#include "mdn/nn/torch_fk.hpp"

namespace mdn {

torch::Tensor axis_angle_to_matrix(const torch::Tensor& v) {
  const auto theta2 = (v * v).sum(-1, true);
  const auto theta = torch::sqrt(theta2 + 1e-12);
  const auto k = v / theta;
  const auto kx = k.select(-1, 0), ky = k.select(-1, 1), kz = k.select(-1, 2);
  const auto zero = torch::zeros_like(kx);
  auto K = torch::stack({zero, -kz, ky, kz, zero, -kx, -ky, kx, zero}, -1);
  auto shape = v.sizes().vec();
  shape.back() = 3;
  shape.push_back(3);
  K = K.reshape(shape);
  const auto s = torch::sin(theta).unsqueeze(-1);
  const auto c = (1 - torch::cos(theta)).unsqueeze(-1);
  auto eye = torch::eye(3, v.options());
  return eye + s * K + c * torch::matmul(K, K);
}

TorchFk::TorchFk(const Skeleton& sk, const std::vector<int>& body, const std::vector<Quat>& fixed) {
  const int J = sk.num_joints();
  const double scale = sk.unit_mm() > 0 ? sk.unit_mm() / 1000.0 : 1.0;
  parents_.resize(J);
  body_slot_.assign(J, -1);
  for (size_t k = 0; k < body.size(); ++k) body_slot_[body[k]] = static_cast<int>(k);
  auto off = torch::zeros({J, 3}, torch::kFloat32);
  auto fx = torch::zeros({J, 3, 3}, torch::kFloat32);
  auto oa = off.accessor<float, 2>();
  auto fa = fx.accessor<float, 3>();
  for (int j = 0; j < J; ++j) {
    parents_[j] = sk.parent(j);
    for (int i = 0; i < 3; ++i) oa[j][i] = j == 0 ? 0.0f : static_cast<float>(sk.joint(j).offset[i] * scale);
    const Mat3 R = (j == 0 || static_cast<size_t>(j) >= fixed.size()) ? Mat3::Identity() : fixed[j].toRotationMatrix();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) fa[j][r][c] = static_cast<float>(R(r, c));
  }
  offsets_ = off;
  fixed_ = fx;
}

torch::Tensor TorchFk::positions(const torch::Tensor& pose) const {
  const int J = num_joints();
  auto lead = pose.sizes().vec();
  lead.pop_back();
  const int64_t K = pose.size(-1) / 3;
  auto body_shape = lead;
  body_shape.push_back(K);
  body_shape.push_back(3);
  const auto R_body = axis_angle_to_matrix(pose.reshape(body_shape));  // [..., K, 3, 3]
  const auto opts = pose.options();
  const auto offsets = offsets_.to(opts);
  const auto fixed = fixed_.to(opts);
  std::vector<torch::Tensor> wr(J), wp(J);
  auto eye_shape = lead;
  eye_shape.push_back(3);
  eye_shape.push_back(3);
  wr[0] = torch::eye(3, opts).expand(eye_shape);
  auto pos_shape = lead;
  pos_shape.push_back(3);
  wp[0] = torch::zeros(pos_shape, opts);
  for (int j = 1; j < J; ++j) {
    const int p = parents_[j];
    const auto local = body_slot_[j] >= 0 ? R_body.select(-3, body_slot_[j]) : fixed[j];
    wp[j] = wp[p] + torch::matmul(wr[p], offsets[j].unsqueeze(-1)).squeeze(-1);
    wr[j] = torch::matmul(wr[p], local);
  }
  return torch::stack(wp, -2);
}

}  // namespace mdn
