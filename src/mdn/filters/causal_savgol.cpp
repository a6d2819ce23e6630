#include "mdn/filters/causal_savgol.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mdn {

CausalSavgolState::CausalSavgolState(int channels, int window, int order, int lookahead)
    : channels_(channels), window_(window), order_(order), lookahead_(lookahead) {
  if (channels < 1) throw std::invalid_argument("savgol: at least one channel");
  if (window < 1 || order < 0 || order >= window) throw std::invalid_argument("savgol: window must be above order");
  if (lookahead < 0 || lookahead >= window) throw std::invalid_argument("savgol: lookahead must be in 0..window - 1");
  ring_.assign(static_cast<size_t>(window) * channels, 0.0);
  // A full window without gaps, the common case: the fit's value at t is a fixed weighted sum.
  Eigen::MatrixXd basis(window, order + 1);
  for (int i = 0; i < window; ++i) {
    const double u = static_cast<double>(i - (window - 1 - lookahead));
    double p = 1;
    for (int k = 0; k <= order; ++k, p *= u) basis(i, k) = p;
  }
  const Eigen::MatrixXd pinv = basis.completeOrthogonalDecomposition().pseudoInverse();
  weights_.resize(window);
  for (int i = 0; i < window; ++i) weights_[i] = pinv(0, i);
}

// The fit over the frames [max(0, last - window + 1), last] held in the ring, evaluated at t.
void CausalSavgolState::estimate(long t, long last, double* y) const {
  const long begin = std::max(0L, last - window_ + 1);
  const int m = static_cast<int>(last - begin + 1);
  Eigen::MatrixXd basis(m, order_ + 1);
  for (int i = 0; i < m; ++i) {
    const double u = static_cast<double>(begin + i - t);  // frames from t: the fit is evaluated at u = 0
    double p = 1;
    for (int k = 0; k <= order_; ++k, p *= u) basis(i, k) = p;
  }
  Eigen::VectorXd z(m);
  std::vector<int> seen;
  for (int c = 0; c < channels_; ++c) {
    if (m == window_ && t - begin == window_ - 1 - lookahead_) {
      double sum = 0;
      bool gap = false;
      for (int i = 0; i < m; ++i) {
        const double v = ring_[static_cast<size_t>((begin + i) % window_) * channels_ + c];
        gap |= std::isnan(v);
        sum += weights_[i] * v;
      }
      if (!gap) {
        y[c] = sum;
        continue;
      }
    }
    seen.clear();
    for (int i = 0; i < m; ++i) {
      z[i] = ring_[static_cast<size_t>((begin + i) % window_) * channels_ + c];
      if (!std::isnan(z[i])) seen.push_back(i);
    }
    if (seen.empty()) {
      y[c] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    const int degree = std::min<int>(order_, static_cast<int>(seen.size()) - 1);
    Eigen::MatrixXd A(seen.size(), degree + 1);
    Eigen::VectorXd b(seen.size());
    for (size_t r = 0; r < seen.size(); ++r) {
      A.row(r) = basis.row(seen[r]).head(degree + 1);
      b[r] = z[seen[r]];
    }
    y[c] = A.colPivHouseholderQr().solve(b)[0];
  }
}

bool CausalSavgolState::push(const double* x, double* y) {
  const long t = pushed_++;
  std::copy(x, x + channels_, ring_.begin() + static_cast<size_t>(t % window_) * channels_);
  if (t < lookahead_) return false;
  estimate(handed_++, t, y);
  return true;
}

bool CausalSavgolState::flush(double* y) {
  if (handed_ >= pushed_) return false;
  estimate(handed_++, pushed_ - 1, y);
  return true;
}

void CausalSavgolState::reset() { pushed_ = handed_ = 0; }

}  // namespace mdn
