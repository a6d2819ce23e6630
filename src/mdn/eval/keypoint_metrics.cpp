#include "mdn/eval/keypoint_metrics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace mdn {

namespace {

bool usable(const Keypoints& c, const Keypoints& e, int f, int k) {
  if (c.missing(f, k)) return false;
  const double* p = e.point(f, k);
  return std::all_of(p, p + e.dims(), [](double v) { return std::isfinite(v); });
}

Eigen::VectorXd vec(const Keypoints& x, int f, int k) { return Eigen::Map<const Eigen::VectorXd>(x.point(f, k), x.dims()); }

double bone_std(const Keypoints& x, const std::vector<std::pair<int, int>>& bones) {
  if (bones.empty()) return 0;
  double total = 0;
  int counted = 0;
  for (const auto& [a, b] : bones) {
    std::vector<double> len;
    for (int f = 0; f < x.num_frames(); ++f)
      if (!x.missing(f, a) && !x.missing(f, b)) len.push_back((vec(x, f, a) - vec(x, f, b)).norm());
    if (len.size() < 2) continue;
    double mean = 0, var = 0;
    for (double l : len) mean += l / len.size();
    for (double l : len) var += (l - mean) * (l - mean) / len.size();
    total += std::sqrt(var);
    ++counted;
  }
  return counted ? total / counted : 0;
}

}  // namespace

double keypoint_unit(const Keypoints& clean) {
  if (clean.dims() != 3) return 1.0;
  std::vector<double> len;
  for (const auto& [a, b] : clean.layout().bones())
    for (int f = 0; f < clean.num_frames(); f += std::max(1, clean.num_frames() / 50))
      if (!clean.missing(f, a) && !clean.missing(f, b)) len.push_back((vec(clean, f, a) - vec(clean, f, b)).norm());
  if (len.empty()) return 1.0;
  std::nth_element(len.begin(), len.begin() + static_cast<long>(len.size() / 2), len.end());
  return len[len.size() / 2] < 2 ? 1000.0 : 1.0;
}

double masked_mpjpe(const Keypoints& c, const Keypoints& e, const std::vector<std::uint8_t>& mask, double unit, long* count) {
  double s = 0;
  long n = 0;
  for (int f = 0; f < c.num_frames(); ++f)
    for (int k = 0; k < c.num_points(); ++k)
      if (mask[static_cast<size_t>(f) * c.num_points() + k] && usable(c, e, f, k)) s += (vec(e, f, k) - vec(c, f, k)).norm(), ++n;
  if (count) *count = n;
  return n ? unit * s / n : 0;
}

KeypointMetrics measure_keypoints(const Keypoints& c, const Keypoints& e, double unit) {
  if (c.num_frames() != e.num_frames() || c.num_points() != e.num_points() || c.dims() != e.dims())
    throw std::invalid_argument("measure_keypoints: the tracks differ in frames, points or dimension");
  KeypointMetrics m;
  const int T = c.num_frames(), P = c.num_points(), D = c.dims();
  double pa = 0;
  long acc_n = 0;
  m.per_frame_mpjpe.assign(T, NAN);
  m.per_frame_accel.assign(T, NAN);
  for (int f = 0; f < T; ++f) {
    std::vector<int> seen;
    for (int k = 0; k < P; ++k)
      if (usable(c, e, f, k)) seen.push_back(k);
    if (seen.empty()) continue;
    Eigen::MatrixXd X(D, seen.size()), Y(D, seen.size());
    for (size_t i = 0; i < seen.size(); ++i) X.col(i) = vec(e, f, seen[i]), Y.col(i) = vec(c, f, seen[i]);
    const double frame_sum = (X - Y).colwise().norm().sum();
    m.mpjpe += frame_sum;
    m.per_frame_mpjpe[f] = unit * frame_sum / seen.size();
    m.points += static_cast<long>(seen.size());
    if (seen.size() >= static_cast<size_t>(D)) {
      const Eigen::MatrixXd S = Eigen::umeyama(X, Y, true);
      const Eigen::VectorXd shift = S.topRightCorner(D, 1);
      const Eigen::MatrixXd Xa = (S.topLeftCorner(D, D) * X).colwise() + shift;
      pa += (Xa - Y).colwise().norm().sum();
    } else {
      pa += (X - Y).colwise().norm().sum();
    }
  }
  for (int f = 1; f + 1 < T; ++f) {
    double frame_sum = 0;
    int frame_n = 0;
    for (int k = 0; k < P; ++k)
      if (usable(c, e, f - 1, k) && usable(c, e, f, k) && usable(c, e, f + 1, k)) {
        frame_sum += ((vec(e, f + 1, k) - 2 * vec(e, f, k) + vec(e, f - 1, k)) - (vec(c, f + 1, k) - 2 * vec(c, f, k) + vec(c, f - 1, k))).norm();
        ++frame_n;
      }
    m.accel += frame_sum;
    acc_n += frame_n;
    if (frame_n) m.per_frame_accel[f] = unit * frame_sum / frame_n;
  }
  m.mpjpe = m.points ? unit * m.mpjpe / m.points : 0;
  m.pa_mpjpe = m.points ? unit * pa / m.points : 0;
  m.accel = acc_n ? unit * m.accel / acc_n : 0;
  m.bone_std = unit * bone_std(e, c.layout().bones());
  m.clean_bone_std = unit * bone_std(c, c.layout().bones());
  return m;
}

}  // namespace mdn
