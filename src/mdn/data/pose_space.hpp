// What a trained model knows about the poses it works on: the skeleton, the body joints (in the
// order of the pose vector), the fixed rotations of every other joint (for its FK), and the frame
// rate. Stored in every model sidecar under the same keys; `match_clip` checks a clip's skeleton
// against it and names the first joint that differs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mdn/core/skeleton.hpp"

namespace mdn {

struct PoseSpace {
  Skeleton skeleton;
  std::vector<int> body_joints;
  std::vector<Quat> fixed_rotations;  // per joint of `skeleton`
  double fps = 30.0;

  void write_json(nlohmann::json& sidecar) const;
  /// InputError naming `where` when a field is missing or inconsistent.
  static PoseSpace from_json(const nlohmann::json& sidecar, const std::string& where);
  /// The clip's indices of the body joints; InputError naming `clip_name` and the first joint that differs.
  std::vector<int> match_clip(const Skeleton& clip, const std::string& clip_name) const;
  std::vector<std::string> body_joint_names() const;
};

}  // namespace mdn
