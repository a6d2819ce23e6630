// A track: frames x channels of real values sampled at a constant rate, each channel filtered
// independently. Every filter here maps a track to a track of the same shape.
// Public header (include/mdn/mdn.hpp).
//
// Views. `TrackView` (read) and `TrackSpan` (written) are Eigen maps over someone else's storage
// with any frame and channel stride, so that a caller's row-major buffer (numpy, C, a file's
// frames x channels) is used in place: `row_major_view(data, frames, channels)` reads element
// (f, c) at data[f * channels + c]. A Track itself converts to either.
#pragma once

#include <Eigen/Core>

namespace mdn {

using Track = Eigen::MatrixXd;
using TrackStride = Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>;
using TrackView = Eigen::Map<const Track, 0, TrackStride>;
using TrackSpan = Eigen::Map<Track, 0, TrackStride>;

inline TrackView row_major_view(const double* data, Eigen::Index frames, Eigen::Index channels) {
  return TrackView(data, frames, channels, TrackStride(1, channels));
}
inline TrackSpan row_major_span(double* data, Eigen::Index frames, Eigen::Index channels) {
  return TrackSpan(data, frames, channels, TrackStride(1, channels));
}
inline TrackView view_of(const Track& t) { return TrackView(t.data(), t.rows(), t.cols(), TrackStride(t.rows(), 1)); }
inline TrackSpan span_of(Track& t) { return TrackSpan(t.data(), t.rows(), t.cols(), TrackStride(t.rows(), 1)); }

}  // namespace mdn
