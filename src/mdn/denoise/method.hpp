// The method interface every denoiser implements, classical or learned, offline or streaming.
// Public header (include/mdn/mdn.hpp).
//
// Contract. A configured `Method` is const: it holds its parameters and models, no per-run state,
// and one instance may serve several threads at once. It states what it accepts in its
// `requirements()` (denoise/requirements.hpp). It works on tracks, the representation a clip
// driver derives from a clip (denoise/clip_denoise.hpp): frames x channels of reals at one rate,
// described by a `TrackInfo`:
//  - body pose: the continuous axis-angle rotations of `joints` of a skeleton (3 columns per
//    joint, radians, data/pose_vector.hpp);
//  - root position (3 columns, file units), root orientation (4 columns, a sign-aligned quaternion
//    w, x, y, z track), keypoint coordinates (points x dims columns): only methods with
//    `any_channels` take these.
// `denoise` reads the caller's storage through a view and writes the caller's storage through a
// span of the same shape (distinct memory); the value-returning overload is for convenience.
// Bad input (a track the method cannot serve) is an InputError naming `info.name`.
//
// Streams. A method with `requirements().lookahead >= 0` opens streams: each owns its state,
// takes one frame per `push` (NaN entries: missing values) and returns the estimate of the frame
// pushed `lookahead` calls earlier, once it exists; `flush` then hands out the frames still held,
// one per call; `reset` starts over. State is bounded: it does not grow with the stream. The
// offline run of a streaming method is its stream run over the track, so both give the same numbers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mdn/core/keypoint_layout.hpp"
#include "mdn/core/skeleton.hpp"
#include "mdn/denoise/requirements.hpp"
#include "mdn/filters/track.hpp"

namespace mdn {

enum class TrackKind { BodyPose, RootPosition, RootOrientation, Coordinates };

struct TrackInfo {
  TrackKind kind = TrackKind::BodyPose;
  double fps = 30.0;
  std::shared_ptr<const Skeleton> skeleton;       // body pose: the skeleton, when known
  std::vector<int> joints;                         // body pose: the joint of each column triple
  std::shared_ptr<const KeypointLayout> layout;   // coordinates
  std::string name = "track";                      // the clip, for messages
};

class Stream {
 public:
  virtual ~Stream() = default;
  virtual int channels() const = 0;
  virtual int lookahead() const = 0;
  /// `in` holds one frame; when the frame pushed `lookahead()` calls ago is ready, writes its
  /// estimate to `out` and returns true.
  virtual bool push(const double* in, double* out) = 0;
  /// After the last push: writes the next frame still held back and returns true; false when
  /// every pushed frame has been handed out.
  virtual bool flush(double* out) = 0;
  virtual void reset() = 0;
};

class Method {
 public:
  virtual ~Method() = default;
  /// The method's name with its parameters, e.g. "gaussian:sigma=2".
  virtual std::string name() const = 0;
  virtual const MethodRequirements& requirements() const = 0;

  void denoise(const TrackView& in, TrackSpan out, const TrackInfo& info) const;
  Track denoise(const Track& in, const TrackInfo& info) const;
  /// InputError for a method that does not stream or a track it cannot serve.
  std::unique_ptr<Stream> open_stream(const TrackInfo& info, int channels) const;
  /// InputError naming `stream` where the method does not stream, or runs at another rate than
  /// a stream at `fps` (a stream is not resampled): what every clip-level stream checks first.
  void require_stream(double fps, const std::string& stream) const;

 protected:
  /// The offline run on a checked track; the default runs the method's stream over it.
  virtual void run(const TrackView& in, TrackSpan out, const TrackInfo& info) const;
  /// The same on a track the caller owns, returning a new one: methods that compute into a
  /// Track of their own override it to save the copies through views.
  virtual Track run_track(const Track& in, const TrackInfo& info) const;
  /// Streaming methods: a new stream over `channels` values per frame.
  virtual std::unique_ptr<Stream> make_stream(const TrackInfo& info, int channels) const;

 private:
  void check_track(const TrackInfo& info, Eigen::Index channels) const;
};

}  // namespace mdn
