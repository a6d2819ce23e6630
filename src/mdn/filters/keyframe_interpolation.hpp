// Keyframe interpolation (paper section 4.1): keep one frame in `step` (frames 0, step, 2 step,
// ... and the last frame, so nothing is extrapolated) and rebuild every frame from them.
// Kinds follow scipy.interpolate.interp1d: nearest, linear, and the interpolating B-splines of
// degree 2 (quadratic) and 3 (cubic) with scipy's not-a-knot knot choice (make_interp_spline).
// Fewer keys than a kind needs fall back to the highest degree they allow.
#pragma once

#include <string>
#include <vector>

#include "mdn/filters/track.hpp"

namespace mdn {

enum class InterpolationKind { Nearest, Linear, Quadratic, Cubic };
InterpolationKind parse_interpolation_kind(const std::string& name);
std::string interpolation_kind_name(InterpolationKind k);

/// Values of the interpolant through (key_times[i], key_values.row(i)) at `times`.
Track interpolate(const std::vector<double>& key_times, const Track& key_values, const std::vector<double>& times,
                  InterpolationKind kind);

std::vector<int> keyframe_indices(int frames, int step);
Track keyframe_interpolate(const Track& x, int step, InterpolationKind kind);

}  // namespace mdn
