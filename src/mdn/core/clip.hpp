// Clip: one container for either kind of motion, so that every reader, method, stream and
// caller (the CLI, an engine, Python) passes the same type.
// Public header (include/mdn/mdn.hpp).
//
// Contract. A clip holds a Motion (rotations on a skeleton) or Keypoints (points in a layout);
// `kind()` says which, and the accessor of the other kind throws std::logic_error. Both share
// the frame-major storage and the checked frame rate of their own headers.
#pragma once

#include <variant>

#include "mdn/core/keypoints.hpp"
#include "mdn/core/motion.hpp"

namespace mdn {

class Clip {
 public:
  Clip(Motion motion) : value_(std::move(motion)) {}
  Clip(Keypoints keypoints) : value_(std::move(keypoints)) {}

  ClipKind kind() const { return value_.index() == 0 ? ClipKind::Rotations : ClipKind::Keypoints; }
  ClipDescription description() const;
  int num_frames() const;
  double fps() const;

  const Motion& motion() const;
  Motion& motion();
  const Keypoints& keypoints() const;
  Keypoints& keypoints();

  Clip slice(int begin, int end) const;

 private:
  std::variant<Motion, Keypoints> value_;
};

}  // namespace mdn
