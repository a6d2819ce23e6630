#include "mdn/core/keypoints.hpp"

#include <cmath>
#include <stdexcept>

namespace mdn {

Keypoints::Keypoints(std::shared_ptr<const KeypointLayout> layout, double fps, int num_frames, bool with_confidence)
    : layout_(std::move(layout)), fps_(check_fps(fps)), num_frames_(num_frames) {
  if (!layout_) throw std::invalid_argument("keypoints need a layout");
  if (num_frames < 0) throw std::invalid_argument("negative frame count");
  positions_.assign(static_cast<size_t>(num_frames) * num_points() * dims(), 0.0);
  if (with_confidence) confidence_.assign(static_cast<size_t>(num_frames) * num_points(), 1.0);
}

void Keypoints::set_fps(double fps) { fps_ = check_fps(fps); }

ClipDescription Keypoints::description() const {
  ClipDescription d;
  d.kind = ClipKind::Keypoints;
  d.fps = fps_;
  d.layout = layout_;
  d.confidence = has_confidence();
  return d;
}

bool Keypoints::missing(int f, int k) const {
  const double* p = point(f, k);
  for (int i = 0; i < dims(); ++i)
    if (std::isnan(p[i])) return true;
  return false;
}

Keypoints Keypoints::slice(int begin, int end) const {
  if (begin < 0 || end > num_frames_ || begin > end) throw std::out_of_range("slice outside the keypoints");
  Keypoints out(layout_, fps_, 0, false);
  out.num_frames_ = end - begin;
  const size_t row = static_cast<size_t>(num_points()) * dims();
  out.positions_.assign(positions_.begin() + begin * row, positions_.begin() + end * row);
  if (has_confidence())
    out.confidence_.assign(confidence_.begin() + static_cast<size_t>(begin) * num_points(), confidence_.begin() + static_cast<size_t>(end) * num_points());
  return out;
}

}  // namespace mdn
