// --keep-contacts on a held foot whose hip jitters along the leg: a bent knee follows the jitter
// so that the ankle stays on its pin, while a nearly straight knee, where a fraction of a
// millimetre of reach takes degrees of knee angle, is smoothed instead of snapping every frame
// (feet/keep_contacts.hpp: a held frame's knee angle is weighted by how far it moves the ankle).
// The exact IK's knee angles, against which the result is compared, are the closed form of the
// hand-made walker's legs (450 + 450 mm, the ankle straight below the hip).
#include <gtest/gtest.h>

#include <cmath>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/feet/keep_contacts.hpp"
#include "support/planted_walker.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

constexpr int kStill = 40;
constexpr double kBone = 450;  // mm

struct Jitter {
  double ankle_spread_mm = 0;  // the held ankle's largest distance from its first-interior-frame position
  double knee_steps = 0;       // the result's knee: mean |angle change| per frame, interior frames
  double exact_steps = 0;      // the same for the exact IK (the ankle on its pin on every frame)
};

// The left leg bent by `bend` (radians from straight), the root going up and down by
// `jitter_mm` on alternate frames, the left ankle held on every frame.
Jitter hold_through_jitter(double bend, double jitter_mm) {
  Motion est(walker(), 30, kStill);
  for (int f = 0; f < kStill; ++f) {
    est.translation(f, 0) = Vec3(0, 95 + (f % 2 ? 0.1 : -0.1) * jitter_mm, 0);  // cm
    est.rotation(f, 1) = axis_angle_to_quat(Vec3(-bend / 2, 0, 0));
    est.rotation(f, 2) = axis_angle_to_quat(Vec3(bend, 0, 0));
  }
  const FootRig rig = find_foot_rig(est.skeleton());
  FootContacts c;
  c.frames = kStill;
  c.floor_mm.assign(rig.points.size(), 0);
  c.on.assign(rig.points.size(), std::vector<std::uint8_t>(kStill, 0));
  for (size_t k = 0; k < rig.points.size(); ++k)
    if (rig.points[k].name == "LeftFoot") c.on[k].assign(kStill, 1);
  const Motion held = keep_contacts(est, rig, c);
  // The pin is the ankle's mean position: straight below the hip's mean, at the leg's reach.
  const double reach = 2 * kBone * std::cos(bend / 2);
  Jitter j;
  std::vector<double> knee, exact;
  Vec3 first = Vec3::Zero();
  for (int f = 2; f + 2 < kStill; ++f) {
    std::vector<Vec3> wp(held.num_joints());
    forward_kinematics(held.skeleton(), held.rotations_of(f), held.translations_of(f), wp.data());
    const Vec3 hip = 10 * wp[1], k = 10 * wp[2], ankle = 10 * wp[3];
    if (f == 2) first = ankle;
    j.ankle_spread_mm = std::max(j.ankle_spread_mm, (ankle - first).norm());
    knee.push_back(std::acos(std::clamp((hip - k).normalized().dot((ankle - k).normalized()), -1.0, 1.0)));
    const double d = reach + (f % 2 ? 1 : -1) * jitter_mm;  // the hip up: the pin further
    exact.push_back(2 * std::asin(std::min(1.0, d / (2 * kBone))));
  }
  for (size_t i = 1; i < knee.size(); ++i) {
    j.knee_steps += std::abs(knee[i] - knee[i - 1]) / (knee.size() - 1);
    j.exact_steps += std::abs(exact[i] - exact[i - 1]) / (knee.size() - 1);
  }
  return j;
}

}  // namespace

TEST(KeepContacts, ANearlyStraightKneeIsSmoothedWhereABentOneHoldsItsFoot) {
  // Bent by 0.6 rad: the ankle moves 133 mm per radian of knee; the knee follows the exact IK.
  const Jitter bent = hold_through_jitter(0.6, 2.0);
  EXPECT_GT(bent.exact_steps, 0.02);
  EXPECT_NEAR(bent.knee_steps, bent.exact_steps, 0.05 * bent.exact_steps);
  EXPECT_LT(bent.ankle_spread_mm, 0.1);
  // 0.06 rad from straight: 13.5 mm per radian, and 0.3 mm of jitter asks for 0.05 rad a frame.
  const Jitter straight = hold_through_jitter(0.06, 0.3);
  EXPECT_GT(straight.exact_steps, 0.03);
  EXPECT_LT(straight.knee_steps, 0.7 * straight.exact_steps);
  EXPECT_LT(straight.ankle_spread_mm, 0.5);
}
