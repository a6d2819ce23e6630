// Keypoints: a clip of 2D or 3D point positions in a layout, as pose estimators write them.
// Public header (include/mdn/mdn.hpp).
//
// Contract. Positions are frame-major, row-major: point k of frame f is the `dims()` values at
// data() + (f * num_points() + k) * dims(), in the producer's units (pixels for 2D). An optional
// confidence per frame and point (frames x points, row-major) is kept as given; without one,
// every point has confidence 1. A point is missing in a frame when any of its coordinates is NaN
// (readers map "not detected" to NaN); its confidence is then irrelevant. The layout is shared
// and immutable; the frame rate is checked (core/clip_description.hpp).
#pragma once

#include <memory>
#include <vector>

#include "mdn/core/clip_description.hpp"
#include "mdn/core/keypoint_layout.hpp"

namespace mdn {

class Keypoints {
 public:
  Keypoints() = default;
  /// Every position 0, every confidence 1.
  Keypoints(std::shared_ptr<const KeypointLayout> layout, double fps, int num_frames, bool with_confidence = false);

  const KeypointLayout& layout() const { return *layout_; }
  const std::shared_ptr<const KeypointLayout>& shared_layout() const { return layout_; }
  int num_frames() const { return num_frames_; }
  int num_points() const { return layout_ ? layout_->num_points() : 0; }
  int dims() const { return layout_ ? layout_->dims() : 0; }
  double fps() const { return fps_; }
  void set_fps(double fps);
  bool has_confidence() const { return !confidence_.empty(); }
  ClipDescription description() const;

  double* point(int f, int k) { return positions_.data() + (static_cast<size_t>(f) * num_points() + k) * dims(); }
  const double* point(int f, int k) const { return positions_.data() + (static_cast<size_t>(f) * num_points() + k) * dims(); }
  double confidence(int f, int k) const { return confidence_.empty() ? 1.0 : confidence_[static_cast<size_t>(f) * num_points() + k]; }
  /// Requires has_confidence() (std::out_of_range otherwise).
  void set_confidence(int f, int k, double c) { confidence_.at(static_cast<size_t>(f) * num_points() + k) = c; }
  bool missing(int f, int k) const;

  double* data() { return positions_.data(); }
  const double* data() const { return positions_.data(); }
  /// frames x points, or nullptr without confidence.
  const double* confidence_data() const { return confidence_.empty() ? nullptr : confidence_.data(); }

  /// Frames [begin, end).
  Keypoints slice(int begin, int end) const;

 private:
  std::shared_ptr<const KeypointLayout> layout_;
  double fps_ = 30.0;
  int num_frames_ = 0;
  std::vector<double> positions_;
  std::vector<double> confidence_;
};

}  // namespace mdn
