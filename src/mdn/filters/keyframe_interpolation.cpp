#include "mdn/filters/keyframe_interpolation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mdn {

InterpolationKind parse_interpolation_kind(const std::string& n) {
  if (n == "nearest") return InterpolationKind::Nearest;
  if (n == "linear") return InterpolationKind::Linear;
  if (n == "quadratic") return InterpolationKind::Quadratic;
  if (n == "cubic") return InterpolationKind::Cubic;
  throw std::invalid_argument("unknown interpolation '" + n + "' (nearest, linear, quadratic, cubic)");
}

std::string interpolation_kind_name(InterpolationKind k) {
  switch (k) {
    case InterpolationKind::Nearest: return "nearest";
    case InterpolationKind::Linear: return "linear";
    case InterpolationKind::Quadratic: return "quadratic";
    default: return "cubic";
  }
}

namespace {

// B-spline basis functions of degree k on knots t, at x (Cox-de Boor), for every index.
void bspline_basis(const std::vector<double>& t, int k, double x, std::vector<double>& out) {
  const int n = static_cast<int>(t.size()) - k - 1;
  // Locate the span, treating the right end as closed.
  int span = k;
  while (span < n - 1 && x >= t[span + 1]) ++span;
  std::vector<double> N(k + 1, 0.0), left(k + 1), right(k + 1);
  N[0] = 1.0;
  for (int d = 1; d <= k; ++d) {
    left[d] = x - t[span + 1 - d];
    right[d] = t[span + d] - x;
    double saved = 0.0;
    for (int r = 0; r < d; ++r) {
      const double denom = right[r + 1] + left[d - r];
      const double temp = denom != 0 ? N[r] / denom : 0.0;
      N[r] = saved + right[r + 1] * temp;
      saved = left[d - r] * temp;
    }
    N[d] = saved;
  }
  out.assign(n, 0.0);
  for (int i = 0; i <= k; ++i) out[span - k + i] = N[i];
}

std::vector<double> scipy_knots(const std::vector<double>& x, int k) {
  std::vector<double> t;
  const int n = static_cast<int>(x.size());
  t.insert(t.end(), k + 1, x.front());
  if (k % 2 == 1) {
    const int m = (k - 1) / 2;
    for (int i = m + 1; i < n - m - 1; ++i) t.push_back(x[i]);
  } else {
    // Midpoints, omitting the first and last (scipy's "a la not-a-knot" for even degree).
    for (int i = 1; i + 2 < n; ++i) t.push_back(0.5 * (x[i] + x[i + 1]));
  }
  t.insert(t.end(), k + 1, x.back());
  return t;
}

}  // namespace

Track interpolate(const std::vector<double>& kt, const Track& kv, const std::vector<double>& times, InterpolationKind kind) {
  const int n = static_cast<int>(kt.size());
  if (n == 0) throw std::invalid_argument("interpolation needs at least one key");
  Track out(times.size(), kv.cols());
  if (n == 1) {
    for (size_t i = 0; i < times.size(); ++i) out.row(i) = kv.row(0);
    return out;
  }
  int degree = kind == InterpolationKind::Quadratic ? 2 : kind == InterpolationKind::Cubic ? 3 : 1;
  if (kind != InterpolationKind::Nearest && degree >= n) degree = n - 1;
  if (kind == InterpolationKind::Nearest) {
    for (size_t i = 0; i < times.size(); ++i) {
      int best = 0;
      for (int j = 1; j < n; ++j)  // ties go to the earlier key, as interp1d's nearest rounds half down
        if (std::abs(kt[j] - times[i]) < std::abs(kt[best] - times[i])) best = j;
      out.row(i) = kv.row(best);
    }
    return out;
  }
  if (degree == 1) {
    for (size_t i = 0; i < times.size(); ++i) {
      const double x = std::clamp(times[i], kt.front(), kt.back());
      int j = 0;
      while (j < n - 2 && x > kt[j + 1]) ++j;
      const double w = (x - kt[j]) / (kt[j + 1] - kt[j]);
      out.row(i) = (1 - w) * kv.row(j) + w * kv.row(j + 1);
    }
    return out;
  }
  const std::vector<double> t = scipy_knots(kt, degree);
  Eigen::MatrixXd A(n, n);
  std::vector<double> basis;
  for (int i = 0; i < n; ++i) {
    bspline_basis(t, degree, kt[i], basis);
    for (int j = 0; j < n; ++j) A(i, j) = basis[j];
  }
  const Eigen::MatrixXd coef = A.fullPivLu().solve(kv);
  for (size_t i = 0; i < times.size(); ++i) {
    bspline_basis(t, degree, std::clamp(times[i], kt.front(), kt.back()), basis);
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(kv.cols());
    for (int j = 0; j < n; ++j)
      if (basis[j] != 0) row += basis[j] * coef.row(j);
    out.row(i) = row;
  }
  return out;
}

std::vector<int> keyframe_indices(int frames, int step) {
  std::vector<int> k;
  for (int f = 0; f < frames; f += std::max(1, step)) k.push_back(f);
  if (frames > 0 && k.back() != frames - 1) k.push_back(frames - 1);
  return k;
}

Track keyframe_interpolate(const Track& x, int step, InterpolationKind kind) {
  const int n = static_cast<int>(x.rows());
  if (n == 0) return x;
  const auto keys = keyframe_indices(n, step);
  std::vector<double> kt(keys.begin(), keys.end()), times(n);
  Track kv(keys.size(), x.cols());
  for (size_t i = 0; i < keys.size(); ++i) kv.row(i) = x.row(keys[i]);
  for (int i = 0; i < n; ++i) times[i] = i;
  return interpolate(kt, kv, times, kind);
}

}  // namespace mdn
