#include "mdn/core/rotation.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace mdn;

namespace {
constexpr double kPi = 3.14159265358979323846;

Mat3 hand_rx(double a) {
  Mat3 m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Mat3 hand_ry(double a) {
  Mat3 m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Mat3 hand_rz(double a) {
  Mat3 m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}
Mat3 hand(Axis a, double t) { return a == Axis::X ? hand_rx(t) : a == Axis::Y ? hand_ry(t) : hand_rz(t); }
}  // namespace

TEST(Rotation, AxisMatricesMatchTextbookForms) {
  for (Axis a : {Axis::X, Axis::Y, Axis::Z}) EXPECT_TRUE(axis_rotation(a, 0.7).isApprox(hand(a, 0.7), 1e-14));
}

TEST(Rotation, EulerRoundTripsInAllSixOrders) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-3.0, 3.0), mid(-1.5, 1.5);
  for (const char* name : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    const EulerOrder o = parse_euler_order(name);
    for (int i = 0; i < 200; ++i) {
      const Vec3 e(u(rng), mid(rng), u(rng));
      const Mat3 expected = hand(o[0], e[0]) * hand(o[1], e[1]) * hand(o[2], e[2]);
      ASSERT_TRUE(euler_to_matrix(o, e).isApprox(expected, 1e-12)) << name;
      ASSERT_TRUE(euler_to_quat(o, e).toRotationMatrix().isApprox(expected, 1e-12)) << name;
      const Vec3 back = matrix_to_euler(o, expected);
      ASSERT_TRUE(euler_to_matrix(o, back).isApprox(expected, 1e-10)) << name;
      ASSERT_NEAR((back - e).norm(), 0.0, 1e-9) << name;
    }
  }
}

TEST(Rotation, EulerAtGimbalLockStillReproducesTheRotation) {
  for (const char* name : {"XYZ", "ZXY", "ZYX"}) {
    const EulerOrder o = parse_euler_order(name);
    const Vec3 e(0.4, kPi / 2, -0.3);
    const Mat3 m = euler_to_matrix(o, e);
    EXPECT_TRUE(euler_to_matrix(o, matrix_to_euler(o, m)).isApprox(m, 1e-9)) << name;
  }
}

TEST(Rotation, EulerNearReferencePicksTheUnwrappedEquivalent) {
  const EulerOrder o = parse_euler_order("ZXY");
  const Vec3 e(3.0, 0.2, -3.1);
  const Vec3 ref(3.05, 0.2, 3.15);  // near +pi, past it on the last axis
  const Vec3 got = quat_to_euler_near(o, euler_to_quat(o, e), ref);
  EXPECT_NEAR(got[0], 3.0, 1e-9);
  EXPECT_NEAR(got[2], -3.1 + 2 * kPi, 1e-9);
  // The other family (a + pi, pi - b, c + pi) is chosen when it is nearer.
  const Vec3 ref2(3.0 + kPi, kPi - 0.2, -3.1 + kPi);
  const Vec3 got2 = quat_to_euler_near(o, euler_to_quat(o, e), ref2);
  EXPECT_NEAR((got2 - ref2).norm(), 0.0, 1e-9);
}

TEST(Rotation, AxisAngleQuaternionRoundTrip) {
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 500; ++i) {
    Vec3 v(n(rng), n(rng), n(rng));
    if (v.norm() > 3.0) v *= 3.0 / v.norm();
    const Vec3 back = quat_to_axis_angle(axis_angle_to_quat(v));
    ASSERT_NEAR((back - v).norm(), 0.0, 1e-12);
  }
  // Small angles keep full precision.
  const Vec3 tiny(1e-9, -2e-9, 3e-10);
  EXPECT_NEAR((quat_to_axis_angle(axis_angle_to_quat(tiny)) - tiny).norm(), 0.0, 1e-20);
}

TEST(Rotation, AxisAngleStaysContinuousThroughPi) {
  // A rotation about Z sweeping from 170 to 190 degrees: the angle must keep growing past pi.
  const Vec3 z(0, 0, 1);
  Vec3 prev = quat_to_axis_angle(axis_angle_to_quat(z * (170 * kPi / 180)));
  for (int deg = 171; deg <= 190; ++deg) {
    const Quat q = axis_angle_to_quat(z * (deg * kPi / 180));
    const Vec3 v = axis_angle_near(q, prev);
    EXPECT_NEAR(v.z(), deg * kPi / 180, 1e-9) << deg;
    EXPECT_LT((v - prev).norm(), 0.02);
    prev = v;
  }
  // The plain conversion takes the opposite axis with angle 2 pi - a.
  const Vec3 plain = quat_to_axis_angle(axis_angle_to_quat(z * (190 * kPi / 180)));
  EXPECT_NEAR(plain.z(), -(170 * kPi / 180), 1e-9);
}

TEST(Rotation, SlerpHalfwayAndShortestPath) {
  const Quat a = axis_angle_to_quat(Vec3(0, 0, 0.2));
  const Quat b = axis_angle_to_quat(Vec3(0, 0, 1.0));
  EXPECT_NEAR(quat_to_axis_angle(slerp(a, b, 0.5)).z(), 0.6, 1e-12);
  Quat nb(-b.w(), -b.x(), -b.y(), -b.z());  // same rotation, other hemisphere
  EXPECT_NEAR(quat_to_axis_angle(slerp(a, nb, 0.5)).z(), 0.6, 1e-12);
}

TEST(Rotation, ParseEulerOrderRejectsBadInput) {
  EXPECT_THROW(parse_euler_order("XXY"), std::invalid_argument);
  EXPECT_THROW(parse_euler_order("XY"), std::invalid_argument);
  EXPECT_THROW(parse_euler_order("ABC"), std::invalid_argument);
  EXPECT_EQ(euler_order_name(parse_euler_order("zxy")), "ZXY");
}
