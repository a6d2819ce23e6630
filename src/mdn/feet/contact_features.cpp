#include "mdn/feet/contact_features.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mdn {

double coordinate_jitter_mm(const Eigen::MatrixXd& x) {
  std::vector<double> d;
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    for (Eigen::Index f = 0; f + 3 < x.rows(); ++f) d.push_back(std::abs(x(f + 3, c) - 3 * x(f + 2, c) + 3 * x(f + 1, c) - x(f, c)));
  if (d.empty()) return 0;
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return d[d.size() / 2] / (0.6745 * std::sqrt(20.0));
}

namespace {

double interpolated_quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(at);
  const size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

std::vector<Eigen::MatrixXf> contact_features(const Eigen::MatrixXd& x, const std::vector<int>& point_leg, UpAxis up) {
  const int T = static_cast<int>(x.rows()), P = static_cast<int>(x.cols() / 3);
  if (x.cols() % 3 || static_cast<int>(point_leg.size()) != P) throw std::invalid_argument("contact_features: positions and legs do not match");
  std::vector<Eigen::MatrixXf> out(P, Eigen::MatrixXf::Zero(kContactFeatures, T));
  if (T == 0 || P == 0) return out;
  Eigen::MatrixXd h(T, P), vh(T, P), vu(T, P), sp(T, P);
  for (int k = 0; k < P; ++k)
    for (int f = 0; f < T; ++f) {
      h(f, k) = up.sign * x(f, 3 * k + up.axis);
      const int a = std::max(0, f - 1), b = std::min(T - 1, f + 1);
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      if (b > a) v = (x.block<1, 3>(b, 3 * k) - x.block<1, 3>(a, 3 * k)).transpose() / static_cast<double>(b - a);
      vu(f, k) = up.sign * v(up.axis);
      vh(f, k) = std::hypot(v(up.h0()), v(up.h1()));
      sp(f, k) = v.norm();
    }
  std::vector<double> floor(P);
  for (int k = 0; k < P; ++k) floor[k] = interpolated_quantile(std::vector<double>(h.col(k).data(), h.col(k).data() + T), 0.05);
  const double ground = *std::min_element(floor.begin(), floor.end());
  const double jitter = coordinate_jitter_mm(x);
  const bool one_leg = std::all_of(point_leg.begin(), point_leg.end(), [&](int l) { return l == point_leg[0]; });
  for (int f = 0; f < T; ++f) {
    double all_low = 1e300;
    for (int k = 0; k < P; ++k) all_low = std::min(all_low, h(f, k) - ground);
    for (int k = 0; k < P; ++k) {
      double own_low = 1e300, other_low = 1e300, own_slow = 1e300, other_slow = 1e300;
      for (int j = 0; j < P; ++j) {
        const bool own = point_leg[j] == point_leg[k];
        if (own || one_leg) own_low = std::min(own_low, h(f, j) - ground), own_slow = std::min(own_slow, sp(f, j));
        if (!own || one_leg) other_low = std::min(other_low, h(f, j) - ground), other_slow = std::min(other_slow, sp(f, j));
      }
      const double c[kContactFeatures] = {(h(f, k) - floor[k]) / 100, (h(f, k) - ground) / 100, vh(f, k) / 30, vu(f, k) / 30, jitter / 30,
                                          all_low / 100, own_low / 100, other_low / 100, own_slow / 30, other_slow / 30};
      for (int i = 0; i < kContactFeatures; ++i) out[k](i, f) = static_cast<float>(c[i]);
    }
  }
  return out;
}

}  // namespace mdn
