// Feet of 3D keypoints (feet/foot_rig.hpp's keypoint overloads, feet/keep_contacts.hpp): the
// hand-made walker's joints as keypoints of a layout with legs (in cm, as the walker is), whose
// left ankle is planted for a known span. The layout's legs and units are found by name, the
// plant is detected within one frame, and on a noisy copy the pins hold the ankle within 1 mm
// while every bone keeps the frame's length and no point off the legs moves. 2D points and a
// layout without legs are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/feet/keep_contacts.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/noise/noise_model.hpp"
#include "support/planted_walker.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

// The walker's nine joints and two foot tips, named as pose estimators name them.
std::shared_ptr<const KeypointLayout> walker_layout(int dims = 3) {
  return std::make_shared<const KeypointLayout>(
      "walker-11",
      std::vector<std::string>{"pelvis", "left_hip", "left_knee", "left_ankle", "right_hip", "right_knee", "right_ankle", "spine", "head",
                               "left_big_toe", "right_big_toe"},
      dims, std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {0, 4}, {4, 5}, {5, 6}, {0, 7}, {7, 8}, {3, 9}, {6, 10}});
}

Keypoints keypoints_of(const Motion& m) {
  Keypoints k(walker_layout(), m.fps(), m.num_frames());
  std::vector<Vec3> joints(m.num_joints()), sites(m.skeleton().end_sites().size());
  for (int f = 0; f < m.num_frames(); ++f) {
    forward_kinematics(m.skeleton(), m.rotations_of(f), m.translations_of(f), joints.data(), sites.data());
    for (int j = 0; j < 9; ++j) std::copy(joints[j].data(), joints[j].data() + 3, k.point(f, j));
    std::copy(sites[0].data(), sites[0].data() + 3, k.point(f, 9));
    std::copy(sites[1].data(), sites[1].data() + 3, k.point(f, 10));
  }
  return k;
}

Vec3 at(const Keypoints& k, int f, int p) { return Vec3(k.point(f, p)[0], k.point(f, p)[1], k.point(f, p)[2]); }

}  // namespace

TEST(KeypointFeet, FindsTheLegsTheUnitAndThePlant) {
  const Keypoints k = keypoints_of(walk());
  const FootRig rig = find_foot_rig(k.layout());
  ASSERT_EQ(rig.legs.size(), 2u);
  EXPECT_EQ(rig.legs[0].hip, 1);
  EXPECT_EQ(rig.legs[0].knee, 2);
  EXPECT_EQ(rig.legs[0].ankle, 3);
  EXPECT_EQ(rig.legs[0].toe, 9);
  ASSERT_EQ(rig.points.size(), 4u);
  EXPECT_EQ(rig.points[1].name, "left_big_toe");
  EXPECT_EQ(find_up_axis(k, rig).axis, 1);
  EXPECT_EQ(keypoint_unit_mm(k, rig), 10.0);  // legs of 90 units: centimetres
  const FootContacts c = detect_contacts(k, rig, 10.0);
  const auto runs = contact_runs(c, 0);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_LE(std::abs(runs[0].first - kPlantBegin), 1);
  EXPECT_LE(std::abs(runs[0].second - kPlantEnd), 1);
  for (const std::string& name : {"h36m-17", "coco-17", "body_25", "smpl-24", "mediapipe-33"}) {
    SCOPED_TRACE(name);
    const FootRig r = find_foot_rig(*named_layout(name, 3));
    EXPECT_EQ(r.legs.size(), 2u);
  }
  EXPECT_EQ(find_foot_rig(*named_layout("body_25", 3)).points[1].name, "RBigToe");
  EXPECT_EQ(find_foot_rig(*named_layout("mediapipe-33", 3)).points[1].name, "left_heel");
}

TEST(KeypointFeet, KeepContactsHoldsTheNoisyAnkleAndKeepsEveryBone) {
  const Motion clean = walk();
  const Keypoints noisy = keypoints_of(noisy_motion(clean, {1, 2, 3, 4, 5, 6}, NoiseSpec{}, 7));  // sigma 0.1 on the legs
  const FootRig rig = find_foot_rig(noisy.layout());
  const FootContacts c = detect_contacts(noisy, rig, 10.0);
  const auto runs = contact_runs(c, 0);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_LE(std::abs(runs[0].first - kPlantBegin), 3);
  EXPECT_LE(std::abs(runs[0].second - kPlantEnd), 3);
  KeepContactsReport report;
  const Keypoints held = keep_contacts(noisy, rig, c, 10.0, 0.15, &report);
  EXPECT_GT(report.frames_pinned, 0);
  EXPECT_LT(report.skate_after_mm, 0.1 * report.skate_before_mm);
  double before = 0, after = 0;
  const int ref = kPlantBegin + 15;
  for (int f = std::max(kPlantBegin, runs[0].first); f < std::min(kPlantEnd, runs[0].second); ++f) {
    before = std::max(before, 10 * (at(noisy, f, 3) - at(noisy, ref, 3)).norm());
    after = std::max(after, 10 * (at(held, f, 3) - at(held, ref, 3)).norm());
  }
  EXPECT_GT(before, 20.0);  // the noise moves the ankle by centimetres
  EXPECT_LT(after, 1.0);    // held within a millimetre
  for (int f = 0; f < kFrames; ++f) {
    for (const auto& [a, b] : noisy.layout().bones())
      EXPECT_NEAR((at(held, f, a) - at(held, f, b)).norm(), (at(noisy, f, a) - at(noisy, f, b)).norm(), 1e-9) << "frame " << f;
    for (int p : {0, 1, 4, 7, 8}) EXPECT_EQ(at(held, f, p), at(noisy, f, p));  // pelvis, hips, spine, head
  }
}

TEST(KeypointFeet, TwoDimensionalPointsAndLayoutsWithoutLegsAreRefused) {
  try {
    keypoint_legs_to_pin(*walker_layout(2), "track.npy");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("track.npy: --keep-contacts needs 3D keypoints"), std::string::npos) << e.what();
  }
  const KeypointLayout custom("custom", {"p0", "p1", "p2"}, 3);
  try {
    keypoint_legs_to_pin(custom, "track.npy");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no legs"), std::string::npos) << e.what();
  }
}
