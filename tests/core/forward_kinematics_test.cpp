#include "mdn/core/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

using namespace mdn;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(ForwardKinematics, RestPoseIsTheSumOfOffsets) {
  const Skeleton sk = test::chain_skeleton();
  Motion m(sk, 30, 1);
  m.translation(0, 0) = Vec3(1, 2, 3);
  std::vector<Vec3> p(4), e(1);
  forward_kinematics(sk, m.rotations_of(0), m.translations_of(0), p.data(), e.data());
  EXPECT_TRUE(p[1].isApprox(Vec3(1, 12, 3)));
  EXPECT_TRUE(p[2].isApprox(Vec3(1, 22, 3)));
  EXPECT_TRUE(p[3].isApprox(Vec3(6, 22, 3)));
  EXPECT_TRUE(e[0].isApprox(Vec3(6, 22, 6)));
}

TEST(ForwardKinematics, HandWorkedBentChain) {
  // Joint a turns 90 degrees about Z: the chain above it, along +Y, now points along -X.
  // Joint b then turns 90 degrees about its local X: c's offset (5, 0, 0) is along b's X, so it
  // is unaffected by b's X turn but still rotated by a: +X becomes +Y.
  const Skeleton sk = test::chain_skeleton();
  Motion m(sk, 30, 1);
  m.rotation(0, 1) = axis_angle_to_quat(Vec3(0, 0, kPi / 2));
  m.rotation(0, 2) = axis_angle_to_quat(Vec3(kPi / 2, 0, 0));
  std::vector<Vec3> p(4), e(1);
  forward_kinematics(sk, m.rotations_of(0), m.translations_of(0), p.data(), e.data());
  EXPECT_NEAR((p[1] - Vec3(0, 10, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((p[2] - Vec3(-10, 10, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((p[3] - Vec3(-10, 15, 0)).norm(), 0, 1e-12);
  // End Site offset (0, 0, 3) in c's frame: Rz(90) Rx(90) (0,0,3): Rx(90) maps Z to -Y, Rz(90) maps -Y to +X.
  EXPECT_NEAR((e[0] - Vec3(-7, 15, 0)).norm(), 0, 1e-12);
}

TEST(ForwardKinematics, RootRotationTurnsTheWholeFigure) {
  const Skeleton sk = test::chain_skeleton();
  Motion m(sk, 30, 1);
  m.rotation(0, 0) = axis_angle_to_quat(Vec3(kPi, 0, 0));  // upside down
  const auto all = joint_positions(m);
  EXPECT_NEAR((all.row(3).transpose() - Vec3(5, -20, 0)).norm(), 0, 1e-9);
}
