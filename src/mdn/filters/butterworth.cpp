#include "mdn/filters/butterworth.hpp"

#include <limits>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace mdn {

namespace {

using cd = std::complex<double>;

std::vector<double> poly_from_roots(const std::vector<cd>& roots) {
  std::vector<cd> p{1.0};
  for (const cd& r : roots) {
    std::vector<cd> q(p.size() + 1, 0.0);
    for (size_t i = 0; i < p.size(); ++i) {
      q[i] += p[i];
      q[i + 1] -= r * p[i];
    }
    p = q;
  }
  std::vector<double> out(p.size());
  for (size_t i = 0; i < p.size(); ++i) out[i] = p[i].real();
  return out;
}

// One direction of lfilter with initial state zi (transposed direct form II).
std::vector<double> lfilter(const IirCoefficients& c, const std::vector<double>& x, std::vector<double> z) {
  const size_t n = c.a.size();
  std::vector<double> y(x.size());
  for (size_t t = 0; t < x.size(); ++t) {
    const double yt = c.b[0] * x[t] + (n > 1 ? z[0] : 0.0);
    for (size_t i = 1; i < n; ++i) z[i - 1] = (i < n - 1 ? z[i] : 0.0) + c.b[i] * x[t] - c.a[i] * yt;
    y[t] = yt;
  }
  return y;
}

}  // namespace

// scipy.signal.lfilter_zi: the state of a filter that has seen a unit step forever.
std::vector<double> iir_steady_state(const IirCoefficients& c) {
  const int n = static_cast<int>(c.a.size()) - 1;
  if (n <= 0) return {};
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(n, n);
  // companion(a).T
  for (int i = 0; i < n; ++i) M(i, 0) += c.a[i + 1];
  for (int i = 0; i + 1 < n; ++i) M(i, i + 1) -= 1.0;
  Eigen::VectorXd B(n);
  for (int i = 0; i < n; ++i) B[i] = c.b[i + 1] - c.a[i + 1] * c.b[0];
  const Eigen::VectorXd zi = M.fullPivLu().solve(B);
  return std::vector<double>(zi.data(), zi.data() + n);
}

IirStreamState::IirStreamState(int channels, IirCoefficients c) : c_(std::move(c)), zi_(iir_steady_state(c_)) {
  if (channels < 1) throw std::invalid_argument("butterworth: at least one channel");
  z_.assign(channels, std::vector<double>(zi_.size()));
  last_.assign(channels, std::numeric_limits<double>::quiet_NaN());
}

bool IirStreamState::push(const double* x, double* y) {
  const size_t n = c_.a.size();
  for (int ch = 0; ch < channels(); ++ch) {
    double v = x[ch];
    if (std::isnan(v)) v = last_[ch];  // missing: the last value seen again
    if (std::isnan(v)) {
      y[ch] = v;
      continue;
    }
    std::vector<double>& z = z_[ch];
    if (std::isnan(last_[ch]))  // the first value: the state of a filter that has seen it forever
      for (size_t i = 0; i < z.size(); ++i) z[i] = zi_[i] * v;
    last_[ch] = v;
    const double yt = c_.b[0] * v + (n > 1 ? z[0] : 0.0);
    for (size_t i = 1; i < n; ++i) z[i - 1] = (i < n - 1 ? z[i] : 0.0) + c_.b[i] * v - c_.a[i] * yt;
    y[ch] = yt;
  }
  return true;
}

void IirStreamState::reset() { last_.assign(channels(), std::numeric_limits<double>::quiet_NaN()); }

IirCoefficients butterworth_lowpass(int order, double cutoff_hz, double fps) {
  if (order < 1 || order > 12) throw std::invalid_argument("Butterworth order must be in 1..12");
  if (!(cutoff_hz > 0) || cutoff_hz >= fps / 2) throw std::invalid_argument("Butterworth cutoff must be in (0, fps/2)");
  const double fs2 = 2.0 * fps;
  const double warped = fs2 * std::tan(M_PI * cutoff_hz / fps);  // analogue cutoff, rad/s
  std::vector<cd> zp, pp;
  for (int k = 0; k < order; ++k) {
    const cd p = warped * std::exp(cd(0, M_PI * (2.0 * k + order + 1) / (2.0 * order)));
    pp.push_back((fs2 + p) / (fs2 - p));
    zp.push_back(-1.0);
  }
  IirCoefficients c;
  c.b = poly_from_roots(zp);
  c.a = poly_from_roots(pp);
  double sb = 0, sa = 0;
  for (double v : c.b) sb += v;
  for (double v : c.a) sa += v;
  for (double& v : c.b) v *= sa / sb;  // unit gain at DC
  return c;
}

double iir_magnitude(const IirCoefficients& c, double hz, double fps) {
  const cd z = std::exp(cd(0, -2.0 * M_PI * hz / fps));
  cd num = 0, den = 0, zk = 1;
  for (size_t i = 0; i < std::max(c.b.size(), c.a.size()); ++i) {
    if (i < c.b.size()) num += c.b[i] * zk;
    if (i < c.a.size()) den += c.a[i] * zk;
    zk *= z;
  }
  return std::abs(num / den);
}

Track butterworth_filtfilt(const Track& x, double cutoff_hz, double fps, int order) {
  const IirCoefficients c = butterworth_lowpass(order, cutoff_hz, fps);
  const int n = static_cast<int>(x.rows());
  if (n == 0) return x;
  const int pad = std::min(n - 1, 3 * static_cast<int>(c.a.size()));
  const std::vector<double> zi = iir_steady_state(c);
  Track out(n, x.cols());
  std::vector<double> ext(n + 2 * pad), z(zi.size());
  for (Eigen::Index ch = 0; ch < x.cols(); ++ch) {
    for (int i = 0; i < pad; ++i) {
      ext[i] = 2 * x(0, ch) - x(pad - i, ch);
      ext[n + pad + i] = 2 * x(n - 1, ch) - x(n - 2 - i, ch);
    }
    for (int i = 0; i < n; ++i) ext[pad + i] = x(i, ch);
    for (size_t i = 0; i < zi.size(); ++i) z[i] = zi[i] * ext[0];
    std::vector<double> y = lfilter(c, ext, z);
    std::reverse(y.begin(), y.end());
    for (size_t i = 0; i < zi.size(); ++i) z[i] = zi[i] * y[0];
    y = lfilter(c, y, z);
    std::reverse(y.begin(), y.end());
    for (int i = 0; i < n; ++i) out(i, ch) = y[pad + i];
  }
  return out;
}

}  // namespace mdn
