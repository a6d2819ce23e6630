#include "mdn/data/dataset.hpp"

#include <gtest/gtest.h>

#include <map>

#include "mdn/core/motion_analysis.hpp"
#include "mdn/data/mirror.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/io/reference_pose.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

TEST(Dataset, ProtocolSplitAndPreparation) {
  MDN_REQUIRE_DATA(data);
  const auto refs = scan_clips(data + "/cmu");
  ASSERT_EQ(refs.size(), 118u);
  int train = 0, val = 0, test = 0;
  for (const auto& r : refs) {
    if (r.split == Split::Train) {
      ++train;
      EXPECT_TRUE(r.subject == "01" || r.subject == "05" || r.subject == "06" || r.subject == "13" || r.subject == "14") << r.path;
    }
    if (r.split == Split::Validation) {
      ++val;
      EXPECT_EQ(r.subject, "07");
    }
    if (r.split == Split::Test) {
      ++test;
      EXPECT_TRUE(r.subject == "02" || r.subject == "08");
    }
  }
  EXPECT_EQ(train, 85);
  EXPECT_EQ(val, 12);
  EXPECT_EQ(test, 21);
  // 02_01: 344 frames with the T-pose; the T-pose and the converter's blend into the take are raw
  // frames 0-8 (io/reference_pose.hpp); PROTOCOL.md's grid of every 4th frame from raw frame 1,
  // from the take on: frames 9, 13, ..., 341: 84.
  const Motion raw = read_bvh(data + "/cmu/02/02_01.bvh");
  EXPECT_EQ(frames_before_take(raw), 9);
  const Motion m = prepare_motion(raw, DatasetOptions{});
  EXPECT_EQ(m.num_frames(), 84);
  EXPECT_NEAR(m.fps(), 30.0, 1e-9);
  for (int j = 0; j < m.num_joints(); ++j) {
    EXPECT_EQ(m.rotation(0, j).coeffs(), raw.rotation(9, j).coeffs());
    EXPECT_EQ(m.rotation(2, j).coeffs(), raw.rotation(17, j).coeffs());
  }
  // The blend is no motion: every joint turns by up to 0.4 rad per frame at 120 fps there, a few
  // hundredths of a radian in the take.
  auto fastest_turn = [&](int f) {
    double most = 0;
    for (int j = 1; j < raw.num_joints(); ++j) most = std::max(most, rotation_angle_between(raw.rotation(f, j), raw.rotation(f + 1, j)));
    return most;
  };
  EXPECT_GT(fastest_turn(1), 0.3);
  EXPECT_LT(fastest_turn(9), 0.05);
  EXPECT_EQ(frames_before_take(read_bvh(data + "/bandai/dataset-1_walk_normal_001.bvh")), 0);
}

TEST(Dataset, TheSixteenMovingJointsOfTheTrainingSplit) {
  MDN_REQUIRE_DATA(data);
  std::vector<ClipRef> train;
  for (const auto& r : scan_clips(data + "/cmu"))
    if (r.split == Split::Train) train.push_back(r);
  train.resize(6);
  const auto clips = load_clips(train, DatasetOptions{});
  const auto joints = select_moving_joints(clips);
  const std::vector<std::string> expect = {"abdomen", "chest", "neck", "head", "rShldr", "rForeArm", "rHand", "lShldr",
                                           "lForeArm", "lHand", "rThigh", "rShin", "rFoot", "lThigh", "lShin", "lFoot"};
  EXPECT_EQ(joint_names(clips[0].motion.skeleton(), joints), expect);
  const Mirror mir = find_mirror(clips[0].motion.skeleton(), joints);
  EXPECT_TRUE(mir.valid) << mir.reason;
  EXPECT_EQ(mir.axis, 0);
  EXPECT_EQ(mir.partner[4], 7);  // rShldr <-> lShldr
  EXPECT_EQ(mir.partner[0], 0);  // abdomen is its own mirror
}

TEST(Dataset, WindowsAndUnknownSubjects) {
  const auto w = sliding_windows({10, 3, 7}, 5, 2);
  ASSERT_EQ(w.size(), 5u);  // clip 0: 0,2,4,(6>5 no) -> 3; clip 2: 0,2 -> 2
  EXPECT_EQ(w[3].clip, 2);
  const auto d1 = draw_windows({100, 50}, 60, 20, 7), d2 = draw_windows({100, 50}, 60, 20, 7);
  ASSERT_EQ(d1.size(), 20u);
  for (size_t i = 0; i < d1.size(); ++i) {
    EXPECT_EQ(d1[i].clip, 0);
    EXPECT_LE(d1[i].start, 40);
    EXPECT_EQ(d1[i].start, d2[i].start);
  }
  const std::string d = temp_dir("subjects");
  EXPECT_THROW(scan_clips(d), InputError);
  for (const char* n : {"alice_1.bvh", "bob_1.bvh", "carol_1.bvh"}) write_text(d + "/" + n, "x");
  const auto refs = scan_clips(d);
  ASSERT_EQ(refs.size(), 3u);
  EXPECT_EQ(refs[0].split, Split::Train);
  EXPECT_EQ(refs[1].split, Split::Validation);
  EXPECT_EQ(refs[2].split, Split::Test);
}

// PROTOCOL.md's second dataset: split by style (33 / 22 / 119 clips, 5,692 / 3,755 / 22,467
// frames), 20 body joints, the pelvis orientation carried by Hips below a static joint_Root.
TEST(Dataset, BandaiSplitsByStyleAndItsRootIsHips) {
  MDN_REQUIRE_DATA(data);
  const auto refs = scan_clips(data + "/bandai");
  ASSERT_EQ(refs.size(), 174u);
  std::map<Split, int> clips;
  for (const auto& r : refs) {
    ++clips[r.split];
    EXPECT_EQ(r.subject, bandai_style(r.path));
    if (r.split == Split::Test) {
      EXPECT_TRUE(r.subject == "angry" || r.subject == "old" || r.subject == "proud") << r.path;
    }
    if (r.split == Split::Validation) {
      EXPECT_TRUE(r.subject == "happy" || r.subject == "tired") << r.path;
    }
  }
  EXPECT_EQ(clips[Split::Test], 33);
  EXPECT_EQ(clips[Split::Validation], 22);
  EXPECT_EQ(clips[Split::Train], 119);
  std::vector<ClipRef> test_refs;
  for (const auto& r : refs)
    if (r.split == Split::Test) test_refs.push_back(r);
  const auto test = load_clips(test_refs, DatasetOptions{});
  long frames = 0;
  for (const auto& c : test) frames += c.motion.num_frames();
  EXPECT_EQ(frames, 5692);
  const Motion& m = test.front().motion;
  EXPECT_EQ(m.skeleton().joint(motion_root(m)).name, "Hips");
  const auto joints = select_moving_joints(test);
  EXPECT_EQ(joints.size(), 20u);
  for (int j : joints) EXPECT_NE(m.skeleton().joint(j).name, "Hips");
  EXPECT_EQ(bandai_style("dataset-1_walk-back_not-confident_001.bvh"), "not-confident");
  EXPECT_EQ(bandai_style("02_01.bvh"), "");
  // A CMU clip's root is its own root.
  EXPECT_EQ(motion_root(read_bvh(data + "/cmu/02/02_01.bvh")), 0);
}
