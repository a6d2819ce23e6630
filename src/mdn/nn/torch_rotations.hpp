// Rotations as LibTorch tensors, differentiable: unit quaternions (w, x, y, z) in the last
// dimension, axis-angle vectors (radians), rotation matrices [..., 3, 3].
//
// Contract. `quat_from_axis_angle` and `quat_log` are smooth at the identity (series below 1e-4
// rad); `quat_log` returns the angle in [0, pi] (it takes the hemisphere with w >= 0). Products
// compose as matrices do: quat_multiply(a, b) rotates by b, then a.
#pragma once

#include <torch/torch.h>

namespace mdn {

torch::Tensor quat_from_axis_angle(const torch::Tensor& v);
torch::Tensor quat_log(const torch::Tensor& q);
torch::Tensor quat_multiply(const torch::Tensor& a, const torch::Tensor& b);
torch::Tensor quat_conjugate(const torch::Tensor& q);
torch::Tensor quat_to_matrix(const torch::Tensor& q);

}  // namespace mdn
