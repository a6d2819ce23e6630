// AMASS / SMPL motion files (.npz) on the SMPL kinematic tree.
//
// Contract. Keys: `poses` (N x 72 SMPL, or N x 156 SMPL-H: body joints 0..21 then 30 hand
// joints), `trans` (N x 3, metres), `mocap_framerate` (or `mocap_frame_rate`), optional `betas`
// and `gender`. The motion has the 24 SMPL joints (names below); SMPL-H's finger joints are not
// represented (joints 22, 23 stay at identity) and are written back exactly as read. The body
// pose of the paper is joints 1..21. Units are metres (unit_mm = 1000), the model's own axes.
// Rest offsets come from a SMPL-format model .npz (v_template, J_regressor, shapedirs,
// kintree_table) with the clip's betas, when given; otherwise from `default_smpl_skeleton()`,
// built from anthropometric segment proportions of a 1.70 m figure (docs/formats.md).
#pragma once

#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/io/limits.hpp"

namespace mdn {

/// What the AMASS reader keeps of a file besides its pose and translation values (`values`:
/// frames x (pose_width + 3)): the body shape, the gender and the pose width.
struct AmassSource : ClipSource {
  std::vector<double> betas;
  std::string gender;
  int pose_width = 0;  // 72 (SMPL) or 156 (SMPL-H)
};

struct AmassReadOptions {
  bool allow_nonfinite = false;
  std::string smpl_model;  // optional SMPL-format model .npz
  ReadLimits limits;
};

const std::vector<std::string>& smpl_joint_names();
const std::vector<int>& smpl_parents();

Skeleton default_smpl_skeleton();
/// Rest skeleton from a SMPL-format model file, shaped by `betas` (may be empty).
Skeleton smpl_skeleton_from_model(const std::string& model_path, const std::vector<double>& betas,
                                  const ReadLimits& limits = {});
/// True when the skeleton has the SMPL joints, names and parents (so it can be written as AMASS).
bool is_smpl_skeleton(const Skeleton& s);

Motion read_amass(const std::string& path, const AmassReadOptions& options = {});
void write_amass(const Motion& motion, const std::string& path);

}  // namespace mdn
