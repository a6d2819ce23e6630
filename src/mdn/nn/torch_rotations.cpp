#include "mdn/nn/torch_rotations.hpp"

namespace mdn {

torch::Tensor quat_from_axis_angle(const torch::Tensor& v) {
  const auto theta = v.norm(2, {-1}, true);
  const auto small = theta < 1e-4;
  const auto safe = torch::where(small, torch::ones_like(theta), theta);
  const auto s = torch::where(small, 0.5 - theta * theta / 48.0, torch::sin(0.5 * safe) / safe);
  return torch::cat({torch::cos(0.5 * theta), v * s}, -1);
}

torch::Tensor quat_log(const torch::Tensor& q_in) {
  const auto sign = torch::where(q_in.narrow(-1, 0, 1) < 0, -torch::ones_like(q_in.narrow(-1, 0, 1)), torch::ones_like(q_in.narrow(-1, 0, 1)));
  const auto q = q_in * sign;
  const auto w = q.narrow(-1, 0, 1), xyz = q.narrow(-1, 1, 3);
  const auto n = xyz.norm(2, {-1}, true);
  const auto small = n < 1e-6;
  const auto safe = torch::where(small, torch::ones_like(n), n);
  const auto scale = torch::where(small, 2.0 / w.clamp_min(1e-6), 2.0 * torch::atan2(n, w) / safe);
  return xyz * scale;
}

torch::Tensor quat_multiply(const torch::Tensor& a, const torch::Tensor& b) {
  const auto aw = a.select(-1, 0), ax = a.select(-1, 1), ay = a.select(-1, 2), az = a.select(-1, 3);
  const auto bw = b.select(-1, 0), bx = b.select(-1, 1), by = b.select(-1, 2), bz = b.select(-1, 3);
  return torch::stack({aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                       aw * bz + ax * by - ay * bx + az * bw},
                      -1);
}

torch::Tensor quat_conjugate(const torch::Tensor& q) {
  return torch::cat({q.narrow(-1, 0, 1), -q.narrow(-1, 1, 3)}, -1);
}

torch::Tensor quat_to_matrix(const torch::Tensor& q) {
  const auto w = q.select(-1, 0), x = q.select(-1, 1), y = q.select(-1, 2), z = q.select(-1, 3);
  auto m = torch::stack({1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), 2 * (x * y + z * w), 1 - 2 * (x * x + z * z),
                         2 * (y * z - x * w), 2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)},
                        -1);
  auto shape = q.sizes().vec();
  shape.back() = 3;
  shape.push_back(3);
  return m.reshape(shape);
}

}  // namespace mdn
