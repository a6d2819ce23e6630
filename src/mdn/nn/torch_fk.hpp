// Differentiable forward kinematics in LibTorch: body-pose vectors -> joint positions.
//
// Contract. Input [..., 3K] axis-angle (radians) of the K body joints, in the selection's order.
// Every other joint takes a fixed local rotation (the constant pose of the training data); the
// root sits at the origin with identity orientation, so positions describe the body's shape, not
// its place. Output [..., J, 3] in metres (file units times unit_mm / 1000; file units when the
// unit is unknown) for every joint of the skeleton, End Sites excluded.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "mdn/core/skeleton.hpp"

namespace mdn {

/// Rotation matrices [..., 3, 3] of axis-angle vectors [..., 3] (Rodrigues; smooth at zero).
torch::Tensor axis_angle_to_matrix(const torch::Tensor& v);

class TorchFk {
 public:
  TorchFk() = default;
  TorchFk(const Skeleton& skeleton, const std::vector<int>& body_joints, const std::vector<Quat>& fixed_rotations);
  torch::Tensor positions(const torch::Tensor& pose) const;
  /// The same from the body joints' local rotation matrices [..., K, 3, 3].
  torch::Tensor positions_from_rotations(const torch::Tensor& body_rotations) const;
  int num_joints() const { return static_cast<int>(parents_.size()); }

 private:
  std::vector<int> parents_;
  std::vector<int> body_slot_;  // per joint: index in the selection, or -1
  torch::Tensor offsets_;       // [J, 3] metres
  torch::Tensor fixed_;         // [J, 3, 3]
  // Joints grouped by depth, so that each level is one batched step: its joints, their parents'
  // positions in the concatenated output so far, and, for body joints, their pose slots.
  struct Level {
    torch::Tensor joints, parent_rows, body_rows, fixed_rows, perm;  // index tensors
    std::vector<int> joint_ids;
    std::vector<int64_t> body_pos, fixed_pos;  // positions within the level
  };
  std::vector<Level> levels_;
  torch::Tensor order_;  // output row of each joint in the level-concatenated layout
};

}  // namespace mdn
