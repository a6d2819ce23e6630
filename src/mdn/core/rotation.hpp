// Rotations: axis-angle, quaternion, matrix and Tait-Bryan Euler angles in any of the six orders.
// Public header (include/mdn/mdn.hpp).
//
// Contract. Angles are radians. Quaternions are Eigen's (w, x, y, z), unit norm. Matrices rotate
// column vectors (v' = R v). An Euler order lists three distinct axes as they are written in a BVH
// CHANNELS line; the rotation they denote is R = R(a0, t0) * R(a1, t1) * R(a2, t2).
// Axis-angle vectors have angle = |v|; `axis_angle_near` picks, among the equivalent vectors
// u * (a + 2 pi k), the one nearest a reference, which keeps a track continuous through pi.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

namespace mdn {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

enum class Axis : int { X = 0, Y = 1, Z = 2 };
using EulerOrder = std::array<Axis, 3>;

/// "XYZ", "ZXY", ... -> order; throws std::invalid_argument for anything else.
EulerOrder parse_euler_order(const std::string& text);
std::string euler_order_name(const EulerOrder& order);

Mat3 axis_rotation(Axis axis, double angle);
Quat axis_quat(Axis axis, double angle);

Quat euler_to_quat(const EulerOrder& order, const Vec3& angles);
Mat3 euler_to_matrix(const EulerOrder& order, const Vec3& angles);
/// One decomposition, angles in (-pi, pi], middle angle in [-pi/2, pi/2].
Vec3 matrix_to_euler(const EulerOrder& order, const Mat3& m);
/// The decomposition (of the two families, each angle shifted by 2 pi k) nearest `reference`.
Vec3 quat_to_euler_near(const EulerOrder& order, const Quat& q, const Vec3& reference);

Quat axis_angle_to_quat(const Vec3& v);
/// Angle in [0, pi].
Vec3 quat_to_axis_angle(const Quat& q);
/// Among the axis-angle vectors of q, the one nearest `reference` (continuity through pi).
Vec3 axis_angle_near(const Quat& q, const Vec3& reference);

Quat slerp(const Quat& a, const Quat& b, double t);
/// q or -q, whichever has non-negative dot product with `reference`.
Quat same_hemisphere(const Quat& q, const Quat& reference);
/// Geodesic angle between two rotations, radians in [0, pi].
double rotation_angle_between(const Quat& a, const Quat& b);

}  // namespace mdn
