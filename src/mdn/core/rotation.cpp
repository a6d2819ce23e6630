#include "mdn/core/rotation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace mdn {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

double wrap_near(double angle, double reference) {
  return angle + kTwoPi * std::round((reference - angle) / kTwoPi);
}
}  // namespace

EulerOrder parse_euler_order(const std::string& text) {
  if (text.size() != 3) throw std::invalid_argument("Euler order must be three axes, got '" + text + "'");
  EulerOrder order{};
  bool seen[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    char c = static_cast<char>(std::toupper(static_cast<unsigned char>(text[i])));
    if (c < 'X' || c > 'Z') throw std::invalid_argument("Euler order axis must be X, Y or Z, got '" + text + "'");
    int a = c - 'X';
    if (seen[a]) throw std::invalid_argument("Euler order repeats an axis: '" + text + "'");
    seen[a] = true;
    order[i] = static_cast<Axis>(a);
  }
  return order;
}

std::string euler_order_name(const EulerOrder& order) {
  std::string s;
  for (Axis a : order) s += static_cast<char>('X' + static_cast<int>(a));
  return s;
}

Mat3 axis_rotation(Axis axis, double angle) {
  return Eigen::AngleAxisd(angle, Vec3::Unit(static_cast<int>(axis))).toRotationMatrix();
}

Quat axis_quat(Axis axis, double angle) {
  Quat q(Eigen::AngleAxisd(angle, Vec3::Unit(static_cast<int>(axis))));
  return q;
}

Quat euler_to_quat(const EulerOrder& order, const Vec3& angles) {
  Quat q = axis_quat(order[0], angles[0]) * axis_quat(order[1], angles[1]) * axis_quat(order[2], angles[2]);
  q.normalize();
  return q;
}

Mat3 euler_to_matrix(const EulerOrder& order, const Vec3& angles) {
  return axis_rotation(order[0], angles[0]) * axis_rotation(order[1], angles[1]) *
         axis_rotation(order[2], angles[2]);
}

Vec3 matrix_to_euler(const EulerOrder& order, const Mat3& m) {
  const int i = static_cast<int>(order[0]), j = static_cast<int>(order[1]), k = static_cast<int>(order[2]);
  // Parity: +1 when (i, j, k) is a cyclic permutation of (X, Y, Z).
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const double sb = std::clamp(s * m(i, k), -1.0, 1.0);
  Vec3 out;
  out[1] = std::asin(sb);
  const double cb = std::sqrt(std::max(0.0, 1.0 - sb * sb));
  if (cb > 1e-9) {
    out[0] = std::atan2(-s * m(j, k), m(k, k));
    out[2] = std::atan2(-s * m(i, j), m(i, i));
  } else {  // gimbal lock: put the whole first/last freedom on the first axis
    out[2] = 0.0;
    out[0] = std::atan2(s * m(k, j), m(j, j));
  }
  return out;
}

Vec3 quat_to_euler_near(const EulerOrder& order, const Quat& q, const Vec3& reference) {
  const Vec3 a = matrix_to_euler(order, q.normalized().toRotationMatrix());
  // The second family: (a0 + pi, pi - a1, a2 + pi) denotes the same rotation.
  const Vec3 b(a[0] + kPi, kPi - a[1], a[2] + kPi);
  Vec3 best;
  double best_d = 1e300;
  for (const Vec3& cand : {a, b}) {
    Vec3 c(wrap_near(cand[0], reference[0]), wrap_near(cand[1], reference[1]), wrap_near(cand[2], reference[2]));
    const double d = (c - reference).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

Quat axis_angle_to_quat(const Vec3& v) {
  const double angle = v.norm();
  if (angle < 1e-12) {
    Quat q(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z());
    return q.normalized();
  }
  return Quat(Eigen::AngleAxisd(angle, v / angle));
}

Vec3 quat_to_axis_angle(const Quat& qin) {
  Quat q = qin.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 xyz = q.vec();
  const double s = xyz.norm();
  if (s < 1e-12) return 2.0 * xyz;  // first order near identity
  const double angle = 2.0 * std::atan2(s, q.w());
  return xyz * (angle / s);
}

Vec3 axis_angle_near(const Quat& q, const Vec3& reference) {
  const Vec3 v = quat_to_axis_angle(q);
  const double a = v.norm();
  if (a < 1e-12) {
    // Identity: the equivalents are 2 pi k along any axis; take the reference's own axis.
    const double r = reference.norm();
    if (r < kPi) return v;
    const Vec3 u = reference / r;
    return u * (kTwoPi * std::round(r / kTwoPi)) + v;
  }
  const Vec3 u = v / a;
  // Minimise |u (a + 2 pi k) - p|: the scalar a + 2 pi k nearest u . p.
  const double k = std::round((u.dot(reference) - a) / kTwoPi);
  return u * (a + kTwoPi * k);
}

Quat slerp(const Quat& a, const Quat& b, double t) {
  return a.slerp(t, same_hemisphere(b, a)).normalized();
}

Quat same_hemisphere(const Quat& q, const Quat& reference) {
  if (q.dot(reference) < 0) return Quat(-q.w(), -q.x(), -q.y(), -q.z());
  return q;
}

double rotation_angle_between(const Quat& a, const Quat& b) {
  const double d = std::min(1.0, std::abs(a.normalized().dot(b.normalized())));
  return 2.0 * std::acos(d);
}

}  // namespace mdn
