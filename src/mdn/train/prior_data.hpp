// The data a pose prior is trained and measured on: body-pose matrices of the train, validation
// and test splits of a folder (PROTOCOL.md's subject split, 30 fps, T-pose dropped), the body
// joints that move in the training split, and the fixed rotations of every other joint.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mdn/data/dataset.hpp"

namespace mdn {

struct PriorData {
  Skeleton skeleton;
  std::vector<int> body_joints;
  std::vector<Quat> fixed_rotations;   // per joint: its rotation in the first training frame
  std::vector<PoseMatrix> train, validation, test;  // one matrix per clip
  std::vector<std::string> train_clips, validation_clips, test_clips;
  double fps = 30.0;

  static PriorData load(const std::string& folder, const DatasetOptions& options, bool quiet);
  /// Uses a given joint selection instead of the moving joints (for a model's own selection).
  static PriorData load_with_joints(const std::string& folder, const DatasetOptions& options,
                                    const std::vector<std::string>& joint_names, bool quiet);
};

/// All clips' rows stacked.
PoseMatrix stack_rows(const std::vector<PoseMatrix>& clips);

}  // namespace mdn
