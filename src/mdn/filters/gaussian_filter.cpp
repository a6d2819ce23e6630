#include "mdn/filters/gaussian_filter.hpp"

#include <cmath>
#include <vector>

namespace mdn {

int reflect_index(int i, int n) {
  if (n == 1) return 0;
  const int period = 2 * n;
  i %= period;
  if (i < 0) i += period;
  return i < n ? i : period - 1 - i;
}

Track gaussian_filter(const Track& x, double sigma, double truncate) {
  if (sigma <= 0 || x.rows() == 0) return x;
  const int R = static_cast<int>(truncate * sigma + 0.5);
  std::vector<double> k(2 * R + 1);
  double sum = 0;
  for (int i = -R; i <= R; ++i) sum += k[i + R] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& w : k) w /= sum;
  const int n = static_cast<int>(x.rows());
  Track out = Track::Zero(n, x.cols());
  for (int t = 0; t < n; ++t)
    for (int i = -R; i <= R; ++i) out.row(t) += k[i + R] * x.row(reflect_index(t + i, n));
  return out;
}

}  // namespace mdn
