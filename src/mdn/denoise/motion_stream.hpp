// The clip driver for frames as they arrive: `denoise_clip`'s path for rotations on a skeleton
// (denoise/clip_denoise.hpp) with a streaming method, one frame at a time, so that `mdn stream`
// writes each frame as soon as it is ready and writes what `mdn denoise` writes for the file.
// Public header (include/mdn/mdn.hpp).
//
// Contract. Frames are one-frame motions of one skeleton and rate (io/bvh.hpp's BvhStreamReader
// makes them); `push` takes one and appends to `ready` the frames whose estimates are out, in
// order, each the input frame with the denoised joints (and root) replaced, keeping its source
// so that untouched channels are written back as read. What the offline driver learns from the
// whole clip, the stream learns from its first frames:
//  - whether frame 0 is the cgspeed reference T-pose (io/reference_pose.hpp), from frames 0 and 1;
//    it is handed out as it is, and the streams start at the take;
//  - the motion root (core/motion_analysis.hpp), from the take's first two frames;
//  - the joints: those named, else the method's, else every candidate (data/pose_vector.hpp);
//    where the offline driver keeps only the joints that move, a joint is handed out as it came
//    until it first moves (the same test, against the take's first frame), then its estimate;
//    the offline driver of a streaming method follows the same rule (ClipDenoiseOptions::
//    joints_by_motion), so the two write the same bytes.
// With `keep_contacts` (before the first push), each frame handed out has its feet pinned by
// feet/foot_pin_stream.hpp on contacts decided on the input frames pushed by then (the method's
// lookahead), where `mdn denoise --keep-contacts` pins on the whole clip's contacts: the two
// differ there. `keep_contacts` on a skeleton without legs (or with an unknown ankle) is an
// InputError naming the stream.
// So the stream holds a frame at most `lookahead()` pushes: the method's lookahead plus one. A
// method that does not stream, runs at another rate, or cannot serve the skeleton is an
// InputError naming the stream. State is bounded by the lookahead.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/denoise/method.hpp"

namespace mdn {

class FootPinStream;

class MotionStream {
 public:
  MotionStream(const Method& method, std::shared_ptr<const Skeleton> skeleton, double fps, std::vector<std::string> joint_names = {},
               bool keep_root = false, std::string name = "stream");
  ~MotionStream();
  int lookahead() const { return method_.requirements().lookahead + 1; }
  void push(const Motion& frame, std::vector<Motion>& ready);
  /// Pin the feet of every frame handed out; `ankles` as --ankles (feet/foot_rig.hpp). Before the first push.
  void keep_contacts(const std::vector<std::string>& ankles = {});
  /// After the last push: every frame still held.
  void flush(std::vector<Motion>& ready);
  /// The joints denoised (empty before the first two frames).
  const std::vector<int>& joints() const { return joints_; }

 private:
  const Method& method_;
  std::shared_ptr<const Skeleton> skeleton_;
  double fps_;
  std::vector<std::string> names_;
  bool keep_root_;
  std::string name_;

  std::vector<Motion> first_;  // frames before the start
  bool started_ = false, flushed_ = false, tpose_ = false;
  int root_ = 0;
  bool root_position_ = false;
  std::vector<int> joints_;
  std::vector<char> moved_;  // per joint of joints_: has it moved since the take's first frame
  bool filter_moving_only_ = false;
  Motion reference_;  // the take's first frame
  std::unique_ptr<Stream> body_, position_, orientation_;
  std::vector<Vec3> previous_axis_angle_;
  Quat previous_orientation_;
  long fed_ = 0;
  std::deque<Motion> waiting_;  // frames in the streams, oldest first
  std::unique_ptr<FootPinStream> pins_;  // with keep_contacts

  void start(std::vector<Motion>& ready);
  void feed(const Motion& frame, std::vector<Motion>& ready);
  void emit(const std::vector<double>& body, const double* position, const double* orientation, std::vector<Motion>& ready);
};

}  // namespace mdn
