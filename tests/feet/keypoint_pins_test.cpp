// Feet of 3D keypoints (feet/foot_rig.hpp's keypoint overloads, feet/keep_contacts.hpp): the
// hand-made walker's joints as keypoints of a layout with legs (in cm, as the walker is), whose
// left ankle is planted for a known span. The layout's legs and units are found by name, the
// plant is detected within one frame, and on a noisy copy the pins hold the ankle within 1 mm
// while every bone keeps the frame's length and no point off the legs moves. A stream of them
// (feet/foot_pin_stream.hpp) holds the ankle too once eased on, reads no input beyond its
// lookahead, carries missing input points and hands back the frames before its legs are seen.
// The feet plot of the keypoints is the walker's own (viz/foot_plot.hpp). 2D points and a layout
// without legs are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/feet/foot_pin_stream.hpp"
#include "mdn/feet/keep_contacts.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/noise/noise_model.hpp"
#include "mdn/viz/foot_plot.hpp"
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

void expect_same_bones_and_unpinned_points(const Keypoints& held, const Keypoints& est) {
  for (int f = 0; f < kFrames; ++f) {
    for (const auto& [a, b] : est.layout().bones())
      EXPECT_NEAR((at(held, f, a) - at(held, f, b)).norm(), (at(est, f, a) - at(est, f, b)).norm(), 1e-9) << "frame " << f;
    for (int p : {0, 1, 4, 7, 8}) EXPECT_EQ(at(held, f, p), at(est, f, p));  // pelvis, hips, spine, head
  }
}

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
  for (const char* name : {"h36m-17", "coco-17", "body_25", "smpl-24", "mediapipe-33"}) {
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
  expect_same_bones_and_unpinned_points(held, noisy);
}

TEST(KeypointFeet, AStreamHoldsTheAnkleOnceEasedOnAndReadsNoFurtherThanItsLookahead) {
  const Motion clean = walk();
  const Keypoints noisy = keypoints_of(noisy_motion(clean, {1, 2, 3, 4, 5, 6}, NoiseSpec{}, 7));
  NoiseSpec mild;  // the estimate a stream pins: a copy with a third of the input's noise
  mild.sigma = 0.03;
  const Keypoints estimate = keypoints_of(noisy_motion(clean, {1, 2, 3, 4, 5, 6}, mild, 9));
  const FootRig rig = find_foot_rig(noisy.layout());
  for (int lookahead : {0, 2}) {
    SCOPED_TRACE("lookahead " + std::to_string(lookahead));
    FootContacts decided;
    const Keypoints held = keep_contacts_streaming(estimate, noisy, rig, lookahead, &decided);
    int a = -1, b = -1;  // the decided run of the left ankle that overlaps the plant
    for (const auto& [x, y] : contact_runs(decided, 0))
      if (x < kPlantBegin + 20 && y > kPlantBegin) a = x, b = y;
    ASSERT_GE(a, 0);
    EXPECT_GE(a, kPlantBegin - 3);  // decided late, as for rotations (foot_pin_stream_test.cpp)
    EXPECT_LE(a, kPlantBegin + 10);
    EXPECT_GE(b, kPlantEnd - 3);
    EXPECT_LE(b, kPlantEnd + 6);
    const int from = std::max(a, kPlantBegin) + 6, to = std::min(b, kPlantEnd);  // fully on after the 5-frame blend
    ASSERT_GT(to - from, 10);
    double before = 0, after = 0;
    for (int f = from; f < to; ++f) {
      before = std::max(before, 10 * (at(estimate, f, 3) - at(estimate, from, 3)).norm());
      after = std::max(after, 10 * (at(held, f, 3) - at(held, from, 3)).norm());
    }
    EXPECT_GT(before, 10.0);
    EXPECT_LT(after, 1.0);
    expect_same_bones_and_unpinned_points(held, estimate);
    // The same input up to frame cut, another noisy copy after it: frames before cut - lookahead are the same.
    const Keypoints other = keypoints_of(noisy_motion(clean, {1, 2, 3, 4, 5, 6}, NoiseSpec{}, 8));
    const int cut = 60;
    Keypoints mixed = noisy;
    std::copy(other.point(cut, 0), other.point(kFrames - 1, 0) + 3 * other.num_points(), mixed.point(cut, 0));
    const Keypoints held_mixed = keep_contacts_streaming(estimate, mixed, rig, lookahead);
    for (int f = 0; f < cut - lookahead; ++f)
      for (int p = 0; p < noisy.num_points(); ++p) ASSERT_EQ(at(held_mixed, f, p), at(held, f, p)) << "frame " << f;
  }
}

TEST(KeypointFeet, AStreamCarriesMissingInputPointsAndWaitsForWholeLegs) {
  const Motion clean = walk();
  const Keypoints input = keypoints_of(clean);
  const FootRig rig = find_foot_rig(input.layout());
  Keypoints gappy = input;
  const double nan = std::nan("");
  for (int f = 0; f < 10; ++f) std::fill(gappy.point(f, 4), gappy.point(f, 4) + 3, nan);  // no right hip on the first 10 frames
  for (int f = kPlantBegin + 12; f < kPlantBegin + 15; ++f) std::fill(gappy.point(f, 3), gappy.point(f, 3) + 3, nan);  // the planted ankle missed
  NoiseSpec mild;
  mild.sigma = 0.03;
  const Keypoints estimate = keypoints_of(noisy_motion(clean, {1, 2, 3, 4, 5, 6}, mild, 9));
  FootContacts decided;
  const Keypoints held = keep_contacts_streaming(estimate, gappy, rig, 2, &decided);
  for (int f = 0; f < 10; ++f)
    for (int p = 0; p < input.num_points(); ++p) EXPECT_EQ(at(held, f, p), at(estimate, f, p)) << "frame " << f;  // handed back
  const auto runs = contact_runs(decided, 0);
  int a = -1, b = -1;  // the run that holds the frames the ankle is missed
  for (const auto& [x, y] : runs)
    if (x <= kPlantBegin + 12 && y >= kPlantBegin + 15) a = x, b = y;
  ASSERT_GE(a, 0) << "the plant does not go on through the missed frames";
  for (int f = a + 6; f < b; ++f) EXPECT_LT(10 * (at(held, f, 3) - at(held, a + 6, 3)).norm(), 1.0) << "frame " << f;
  for (int f = 0; f < kFrames; ++f)
    for (int p = 0; p < input.num_points(); ++p) EXPECT_TRUE(at(held, f, p).allFinite()) << "frame " << f << " point " << p;
}

TEST(KeypointFeet, TheFeetPlotOfTheKeypointsIsTheWalkersOwn) {
  // The walker's keypoints are its joints' and foot tips' positions: the keypoint figure (heights
  // and speeds of the ankles and toes, in mm) is the rotation figure of the same walk, and the
  // plant is shaded where it is.
  const Motion m = walk();
  const Keypoints k = keypoints_of(m);
  const Figure from_rotations = foot_figure(std::vector<Motion>{m}, {"walk.bvh"}, find_foot_rig(m.skeleton()));
  const Figure from_points = foot_figure(std::vector<Keypoints>{k}, {"walk.npy"}, find_foot_rig(k.layout()));
  ASSERT_EQ(from_points.panels.size(), 8u);
  ASSERT_EQ(from_rotations.panels.size(), 8u);
  EXPECT_EQ(from_points.panels[0].title, "left_ankle height");
  EXPECT_EQ(from_points.panels[3].title, "left_big_toe speed");
  for (size_t p = 0; p < 8; ++p) {
    SCOPED_TRACE(from_points.panels[p].title);
    const auto &a = from_points.panels[p].series.at(0).y, &b = from_rotations.panels[p].series.at(0).y;
    ASSERT_EQ(a.size(), b.size());
    for (size_t f = 0; f < a.size(); ++f) ASSERT_NEAR(a[f], b[f], 1e-6) << "frame " << f;
    EXPECT_EQ(from_points.panels[p].shaded, from_rotations.panels[p].shaded);
  }
  const auto& shaded = from_points.panels[0].shaded;  // the left ankle's contacts
  ASSERT_EQ(shaded.size(), 1u);
  EXPECT_NEAR(shaded[0].first * 30, kPlantBegin, 1.0 + 1e-9);
  EXPECT_NEAR(shaded[0].second * 30, kPlantEnd, 1.0 + 1e-9);
  std::vector<std::string> names;
  for (int p = 0; p < 11; ++p) names.push_back("p" + std::to_string(p));
  Keypoints other(std::make_shared<const KeypointLayout>("other", names, 3), 30, kFrames);
  EXPECT_THROW(foot_figure(std::vector<Keypoints>{k, other}, {"walk.npy", "other.npy"}, find_foot_rig(k.layout())), InputError);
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
