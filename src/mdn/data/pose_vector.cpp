#include "mdn/data/pose_vector.hpp"

#include <algorithm>

#include "mdn/core/motion_analysis.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/reference_pose.hpp"
#include "mdn/io/amass.hpp"

namespace mdn {

std::vector<int> candidate_body_joints(const Skeleton& s, int root) {
  std::vector<int> out;
  if (is_smpl_skeleton(s)) {
    for (int j = 1; j <= 21; ++j) out.push_back(s.find(smpl_joint_names()[j]));
    return out;
  }
  for (int j = root + 1; j < s.num_joints(); ++j)
    if (s.has_full_rotation(j)) out.push_back(j);
  return out;
}

bool candidates_need_motion(const Skeleton& s) { return !is_smpl_skeleton(s); }

std::vector<int> default_body_joints(const Motion& m) {
  const std::vector<int> all = candidate_body_joints(m.skeleton(), motion_root(m));
  if (!candidates_need_motion(m.skeleton())) return all;
  const std::vector<int> moving = animated_joints(m, has_reference_tpose(m) ? 1 : 0);
  std::vector<int> out;
  for (int j : all)
    if (std::find(moving.begin(), moving.end(), j) != moving.end()) out.push_back(j);
  return out;
}

PoseMatrix body_pose(const Motion& m, const std::vector<int>& joints) { return body_pose(m, joints, 0, m.num_frames()); }

PoseMatrix body_pose(const Motion& m, const std::vector<int>& joints, int begin, int end) {
  const int K = static_cast<int>(joints.size());
  PoseMatrix p(end - begin, 3 * K);
  for (int k = 0; k < K; ++k) {
    Vec3 prev = Vec3::Zero();
    for (int f = begin; f < end; ++f) {
      const Quat& q = m.rotation(f, joints[k]);
      const Vec3 v = f == begin ? quat_to_axis_angle(q) : axis_angle_near(q, prev);
      p.block<1, 3>(f - begin, 3 * k) = v.transpose();
      prev = v;
    }
  }
  return p;
}

void set_body_pose(Motion& m, const std::vector<int>& joints, const PoseMatrix& pose) {
  for (int f = 0; f < m.num_frames(); ++f)
    for (size_t k = 0; k < joints.size(); ++k)
      m.rotation(f, joints[k]) = axis_angle_to_quat(pose.block<1, 3>(f, 3 * k).transpose());
}

void make_axis_angle_continuous(PoseMatrix& pose) {
  for (int k = 0; k < pose.cols() / 3; ++k)
    for (int f = 1; f < pose.rows(); ++f) {
      const Vec3 prev = pose.block<1, 3>(f - 1, 3 * k).transpose();
      const Vec3 v = axis_angle_near(axis_angle_to_quat(pose.block<1, 3>(f, 3 * k).transpose()), prev);
      pose.block<1, 3>(f, 3 * k) = v.transpose();
    }
}

std::vector<int> joints_by_name(const Skeleton& s, const std::vector<std::string>& names, const std::string& where) {
  std::vector<int> out;
  for (const auto& n : names) {
    const int j = s.find(n);
    if (j < 0) throw InputError(where, "has no joint '" + n + "'");
    out.push_back(j);
  }
  return out;
}

std::vector<std::string> joint_names(const Skeleton& s, const std::vector<int>& joints) {
  std::vector<std::string> out;
  for (int j : joints) out.push_back(s.joint(j).name);
  return out;
}

}  // namespace mdn
