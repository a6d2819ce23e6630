// Poses of every joint of a skeleton, a frame at a time: the clip driver for streams
// (denoise/motion_stream.hpp) behind the Stream interface, for callers that hold poses as arrays
// (an engine's skeleton, the C API, Python). Public header (include/mdn/mdn.hpp).
//
// Contract. A frame is the skeleton's J joints' local rotations, J x 4 values (w, x, y, z), in the
// skeleton's joint order, followed, with `translations`, by their local translations, J x 3 values
// in file units (denoise/pose_arrays.hpp); without them every joint keeps its rest offset (a pose
// of rotations only). The stream hands out what `denoise_pose_arrays` gives for the same frames,
// in the same layout, but where `keep_contacts` pins on the contacts decided so far
// (MotionStream's rule). The joints denoised, the root (its translation too unless `keep_root`),
// the reference T-pose and the pins are MotionStream's rules: the stream is `mdn stream` on the
// same frames. `lookahead()` is MotionStream's (the method's plus one: the first frames tell the
// stream what the clip is): after push n, exactly n - lookahead() frames have come out. A
// quaternion that is zero or not finite, or a translation that is not finite, is an InputError
// naming the stream, the frame and the joint. A method that does not stream, runs at another rate
// or cannot serve the skeleton, and `keep_contacts` on a skeleton without legs, are InputErrors
// when the stream opens.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/denoise/method.hpp"
#include "mdn/denoise/motion_stream.hpp"

namespace mdn {

struct PoseStreamOptions {
  bool translations = false;  // frames carry each joint's local translation after the rotations
  bool keep_root = false;     // leave the root's translation and orientation as they come
  bool keep_contacts = false; // pin the feet while they touch the ground
  std::vector<std::string> ankles;  // with keep_contacts: as --ankles (feet/foot_rig.hpp)
};

class RotationStream : public Stream {
 public:
  RotationStream(const Method& method, std::shared_ptr<const Skeleton> skeleton, double fps, std::string name = "stream",
                 PoseStreamOptions options = {});
  int channels() const override { return (options_.translations ? 7 : 4) * skeleton_->num_joints(); }
  int lookahead() const override { return stream_->lookahead(); }
  bool push(const double* in, double* out) override;
  bool flush(double* out) override;
  void reset() override;

 private:
  const Method& method_;
  std::shared_ptr<const Skeleton> skeleton_;
  double fps_;
  std::string name_;
  PoseStreamOptions options_;
  std::unique_ptr<MotionStream> stream_;
  std::deque<Motion> ready_;
  std::vector<Motion> batch_;
  long pushed_ = 0, handed_ = 0;
  bool flushed_ = false;

  bool hand_out(double* out, bool all);
};

}  // namespace mdn
