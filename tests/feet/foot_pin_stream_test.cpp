// --keep-contacts for streams (feet/foot_pin_stream.hpp): on the hand-made walker whose left foot
// is planted for a known span, a stream holds the foot of a noisy copy once it has eased onto its
// pin, the output of a frame never depends on input later than the lookahead, and MotionStream
// with keep_contacts hands out what keep_contacts_streaming computes from its unpinned output.
#include <gtest/gtest.h>

#include <cmath>

#include "mdn/denoise/motion_stream.hpp"
#include "mdn/denoise/registry.hpp"
#include "mdn/feet/foot_pin_stream.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/noise/noise_model.hpp"
#include "support/planted_walker.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

TEST(FootPinStream, HoldsThePlantedFootOfANoisyCopyOnceEasedOn) {
  const Motion clean = walk();
  const FootRig rig = find_foot_rig(clean.skeleton());
  const Motion noisy = noisy_motion(clean, {1, 2, 3, 4, 5, 6}, NoiseSpec{}, 7);  // sigma 0.1 on the legs
  // What a stream pins is a method's estimate, whose feet slide by centimetres during the plant:
  // here a copy with a third of the input's noise (within the pins' lock radius).
  NoiseSpec mild;
  mild.sigma = 0.03;
  const Motion estimate = noisy_motion(clean, {1, 2, 3, 4, 5, 6}, mild, 9);
  for (int lookahead : {0, 2}) {
    SCOPED_TRACE("lookahead " + std::to_string(lookahead));
    FootContacts decided;
    const Motion held = keep_contacts_streaming(estimate, noisy, rig, lookahead, &decided);
    const Eigen::MatrixXd before = foot_point_positions_mm(estimate, rig), after = foot_point_positions_mm(held, rig);
    // The foot's points (the ankle and its tip) each on its own decided run; they may start a frame
    // or two apart, and the foot is on its pins once both are (the ankle's weight also moves the
    // tip, whose foot aims at it).
    int from = kPlantBegin, to = kPlantEnd;
    for (int k : {0, 1}) {
      SCOPED_TRACE(rig.points[k].name);
      const auto runs = contact_runs(decided, k);
      ASSERT_FALSE(runs.empty());
      int a = -1, b = -1;  // the decided run that overlaps the plant
      for (const auto& [x, y] : runs)
        if (x < kPlantEnd && y > kPlantBegin) a = x, b = y;
      ASSERT_GE(a, 0);
      // Decided with `lookahead` frames of future, the run starts later than the offline detection's
      // (measured 5 and 3 frames late at lookahead 0 and 2) and ends a few frames late (5 and 3).
      EXPECT_GE(a, kPlantBegin - 3);
      EXPECT_LE(a, kPlantBegin + 10);
      EXPECT_GE(b, kPlantEnd - 3);
      EXPECT_LE(b, kPlantEnd + 6);
      from = std::max(from, a), to = std::min(to, b);
    }
    const int blend = 5;  // 0.15 s at 30 fps: fully on the pin blend + 1 frames into the contact
    from += blend + 1;
    ASSERT_GT(to - from, 10);
    for (int k : {0, 1}) {
      SCOPED_TRACE(rig.points[k].name);
      double spread_before = 0, spread_after = 0;
      for (int f = from; f < to; ++f) {
        spread_before = std::max(spread_before, (before.block<1, 3>(f, 3 * k) - before.block<1, 3>(from, 3 * k)).norm());
        spread_after = std::max(spread_after, (after.block<1, 3>(f, 3 * k) - after.block<1, 3>(from, 3 * k)).norm());
      }
      EXPECT_GT(spread_before, 10.0);
      EXPECT_LT(spread_after, 1.0);
    }
    for (int f = 0; f < kFrames; ++f)
      for (int j = 0; j < clean.num_joints(); ++j) {
        EXPECT_EQ(held.translation(f, j), estimate.translation(f, j));
        if (j == 0 || j > 6) {
          EXPECT_EQ(held.rotation(f, j).coeffs(), estimate.rotation(f, j).coeffs());
        }
      }
  }
}

TEST(FootPinStream, AFrameNeverReadsInputBeyondTheLookahead) {
  const Motion clean = walk();
  const FootRig rig = find_foot_rig(clean.skeleton());
  const Motion a = noisy_motion(clean, {1, 2, 3, 4, 5, 6}, NoiseSpec{}, 7);
  const Motion other = noisy_motion(clean, {1, 2, 3, 4, 5, 6}, NoiseSpec{}, 8);
  for (int lookahead : {0, 3}) {
    for (int cut : {40, 50, 80}) {  // b is a up to frame cut, then another noisy copy
      SCOPED_TRACE("lookahead " + std::to_string(lookahead) + ", cut " + std::to_string(cut));
      Motion b = a;
      for (int f = cut; f < kFrames; ++f)
        for (int j = 0; j < b.num_joints(); ++j) b.rotation(f, j) = other.rotation(f, j);
      // The estimate is the input itself: frames up to cut - 1 - lookahead saw the same input.
      const Motion pa = keep_contacts_streaming(a, a, rig, lookahead), pb = keep_contacts_streaming(b, b, rig, lookahead);
      for (int f = 0; f < cut - lookahead; ++f)
        for (int j = 0; j < a.num_joints(); ++j) ASSERT_EQ(pa.rotation(f, j).coeffs(), pb.rotation(f, j).coeffs()) << "frame " << f;
      bool differs = false;
      for (int f = cut; f < kFrames && !differs; ++f) differs = pa.rotation(f, 1).coeffs() != pb.rotation(f, 1).coeffs();
      EXPECT_TRUE(differs);
    }
  }
}

TEST(FootPinStream, MotionStreamPinsWhatTheStreamingRunPins) {
  const Motion clean = walk();
  const FootRig rig = find_foot_rig(clean.skeleton());
  const Motion noisy = noisy_motion(clean, {1, 2, 3, 4, 5, 6}, NoiseSpec{}, 7);
  const MethodRegistry reg = test::classical_registry();
  const auto method = reg.make("kalman:lookahead=2");
  auto run = [&](bool keep) {
    MotionStream s(*method, noisy.shared_skeleton(), noisy.fps());
    if (keep) s.keep_contacts();
    std::vector<Motion> ready;
    for (int f = 0; f < kFrames; ++f) s.push(noisy.slice(f, f + 1), ready);
    s.flush(ready);
    EXPECT_EQ(static_cast<int>(ready.size()), kFrames);
    Motion out = noisy;
    for (int f = 0; f < kFrames; ++f)
      for (int j = 0; j < out.num_joints(); ++j) out.rotation(f, j) = ready[f].rotation(0, j), out.translation(f, j) = ready[f].translation(0, j);
    return out;
  };
  const Motion plain = run(false), pinned = run(true);
  const Motion expected = keep_contacts_streaming(plain, noisy, rig, method->requirements().lookahead);
  double moved = 0;
  for (int f = 0; f < kFrames; ++f)
    for (int j = 0; j < noisy.num_joints(); ++j) {
      ASSERT_EQ(pinned.rotation(f, j).coeffs(), expected.rotation(f, j).coeffs()) << "frame " << f << " joint " << j;
      moved = std::max(moved, (pinned.rotation(f, j).coeffs() - plain.rotation(f, j).coeffs()).norm());
    }
  EXPECT_GT(moved, 1e-3);  // the pins did something
}

TEST(FootPinStream, ASkeletonWithoutLegsIsAnInputErrorNamingTheStream) {
  const std::vector<Channel> rot = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  Skeleton arm({{"Root", -1, Vec3(0, 0, 0), rot}, {"Upper", 0, Vec3(0, 0, 0), rot}, {"Lower", 1, Vec3(0, 10, 0), rot}},
               {EndSite{2, Vec3(0, 10, 0)}}, 10.0);
  Motion m(arm, 30, 4);
  const MethodRegistry reg = test::classical_registry();
  const auto method = reg.make("one-euro");
  MotionStream s(*method, m.shared_skeleton(), 30, {}, false, "arm.bvh");
  try {
    s.keep_contacts();  // refused at once: the skeleton is known before any frame
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("arm.bvh"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no legs"), std::string::npos) << e.what();
  }
}

TEST(FootPinStream, AFootDraggedBeyondTheLockRadiusIsLetGo) {
  // The input plants the left foot on [45, 75); the estimate carries the whole body away by
  // 15 mm a frame from frame 45 on, so a held foot falls behind by 15 mm more each frame.
  const Motion clean = walk();
  const FootRig rig = find_foot_rig(clean.skeleton());
  Motion estimate = clean;
  for (int f = kPlantBegin; f < kFrames; ++f) estimate.translation(f, 0) += Vec3(1.5 * (f - kPlantBegin), 0, 0);  // cm
  const Motion held = keep_contacts_streaming(estimate, clean, rig, 2);
  const Eigen::MatrixXd est = foot_point_positions_mm(estimate, rig), out = foot_point_positions_mm(held, rig);
  const auto gap = [&](int f) { return (out.block<1, 3>(f, 0) - est.block<1, 3>(f, 0)).norm(); };
  double most = 0;
  for (int f = kPlantBegin; f < kPlantEnd; ++f) most = std::max(most, gap(f));
  EXPECT_GT(most, 60.0);    // held while within the radius
  EXPECT_LT(most, 200.0);   // let go past 120 mm, eased off over 0.15 s
  EXPECT_LT(gap(kPlantEnd - 5), 1e-6);  // back on the estimate well before the contact's end
}
