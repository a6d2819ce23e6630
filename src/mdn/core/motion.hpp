// Motion: a skeleton, a frame rate, and per frame the local rotation and local translation of
// every joint.
//
// Contract. Arrays are frame-major: element (f, j) is at f * num_joints + j. `translation(f, j)`
// is the joint's local offset from its parent for that frame: the skeleton's rest offset with any
// position channels of the clip applied (for the root it is the root position). Rotations are unit
// quaternions (w, x, y, z), local to the parent. Units are the skeleton's file units.
//
// A motion read from a file keeps `source`: the channel values exactly as read, and `source_row`,
// the source row of each frame (-1 for a frame that was synthesised). Writers emit the source
// values for every joint whose rotation and translation still equal the ones computed from them,
// so that channels a denoiser did not touch are written back exactly as read.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mdn/core/skeleton.hpp"

namespace mdn {

struct MotionSource {
  std::string format;       // "bvh" or "amass"
  // Source frames x source channels, in the file's units (degrees for BVH), row-major.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values;
  // BVH only, optional: the original text of every value, for byte-exact write-back.
  std::string text;
  std::vector<uint32_t> token_start;  // per value, row-major like `values`
  std::vector<uint16_t> token_length;
  std::string frame_time_text;  // BVH: the "Frame Time:" value as written
  // AMASS only.
  std::vector<double> betas;
  std::string gender;
  int pose_width = 0;  // 72 (SMPL) or 156 (SMPL-H)
  bool has_text() const { return !token_start.empty(); }
};

class Motion {
 public:
  Motion() = default;
  /// Every frame at the rest pose: identity rotations, translations = rest offsets.
  Motion(Skeleton skeleton, double fps, int num_frames);

  const Skeleton& skeleton() const { return skeleton_; }
  Skeleton& mutable_skeleton() { return skeleton_; }
  int num_frames() const { return num_frames_; }
  int num_joints() const { return skeleton_.num_joints(); }
  double fps() const { return fps_; }
  void set_fps(double fps) { fps_ = fps; }
  double duration() const { return num_frames_ / fps_; }

  Quat& rotation(int f, int j) { return rotations_[static_cast<size_t>(f) * num_joints() + j]; }
  const Quat& rotation(int f, int j) const { return rotations_[static_cast<size_t>(f) * num_joints() + j]; }
  Vec3& translation(int f, int j) { return translations_[static_cast<size_t>(f) * num_joints() + j]; }
  const Vec3& translation(int f, int j) const { return translations_[static_cast<size_t>(f) * num_joints() + j]; }
  const Quat* rotations_of(int f) const { return rotations_.data() + static_cast<size_t>(f) * num_joints(); }
  const Vec3* translations_of(int f) const { return translations_.data() + static_cast<size_t>(f) * num_joints(); }

  const std::shared_ptr<const MotionSource>& source() const { return source_; }
  const std::vector<int>& source_rows() const { return source_row_; }
  int source_row(int f) const { return source_row_.empty() ? -1 : source_row_[f]; }
  void set_source(std::shared_ptr<const MotionSource> src, std::vector<int> rows);
  void drop_source();

  /// Frames [begin, end), with their source rows.
  Motion slice(int begin, int end) const;
  /// Frames begin, begin + step, ... (exact copies, source rows kept).
  Motion decimate(int begin, int step) const;

 private:
  Skeleton skeleton_;
  double fps_ = 30.0;
  int num_frames_ = 0;
  std::vector<Quat> rotations_;
  std::vector<Vec3> translations_;
  std::shared_ptr<const MotionSource> source_;
  std::vector<int> source_row_;
};

/// Resample to `fps`: frame i of the result is at time i / fps of the input. Rotations by slerp,
/// translations linearly. When the input rate is an integer multiple of `fps`, frames are copied
/// exactly (the protocol's "every 4th frame" at 120 -> 30 fps) and their source rows kept.
Motion resample(const Motion& m, double fps);

}  // namespace mdn
