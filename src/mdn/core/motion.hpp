// Motion: rotations on a skeleton, the clip kind every BVH and AMASS file becomes: a skeleton, a
// frame rate, and per frame the local rotation and local translation of every joint.
// Public header (include/mdn/mdn.hpp).
//
// Contract. Storage is frame-major: element (f, j) is at f * num_joints + j, rotations as unit
// quaternions (Eigen's Quaterniond: constructed as (w, x, y, z), stored x, y, z, w), translations
// as three values. `translation(f, j)` is the joint's local offset from its parent for that frame:
// the skeleton's rest offset with any position channels of the clip applied (for the root, the
// root position). Rotations are local to the parent. Units are the skeleton's file units.
// The skeleton is shared and immutable (no joint count can change behind the frames); the frame
// rate is checked on construction and on every change (core/clip_description.hpp).
//
// A motion read from a file keeps its `source`: what the reader keeps of the file (the channel
// values as read and any format details, io/), and `source_row`, the source row of each frame
// (-1 for a frame that was synthesised). Writers emit the source values for every joint whose
// rotation and translation still equal the ones computed from them, so that channels a denoiser
// did not touch are written back exactly as read.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mdn/core/clip_description.hpp"
#include "mdn/core/skeleton.hpp"

namespace mdn {

/// What a reader keeps of a file: its format and the channel values as read. Readers derive from
/// it to keep their format's own details (io/bvh.hpp, io/amass.hpp).
struct ClipSource {
  virtual ~ClipSource() = default;
  std::string format;  // "bvh", "amass"
  // Source frames x source channels, in the file's units (degrees for BVH), row-major.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values;
};

class Motion {
 public:
  Motion();
  /// Every frame at the rest pose: identity rotations, translations = rest offsets.
  Motion(std::shared_ptr<const Skeleton> skeleton, double fps, int num_frames);
  Motion(Skeleton skeleton, double fps, int num_frames);

  const Skeleton& skeleton() const { return *skeleton_; }
  const std::shared_ptr<const Skeleton>& shared_skeleton() const { return skeleton_; }
  int num_frames() const { return num_frames_; }
  int num_joints() const { return skeleton_->num_joints(); }
  double fps() const { return fps_; }
  void set_fps(double fps);
  double duration() const { return num_frames_ / fps_; }
  ClipDescription description() const;

  Quat& rotation(int f, int j) { return rotations_[static_cast<size_t>(f) * num_joints() + j]; }
  const Quat& rotation(int f, int j) const { return rotations_[static_cast<size_t>(f) * num_joints() + j]; }
  Vec3& translation(int f, int j) { return translations_[static_cast<size_t>(f) * num_joints() + j]; }
  const Vec3& translation(int f, int j) const { return translations_[static_cast<size_t>(f) * num_joints() + j]; }
  const Quat* rotations_of(int f) const { return rotations_.data() + static_cast<size_t>(f) * num_joints(); }
  const Vec3* translations_of(int f) const { return translations_.data() + static_cast<size_t>(f) * num_joints(); }

  const std::shared_ptr<const ClipSource>& source() const { return source_; }
  const std::vector<int>& source_rows() const { return source_row_; }
  int source_row(int f) const { return source_row_.empty() ? -1 : source_row_[f]; }
  void set_source(std::shared_ptr<const ClipSource> src, std::vector<int> rows);
  void drop_source();

  /// Frames [begin, end), with their source rows.
  Motion slice(int begin, int end) const;
  /// Frames begin, begin + step, ... (exact copies, source rows kept).
  Motion decimate(int begin, int step) const;

 private:
  std::shared_ptr<const Skeleton> skeleton_;
  double fps_ = 30.0;
  int num_frames_ = 0;
  std::vector<Quat> rotations_;
  std::vector<Vec3> translations_;
  std::shared_ptr<const ClipSource> source_;
  std::vector<int> source_row_;
};

/// Resample to `fps`: frame i of the result is at time i / fps of the input. Rotations by slerp,
/// translations linearly. When the input rate is an integer multiple of `fps`, frames are copied
/// exactly (the protocol's "every 4th frame" at 120 -> 30 fps) and their source rows kept.
Motion resample(const Motion& m, double fps);

/// `n` frames at `fps` sampled at input positions first, first + step, ... (in input frames,
/// clamped to the first and last frame): rotations by slerp, translations linearly. `resample`
/// is its case first = 0, step = input fps / fps.
Motion sample_frames(const Motion& m, double first, double step, int n, double fps);

}  // namespace mdn
