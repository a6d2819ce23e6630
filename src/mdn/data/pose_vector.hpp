// Body-pose vectors: the local rotations of a selection of joints as continuous axis-angle.
//
// Contract. A pose matrix is frames x (3 * joints), radians, joint-major within a row
// (joint k occupies columns 3k..3k+2), in the order of the selection. Along time each joint's
// vector is continuous through pi (PROTOCOL.md): frame 0 takes the angle in [0, pi], every later
// frame the equivalent vector nearest the previous one.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mdn/core/motion.hpp"

namespace mdn {

using PoseMatrix = Eigen::MatrixXd;

/// The body joints of a single clip when no model says otherwise: SMPL joints 1..21 for an SMPL
/// skeleton, else the joints below the motion root (core/motion_analysis.hpp) with three rotation
/// channels that move in the clip (ignoring a cgspeed reference T-pose frame).
std::vector<int> default_body_joints(const Motion& m);
/// The joints `default_body_joints` chooses among, below the motion root `root`: SMPL's 21 body
/// joints, else every joint after the root with three rotation channels. Where
/// `candidates_need_motion`, only those that move are chosen.
std::vector<int> candidate_body_joints(const Skeleton& s, int root);
bool candidates_need_motion(const Skeleton& s);

PoseMatrix body_pose(const Motion& m, const std::vector<int>& joints);
PoseMatrix body_pose(const Motion& m, const std::vector<int>& joints, int begin, int end);
/// Writes a pose matrix back as the rotations of `joints` (rows = frames of m).
void set_body_pose(Motion& m, const std::vector<int>& joints, const PoseMatrix& pose);

/// Makes each joint's axis-angle track of `pose` continuous in time (in place).
void make_axis_angle_continuous(PoseMatrix& pose);

/// Joint indices of `names` in `skeleton`; InputError "where: has no joint 'name'" for the first absent one.
std::vector<int> joints_by_name(const Skeleton& skeleton, const std::vector<std::string>& names, const std::string& where);
std::vector<std::string> joint_names(const Skeleton& skeleton, const std::vector<int>& joints);

}  // namespace mdn
