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
  // Depth levels (root = level 0).
  std::vector<int> depth(J, 0), row(J, 0);
  int max_depth = 0;
  for (int j = 1; j < J; ++j) max_depth = std::max(max_depth, depth[j] = depth[parents_[j]] + 1);
  int next_row = 1;  // row 0 is the root
  for (int d = 1; d <= max_depth; ++d) {
    Level L;
    std::vector<int64_t> js, prow, brow, frow;
    for (int j = 1; j < J; ++j)
      if (depth[j] == d) {
        L.joint_ids.push_back(j);
        js.push_back(j);
        prow.push_back(row[parents_[j]]);
        if (body_slot_[j] >= 0) {
          L.body_pos.push_back(static_cast<int64_t>(js.size()) - 1);
          brow.push_back(body_slot_[j]);
        } else {
          L.fixed_pos.push_back(static_cast<int64_t>(js.size()) - 1);
          frow.push_back(j);
        }
      }
    for (int j : L.joint_ids) row[j] = next_row++;
    L.joints = torch::tensor(js, torch::kLong);
    L.parent_rows = torch::tensor(prow, torch::kLong);
    L.body_rows = torch::tensor(brow, torch::kLong);
    L.fixed_rows = torch::tensor(frow, torch::kLong);
    std::vector<int64_t> perm(L.joint_ids.size());
    for (size_t i = 0; i < L.body_pos.size(); ++i) perm[L.body_pos[i]] = static_cast<int64_t>(i);
    for (size_t i = 0; i < L.fixed_pos.size(); ++i) perm[L.fixed_pos[i]] = static_cast<int64_t>(L.body_pos.size() + i);
    L.perm = torch::tensor(perm, torch::kLong);
    levels_.push_back(L);
  }
  std::vector<int64_t> ord(J);
  for (int j = 0; j < J; ++j) ord[j] = row[j];
  order_ = torch::tensor(ord, torch::kLong);
}

torch::Tensor TorchFk::positions(const torch::Tensor& pose) const {
  auto body_shape = pose.sizes().vec();
  body_shape.back() = pose.size(-1) / 3;
  body_shape.push_back(3);
  return positions_from_rotations(axis_angle_to_matrix(pose.reshape(body_shape)));
}

torch::Tensor TorchFk::positions_from_rotations(const torch::Tensor& R_body) const {
  auto lead = R_body.sizes().vec();
  lead.resize(lead.size() - 3);
  const auto opts = R_body.options();
  const auto offsets = offsets_.to(opts);
  const auto fixed = fixed_.to(opts);
  const int64_t nd = static_cast<int64_t>(lead.size());
  auto rot_shape = lead;
  rot_shape.insert(rot_shape.end(), {1, 3, 3});
  auto pos_shape = lead;
  pos_shape.insert(pos_shape.end(), {1, 3});
  // Rows of world rotations / positions in level order, concatenated as levels complete.
  torch::Tensor WR = torch::eye(3, opts).expand(rot_shape);
  torch::Tensor WP = torch::zeros(pos_shape, opts);
  for (const Level& L : levels_) {
    const auto pr = WR.index_select(nd, L.parent_rows);  // [..., n, 3, 3]
    const auto pp = WP.index_select(nd, L.parent_rows);  // [..., n, 3]
    const auto off = offsets.index_select(0, L.joints);   // [n, 3]
    const auto p = pp + torch::matmul(pr, off.unsqueeze(-1)).squeeze(-1);
    // Local rotations of the level: body joints from the pose, the others fixed.
    torch::Tensor local;
    if (L.fixed_pos.empty()) {
      local = R_body.index_select(nd, L.body_rows);
    } else if (L.body_pos.empty()) {
      local = fixed.index_select(0, L.fixed_rows).expand_as(pr);
    } else {
      const auto b = R_body.index_select(nd, L.body_rows);
      auto fshape = lead;
      fshape.insert(fshape.end(), {static_cast<int64_t>(L.fixed_pos.size()), 3, 3});
      const auto f = fixed.index_select(0, L.fixed_rows).expand(fshape);
      local = torch::cat({b, f}, nd).index_select(nd, L.perm);
    }
    const auto r = torch::matmul(pr, local);
    WR = torch::cat({WR, r}, nd);
    WP = torch::cat({WP, p}, nd);
  }
  return WP.index_select(nd, order_);
}

}  // namespace mdn
