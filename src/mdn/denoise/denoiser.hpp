// The Denoiser interface every method implements, classical or learned.
//
// Contract. A denoiser maps a body-pose track (frames x 3K continuous axis-angle, radians, see
// data/pose_vector.hpp) sampled at `fps` to a track of the same shape; it changes nothing else.
// Methods that work on any channels (the classical filters) also offer `filter_track`, used for
// the root's translation and orientation. `denoise_motion` applies a method to a whole Motion:
// the body joints' rotations, and, unless `keep_root` or the method has no track filter, the
// root translation (per axis) and orientation (as a sign-aligned quaternion track, re-normalised).
// Every other channel is passed through untouched.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/filters/track.hpp"

namespace mdn {

class Denoiser {
 public:
  virtual ~Denoiser() = default;
  /// The method's name with its parameters, e.g. "gaussian:sigma=2".
  virtual std::string name() const = 0;
  virtual PoseMatrix denoise(const PoseMatrix& noisy, double fps) = 0;
  /// Filters arbitrary channels (root tracks); nullopt when the method cannot.
  virtual std::optional<Track> filter_track(const Track& x, double fps) { return std::nullopt; }
  /// The body joints the method was trained on (learned methods); empty: any selection.
  virtual std::vector<std::string> required_joints() const { return {}; }
  /// Frame rate the method expects (learned methods); 0: any.
  virtual double required_fps() const { return 0.0; }
  /// Frames per window of methods that run a clip as cross-faded windows with a third of
  /// overlap (denoise/windowing.hpp); 0: the method sees the whole track at once.
  virtual int window_frames() const { return 0; }
};

struct DenoiseMotionOptions {
  bool keep_root = false;
};

/// The motion with `joints` denoised (and the root, see above).
Motion denoise_motion(Denoiser& method, const Motion& noisy, const std::vector<int>& joints, const DenoiseMotionOptions& options = {});

}  // namespace mdn
