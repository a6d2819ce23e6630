// Missing keypoints filled for a method: what the clip driver (denoise/clip_denoise.hpp) hands a
// method in place of a point not detected, and what a keypoint trainer must hand its network alike.
//
// Contract. `in` holds F frames x P points x D coordinates, frame-major; a point is missing in a
// frame when any of its coordinates is NaN. `work` receives the values as doubles with each
// missing point filled per coordinate by linear interpolation between the nearest frames where
// the point is seen (held at the ends); a point never seen becomes zeros.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace mdn {

template <typename T>
void fill_missing_points(const T* in, std::vector<double>& work, int F, int P, int D) {
  const auto missing = [&](int f, int k) {
    const T* p = in + (static_cast<size_t>(f) * P + k) * D;
    return std::any_of(p, p + D, [](T v) { return std::isnan(v); });
  };
  work.assign(in, in + static_cast<size_t>(F) * P * D);
  for (int k = 0; k < P; ++k) {
    std::vector<int> seen;
    for (int f = 0; f < F; ++f)
      if (!missing(f, k)) seen.push_back(f);
    if (static_cast<int>(seen.size()) == F) continue;
    for (int f = 0; f < F; ++f) {
      if (!missing(f, k)) continue;
      double* p = work.data() + (static_cast<size_t>(f) * P + k) * D;
      if (seen.empty()) {
        std::fill(p, p + D, 0.0);
        continue;
      }
      const auto it = std::lower_bound(seen.begin(), seen.end(), f);
      const int b = it == seen.end() ? seen.back() : *it, a = it == seen.begin() ? seen.front() : *(it - 1);
      const double t = b == a ? 0.0 : static_cast<double>(f - a) / (b - a);
      const T *pa = in + (static_cast<size_t>(a) * P + k) * D, *pb = in + (static_cast<size_t>(b) * P + k) * D;
      for (int c = 0; c < D; ++c) p[c] = (1 - t) * pa[c] + t * pb[c];
    }
  }
}

}  // namespace mdn
