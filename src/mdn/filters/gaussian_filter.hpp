// Gaussian smoothing along time, scipy.ndimage.gaussian_filter1d's definition: kernel of
// standard deviation `sigma` frames truncated at `truncate` sigma, normalised to sum 1, borders
// by half-sample reflection (d c b a | a b c d | d c b a). A constant passes unchanged; a linear
// ramp passes unchanged farther than the kernel radius from either end.
#pragma once

#include "mdn/filters/track.hpp"

namespace mdn {

Track gaussian_filter(const Track& x, double sigma, double truncate = 4.0);

/// Index of sample i (may be outside [0, n)) under half-sample reflection.
int reflect_index(int i, int n);

}  // namespace mdn
