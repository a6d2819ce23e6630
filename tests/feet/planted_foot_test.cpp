// A hand-made walker whose left foot is planted for a known span: contact detection finds the
// span, the foot metrics read it, and --keep-contacts holds the foot on a noisy copy.
#include <gtest/gtest.h>

#include <cmath>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/feet/contact_features.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/feet/foot_metrics.hpp"
#include "mdn/feet/keep_contacts.hpp"
#include "mdn/noise/noise_model.hpp"
#include "support/planted_walker.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

TEST(FootRig, FindsLegsByNameAndTheUpAxis) {
  const Motion m = walk();
  const FootRig rig = find_foot_rig(m.skeleton());
  ASSERT_EQ(rig.legs.size(), 2u);
  EXPECT_EQ(rig.legs[0].hip, 1);
  EXPECT_EQ(rig.legs[0].knee, 2);
  EXPECT_EQ(rig.legs[0].ankle, 3);
  EXPECT_EQ(rig.legs[0].toe, -1);
  EXPECT_EQ(rig.legs[0].tip, 0);
  ASSERT_EQ(rig.points.size(), 4u);  // ankle and tip of each leg
  EXPECT_EQ(rig.points[1].name, "LeftFoot tip");
  const UpAxis up = find_up_axis(m, rig);
  EXPECT_EQ(up.axis, 1);
  EXPECT_EQ(up.sign, 1.0);
}

TEST(FootContacts, FindTheKnownPlantWithinOneFrame) {
  const Motion m = walk();
  const FootRig rig = find_foot_rig(m.skeleton());
  const FootContacts c = detect_contacts(m, rig);
  for (int k : {0, 1}) {  // the left ankle and its tip
    SCOPED_TRACE(rig.points[k].name);
    const auto runs = contact_runs(c, k);
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_LE(std::abs(runs[0].first - kPlantBegin), 1);
    EXPECT_LE(std::abs(runs[0].second - kPlantEnd), 1);
  }
  for (int k : {2, 3}) {  // the right foot never moves
    const auto runs = contact_runs(c, k);
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0], std::make_pair(0, kFrames));
  }
}

// A running foot stands still for a quarter of a second between swings at 4.5 m/s; smoothing
// a clean clip as much as a noisy one blurred the swings' speed into the stance and lost it.
TEST(FootContacts, FindAShortRunningStanceWithinOneFrame) {
  const Motion m = walk(45, 53);
  const FootRig rig = find_foot_rig(m.skeleton());
  const FootContacts c = detect_contacts(m, rig);
  for (int k : {0, 1}) {
    SCOPED_TRACE(rig.points[k].name);
    const auto runs = contact_runs(c, k);
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_LE(std::abs(runs[0].first - 45), 1);
    EXPECT_LE(std::abs(runs[0].second - 53), 1);
  }
}

// A detector that says "in contact" everywhere (its logit is 5 on every frame) shows which clips
// it decides: not a clean one, but a clean one whose points all drift by 4 cm at 2 Hz (the white
// noise of a drift is that of a clean clip; no foot of it ever stands).
TEST(FootContacts, ADriftingClipIsReadByTheDetector) {
  const Motion m = walk();
  const FootRig rig = find_foot_rig(m.skeleton());
  std::vector<int> legs;
  for (const FootPoint& p : rig.points) legs.push_back(p.leg);
  ContactNetwork five;
  five.hidden = 1;
  five.kernel = 1;
  five.in_w = Eigen::MatrixXf::Zero(1, kContactFeatures);
  five.in_b = Eigen::VectorXf::Zero(1);
  five.out_w = Eigen::RowVectorXf::Zero(1);
  five.out_b = 5;
  ContactNet always;
  always.channels = kContactFeatures;
  always.members = {five};
  ContactOptions o;
  o.net = &always;
  const Eigen::MatrixXd clean = foot_point_positions_mm(m, rig);
  const FootContacts c = detect_contacts(clean, m.fps(), find_up_axis(m, rig), o, legs);
  const auto runs = contact_runs(c, 0);  // the thresholds' plant
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_LE(std::abs(runs[0].first - kPlantBegin), 1);
  EXPECT_LE(std::abs(runs[0].second - kPlantEnd), 1);
  Eigen::MatrixXd drifting = clean;
  for (int f = 0; f < drifting.rows(); ++f)
    for (int col = 0; col < drifting.cols(); ++col) drifting(f, col) += 40 * std::sin(2 * kPi * (2.0 * f / m.fps() + col / 3.0));
  const FootContacts d = detect_contacts(drifting, m.fps(), find_up_axis(m, rig), o, legs);
  for (int k = 0; k < d.points(); ++k) EXPECT_EQ(contact_runs(d, k), (std::vector<std::pair<int, int>>{{0, kFrames}})) << rig.points[k].name;
  always.threshold = 6;  // the file's threshold decides
  const FootContacts none = detect_contacts(drifting, m.fps(), find_up_axis(m, rig), o, legs);
  for (int k = 0; k < none.points(); ++k) EXPECT_TRUE(contact_runs(none, k).empty()) << rig.points[k].name;
}

TEST(KeepContacts, HoldsThePlantedFootOfANoisyCopyWithinOneMillimetre) {
  const Motion clean = walk();
  const FootRig rig = find_foot_rig(clean.skeleton());
  const Motion noisy = noisy_motion(clean, {1, 2, 3, 4, 5, 6}, NoiseSpec{}, 7);  // sigma 0.1 on the legs
  const FootContacts c = detect_contacts(noisy, rig);
  const auto runs = contact_runs(c, 0);
  ASSERT_EQ(runs.size(), 1u);  // on the noisy copy, within the dilation of a noisy clip's edges
  EXPECT_LE(std::abs(runs[0].first - kPlantBegin), 3);
  EXPECT_LE(std::abs(runs[0].second - kPlantEnd), 3);
  const Motion held = keep_contacts(noisy, rig, c);
  const Eigen::MatrixXd before = foot_point_positions_mm(noisy, rig), after = foot_point_positions_mm(held, rig);
  for (int k : {0, 1}) {
    SCOPED_TRACE(rig.points[k].name);
    double spread_before = 0, spread_after = 0;
    for (int f = std::max(kPlantBegin, runs[0].first); f < std::min(kPlantEnd, runs[0].second); ++f) {
      spread_before = std::max(spread_before, (before.block<1, 3>(f, 3 * k) - before.block<1, 3>(kPlantBegin + 15, 3 * k)).norm());
      spread_after = std::max(spread_after, (after.block<1, 3>(f, 3 * k) - after.block<1, 3>(kPlantBegin + 15, 3 * k)).norm());
    }
    EXPECT_GT(spread_before, 20.0);  // the noise moves the foot by centimetres
    EXPECT_LT(spread_after, 1.0);    // held within a millimetre
  }
  // Only the legs' hip, knee and ankle rotations change; bone lengths are the skeleton's.
  for (int f = 0; f < kFrames; ++f)
    for (int j = 0; j < clean.num_joints(); ++j) {
      EXPECT_EQ(held.translation(f, j), noisy.translation(f, j));
      if (j == 0 || j > 6) {
        EXPECT_EQ(held.rotation(f, j).coeffs(), noisy.rotation(f, j).coeffs());
      }
    }
}
