#include "mdn/filters/savitzky_golay.hpp"

#include <Eigen/Dense>
#include <stdexcept>

namespace mdn {

namespace {

// Rows of the "hat" matrix H = V (V^T V)^-1 V^T for a polynomial fit of degree `order` at the
// sample positions 0..n-1 (centred for conditioning): fitted values = H * samples.
Eigen::MatrixXd fit_matrix(int n, int order) {
  Eigen::MatrixXd V(n, order + 1);
  const double c = 0.5 * (n - 1);
  for (int i = 0; i < n; ++i)
    for (int p = 0; p <= order; ++p) V(i, p) = std::pow((i - c) / std::max(1.0, c), p);
  const Eigen::MatrixXd pinv = V.completeOrthogonalDecomposition().pseudoInverse();
  return V * pinv;
}

}  // namespace

Track savitzky_golay(const Track& x, int window, int order) {
  if (window < 1 || window % 2 == 0) throw std::invalid_argument("Savitzky-Golay window must be odd and positive");
  if (order < 0 || order >= window) throw std::invalid_argument("Savitzky-Golay order must be below the window");
  const int n = static_cast<int>(x.rows());
  if (n == 0) return x;
  if (n < window) {
    const Eigen::MatrixXd H = fit_matrix(n, std::min(order, n - 1));
    return H * x;
  }
  const Eigen::MatrixXd H = fit_matrix(window, order);
  const int h = window / 2;
  Track out(n, x.cols());
  for (int t = h; t < n - h; ++t) out.row(t) = H.row(h) * x.middleRows(t - h, window);
  for (int t = 0; t < h; ++t) {
    out.row(t) = H.row(t) * x.topRows(window);
    out.row(n - 1 - t) = H.row(window - 1 - t) * x.bottomRows(window);
  }
  return out;
}

}  // namespace mdn
