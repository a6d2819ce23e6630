#include "mdn/filters/one_euro.hpp"

#include <cmath>

namespace mdn {

namespace {
double smoothing_factor(double te, double cutoff) {
  const double tau = 1.0 / (2.0 * M_PI * cutoff);
  return 1.0 / (1.0 + tau / te);
}
}  // namespace

Track one_euro_filter(const Track& x, double fps, double min_cutoff, double beta, double d_cutoff) {
  Track out = x;
  if (x.rows() == 0) return out;
  const double te = 1.0 / fps;
  const double ad = smoothing_factor(te, d_cutoff);
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    double prev = x(0, c), dprev = 0.0;
    for (Eigen::Index t = 1; t < x.rows(); ++t) {
      const double dx = (x(t, c) - prev) / te;
      const double dhat = ad * dx + (1 - ad) * dprev;
      const double a = smoothing_factor(te, min_cutoff + beta * std::abs(dhat));
      const double v = a * x(t, c) + (1 - a) * prev;
      out(t, c) = v;
      prev = v;
      dprev = dhat;
    }
  }
  return out;
}

}  // namespace mdn
