#include "mdn/denoise/windowing.hpp"

#include <cmath>
#include <stdexcept>

#include "mdn/filters/gaussian_filter.hpp"

namespace mdn {

std::vector<int> window_starts(int frames, int T, int overlap) {
  if (T < 1 || overlap < 0 || overlap >= T) throw std::invalid_argument("window overlap must be in [0, T)");
  std::vector<int> s;
  if (frames <= T) return {0};
  const int hop = T - overlap;
  for (int start = 0;; start += hop) {
    if (start + T >= frames) {
      s.push_back(frames - T);
      break;
    }
    s.push_back(start);
  }
  return s;
}

Track denoise_windowed(const Track& x, int T, int overlap, const BatchWindowFunction& f) {
  const int n = static_cast<int>(x.rows());
  if (n == 0) return x;
  if (n < T) {
    Track padded(T, x.cols());
    for (int i = 0; i < T; ++i) padded.row(i) = x.row(reflect_index(i, n));
    return f({padded}).front().topRows(n);
  }
  const auto starts = window_starts(n, T, overlap);
  std::vector<Track> windows;
  for (int s : starts) windows.push_back(x.middleRows(s, T));
  const std::vector<Track> out = f(windows);
  Track acc = Track::Zero(n, x.cols());
  Eigen::VectorXd wsum = Eigen::VectorXd::Zero(n);
  for (size_t k = 0; k < starts.size(); ++k) {
    for (int i = 0; i < T; ++i) {
      // Raised-cosine ramps over the parts a window shares with its neighbours, flat elsewhere.
      const int t = starts[k] + i;
      double w = 1.0;
      const int left_overlap = k > 0 ? starts[k - 1] + T - starts[k] : 0;
      const int right_overlap = k + 1 < starts.size() ? starts[k] + T - starts[k + 1] : 0;
      if (i < left_overlap) w = 0.5 - 0.5 * std::cos(M_PI * (i + 0.5) / left_overlap);
      if (T - 1 - i < right_overlap) w = std::min(w, 0.5 - 0.5 * std::cos(M_PI * (T - 1 - i + 0.5) / right_overlap));
      acc.row(t) += w * out[k].row(i);
      wsum[t] += w;
    }
  }
  for (int t = 0; t < n; ++t) acc.row(t) /= wsum[t];
  return acc;
}

Track denoise_windowed(const Track& x, int T, int overlap, const WindowFunction& f) {
  return denoise_windowed(x, T, overlap, BatchWindowFunction([&](const std::vector<Track>& ws) {
                            std::vector<Track> out;
                            for (const auto& w : ws) out.push_back(f(w));
                            return out;
                          }));
}

}  // namespace mdn
