// The clip types (core/clip.hpp, motion.hpp, keypoints.hpp, keypoint_layout.hpp): their
// validation rules one by one, the row-major storage they promise, and the checked frame rate.
#include <gtest/gtest.h>

#include <cmath>

#include "mdn/core/clip.hpp"
#include "support/test_support.hpp"

using namespace mdn;

TEST(KeypointLayout, EveryRuleIsChecked) {
  using P = std::vector<std::pair<int, int>>;
  const std::vector<std::string> n = {"a", "b", "c"};
  EXPECT_NO_THROW(KeypointLayout("x", n, 2));
  EXPECT_NO_THROW(KeypointLayout("x", n, 3, P{{0, 1}, {1, 2}}));
  EXPECT_THROW(KeypointLayout("", n, 2), std::invalid_argument);                     // 1. a name
  EXPECT_THROW(KeypointLayout("x", {}, 2), std::invalid_argument);                   // 2. points
  EXPECT_THROW(KeypointLayout("x", n, 4), std::invalid_argument);                    // 3. 2D or 3D
  EXPECT_THROW(KeypointLayout("x", {"a", ""}, 2), std::invalid_argument);            // 4. named points
  EXPECT_THROW(KeypointLayout("x", {"a", "a"}, 2), std::invalid_argument);           // 5. unique names
  EXPECT_THROW(KeypointLayout("x", n, 2, P{{0, 3}}), std::invalid_argument);         // 6. bones inside
  EXPECT_THROW(KeypointLayout("x", n, 2, P{{1, 1}}), std::invalid_argument);         // 7. no self bone
  EXPECT_THROW(KeypointLayout("x", n, 2, P{{0, 1}, {1, 0}}), std::invalid_argument);  // 8. no bone twice
  const KeypointLayout l("x", n, 2);
  EXPECT_EQ(l.find("c"), 2);
  EXPECT_EQ(l.find("d"), -1);
}

TEST(Keypoints, StorageIsFrameMajorRowMajorAndSlicesKeepIt) {
  auto layout = std::make_shared<const KeypointLayout>("x", std::vector<std::string>{"a", "b"}, 3);
  Keypoints k(layout, 25, 4, true);
  for (int f = 0; f < 4; ++f)
    for (int p = 0; p < 2; ++p)
      for (int d = 0; d < 3; ++d) k.point(f, p)[d] = 100 * f + 10 * p + d;
  for (int i = 0; i < 4 * 2 * 3; ++i) EXPECT_EQ(k.data()[i], 100 * (i / 6) + 10 * ((i / 3) % 2) + i % 3);
  k.set_confidence(2, 1, 0.25);
  EXPECT_EQ(k.confidence_data()[2 * 2 + 1], 0.25);
  const Keypoints s = k.slice(1, 3);
  EXPECT_EQ(s.num_frames(), 2);
  EXPECT_EQ(s.point(1, 1)[2], 212);
  EXPECT_EQ(s.confidence(1, 1), 0.25);
  EXPECT_EQ(s.shared_layout(), layout);
  k.point(3, 0)[1] = std::nan("");
  EXPECT_TRUE(k.missing(3, 0));
  EXPECT_FALSE(k.missing(3, 1));
  Keypoints plain(layout, 25, 1);
  EXPECT_EQ(plain.confidence(0, 0), 1.0);  // no confidence: every point counts fully
  EXPECT_THROW(plain.set_confidence(0, 0, 0.5), std::out_of_range);
}

TEST(Clip, HoldsEitherKindAndRefusesTheOthersAccessor) {
  const Clip r(Motion(test::chain_skeleton(), 120, 3));
  EXPECT_EQ(r.kind(), ClipKind::Rotations);
  EXPECT_EQ(r.description().items(), 4);
  EXPECT_EQ(r.description().summary(), "rotations on a 4-joint skeleton at 120 fps");
  EXPECT_THROW(r.keypoints(), std::logic_error);
  auto layout = std::make_shared<const KeypointLayout>("coco-17-ish", std::vector<std::string>{"nose", "eye"}, 2);
  const Clip k(Keypoints(layout, 30, 5, true));
  EXPECT_EQ(k.kind(), ClipKind::Keypoints);
  EXPECT_EQ(k.num_frames(), 5);
  EXPECT_EQ(k.description().summary(), "2D keypoints in coco-17-ish (2 points, with confidence) at 30 fps");
  EXPECT_THROW(k.motion(), std::logic_error);
  EXPECT_EQ(k.slice(1, 4).num_frames(), 3);
}

TEST(Motion, TheFrameRateIsCheckedEverywhereAndTheSkeletonIsShared) {
  EXPECT_THROW(Motion(test::chain_skeleton(), 0, 3), std::invalid_argument);
  EXPECT_THROW(Motion(test::chain_skeleton(), std::nan(""), 3), std::invalid_argument);
  EXPECT_THROW(Motion(test::chain_skeleton(), INFINITY, 3), std::invalid_argument);
  Motion m(test::chain_skeleton(), 30, 8);
  EXPECT_THROW(m.set_fps(-30), std::invalid_argument);
  EXPECT_EQ(m.fps(), 30);
  EXPECT_THROW(resample(m, 0), std::invalid_argument);
  // Slices, decimations and resamples share the one immutable skeleton: no copy can drift.
  EXPECT_EQ(m.slice(2, 5).shared_skeleton(), m.shared_skeleton());
  EXPECT_EQ(resample(m, 15).shared_skeleton(), m.shared_skeleton());
  EXPECT_EQ(resample(m, 24).shared_skeleton(), m.shared_skeleton());
  EXPECT_EQ(m.description().skeleton, m.shared_skeleton());
  const Motion empty;
  EXPECT_EQ(empty.num_joints(), 0);
  EXPECT_EQ(empty.num_frames(), 0);
}
