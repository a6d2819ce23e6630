// Local rotations of every joint of a skeleton, a frame at a time: the clip driver for streams
// (denoise/motion_stream.hpp) behind the Stream interface, for callers that hold poses as
// quaternions (an engine's skeleton, the C API, Python). Public header (include/mdn/mdn.hpp).
//
// Contract. A frame is the skeleton's J joints' local rotations, J x 4 values (w, x, y, z), in the
// skeleton's joint order; the root keeps its rest offset (a pose of rotations only, as
// `denoise_rotation_array` takes it, whose offline run this stream reproduces). The joints denoised,
// the root and the reference T-pose are MotionStream's rules. `lookahead()` is MotionStream's (the
// method's plus one: the first frames tell the stream what the clip is): after push n, exactly
// n - lookahead() frames have come out. A quaternion that is zero or not finite is an InputError
// naming the stream, the frame and the joint. A method that does not stream, runs at another rate
// or cannot serve the skeleton is an InputError when the stream opens.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/denoise/method.hpp"
#include "mdn/denoise/motion_stream.hpp"

namespace mdn {

class RotationStream : public Stream {
 public:
  RotationStream(const Method& method, std::shared_ptr<const Skeleton> skeleton, double fps, std::string name = "stream");
  int channels() const override { return 4 * skeleton_->num_joints(); }
  int lookahead() const override { return stream_->lookahead(); }
  bool push(const double* in, double* out) override;
  bool flush(double* out) override;
  void reset() override;

 private:
  const Method& method_;
  std::shared_ptr<const Skeleton> skeleton_;
  double fps_;
  std::string name_;
  std::unique_ptr<MotionStream> stream_;
  std::deque<Motion> ready_;
  std::vector<Motion> batch_;
  long pushed_ = 0, handed_ = 0;
  bool flushed_ = false;

  bool hand_out(double* out, bool all);
};

}  // namespace mdn
