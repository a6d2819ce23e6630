#include "mdn/filters/one_euro.hpp"

#include <cmath>
#include <limits>

namespace mdn {

namespace {
double smoothing_factor(double te, double cutoff) {
  const double tau = 1.0 / (2.0 * M_PI * cutoff);
  return 1.0 / (1.0 + tau / te);
}
}  // namespace

OneEuroState::OneEuroState(int channels, double fps, double min_cutoff, double beta, double d_cutoff)
    : te_(1.0 / fps), min_cutoff_(min_cutoff), beta_(beta), d_cutoff_(d_cutoff), ad_(smoothing_factor(te_, d_cutoff)),
      prev_(channels, 0.0), dprev_(channels, 0.0), elapsed_(channels, 0) {}

void OneEuroState::reset() {
  std::fill(prev_.begin(), prev_.end(), 0.0);
  std::fill(dprev_.begin(), dprev_.end(), 0.0);
  std::fill(elapsed_.begin(), elapsed_.end(), 0);
}

void OneEuroState::push(const double* x, double* y) {
  for (size_t c = 0; c < prev_.size(); ++c) {
    const double xc = x[c];
    if (std::isnan(xc)) {
      if (elapsed_[c] > 0) ++elapsed_[c];
      y[c] = elapsed_[c] > 0 ? prev_[c] : std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (elapsed_[c] == 0) {
      prev_[c] = xc;
      dprev_[c] = 0.0;
      elapsed_[c] = 1;
      y[c] = xc;
      continue;
    }
    const double te = elapsed_[c] == 1 ? te_ : te_ * elapsed_[c];
    const double ad = elapsed_[c] == 1 ? ad_ : smoothing_factor(te, d_cutoff_);
    const double dx = (xc - prev_[c]) / te;
    const double dhat = ad * dx + (1 - ad) * dprev_[c];
    const double a = smoothing_factor(te, min_cutoff_ + beta_ * std::abs(dhat));
    const double v = a * xc + (1 - a) * prev_[c];
    y[c] = v;
    prev_[c] = v;
    dprev_[c] = dhat;
    elapsed_[c] = 1;
  }
}

Track one_euro_filter(const Track& x, double fps, double min_cutoff, double beta, double d_cutoff) {
  const Eigen::Index F = x.rows(), C = x.cols();
  OneEuroState state(static_cast<int>(C), fps, min_cutoff, beta, d_cutoff);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = x, out(F, C);
  for (Eigen::Index t = 0; t < F; ++t) state.push(rows.data() + t * C, out.data() + t * C);
  return out;
}

}  // namespace mdn
