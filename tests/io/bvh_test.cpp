#include "mdn/io/bvh.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "mdn/core/motion_analysis.hpp"
#include "mdn/io/reference_pose.hpp"
#include "mdn/io/input_error.hpp"
#include "support/test_support.hpp"

using namespace mdn;
namespace fs = std::filesystem;

namespace {

const char* kSmall =
    "HIERARCHY\r\n"
    "ROOT Hips\n"
    "{\n"
    "\tOFFSET 0 0 0\n"
    "\tCHANNELS 6 Zrotation Xrotation Yrotation Xposition Yposition Zposition\n"
    "\tJOINT Chest\r\n"
    "\t{\n"
    "\t\tOFFSET 0 1.5e1 0\n"
    "\t\tCHANNELS 3 Xrotation Yrotation Zrotation\n"
    "\t\tJOINT Hand\n"
    "\t\t{\n"
    "\t\t\tOFFSET 2 0 0\n"
    "\t\t\tCHANNELS 6 Xposition Yposition Zposition Yrotation Zrotation Xrotation\n"
    "\t\t}\n"
    "\t}\n"
    "\tJOINT Leg\n"
    "\t{\n"
    "\t\tOFFSET 0 -10 0\n"
    "\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 -5 0\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "MOTION\n"
    "Frames:\t2\r\n"
    "Frame Time:\t0.0333333\r\n"
    "10 20 30 1 2 3 -0.0 0.0 1e-3 2 0 0 5 6 7 1 2 3\n"
    "11 21 31 1.5 2.5 3.5 4 5 6 2.5 0.5 0 7 8 9 -1 -2 -3\n";

std::vector<std::string> all_bvh_files(const std::string& root) {
  std::vector<std::string> out;
  for (auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().extension() == ".bvh") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same_hierarchy(const Skeleton& a, const Skeleton& b, const std::string& what) {
  ASSERT_EQ(a.num_joints(), b.num_joints()) << what;
  ASSERT_EQ(a.end_sites().size(), b.end_sites().size()) << what;
  for (int j = 0; j < a.num_joints(); ++j) {
    ASSERT_EQ(a.joint(j).name, b.joint(j).name) << what;
    ASSERT_EQ(a.parent(j), b.parent(j)) << what;
    ASSERT_EQ(a.joint(j).channels, b.joint(j).channels) << what;
    ASSERT_EQ(a.joint(j).offset, b.joint(j).offset) << what;
  }
  for (size_t e = 0; e < a.end_sites().size(); ++e) {
    ASSERT_EQ(a.end_sites()[e].parent, b.end_sites()[e].parent) << what;
    ASSERT_EQ(a.end_sites()[e].offset, b.end_sites()[e].offset) << what;
  }
}

}  // namespace

TEST(Bvh, ParsesChannelsOrdersAndLineEndings) {
  std::vector<std::string> warnings;
  Motion m = parse_bvh(kSmall, "small.bvh", {}, &warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(m.num_joints(), 4);
  EXPECT_EQ(m.skeleton().joint(2).name, "Hand");
  EXPECT_EQ(m.skeleton().parent(3), 0);
  EXPECT_EQ(m.skeleton().end_sites().size(), 1u);
  EXPECT_EQ(m.skeleton().num_channels(), 18);
  EXPECT_EQ(m.num_frames(), 2);
  EXPECT_NEAR(m.fps(), 30.0, 1e-4);
  // Root: rotation channels before position; position replaces the offset.
  EXPECT_TRUE(m.translation(0, 0).isApprox(Vec3(1, 2, 3)));
  const double d = 3.14159265358979323846 / 180;
  const Quat expect_root = euler_to_quat(parse_euler_order("ZXY"), Vec3(10 * d, 20 * d, 30 * d));
  EXPECT_NEAR(rotation_angle_between(m.rotation(0, 0), expect_root), 0, 1e-12);
  // A 6-channel non-root joint.
  EXPECT_TRUE(m.translation(1, 2).isApprox(Vec3(2.5, 0.5, 0)));
  const Quat expect_hand = euler_to_quat(parse_euler_order("YZX"), Vec3(7 * d, 8 * d, 9 * d));
  EXPECT_NEAR(rotation_angle_between(m.rotation(1, 2), expect_hand), 0, 1e-12);
  EXPECT_TRUE(m.skeleton().joint(1).offset.isApprox(Vec3(0, 15, 0)));
}

TEST(Bvh, UntouchedValuesAreWrittenBackByteForByte) {
  Motion m = parse_bvh(kSmall, "small.bvh");
  const std::string out = format_bvh(m);
  // The motion lines of the output are the input's tokens, "-0.0" and "1e-3" included.
  EXPECT_NE(out.find("10 20 30 1 2 3 -0.0 0.0 1e-3 2 0 0 5 6 7 1 2 3\n"), std::string::npos) << out;
  EXPECT_NE(out.find("Frame Time:\t0.0333333\n"), std::string::npos);
}

TEST(Bvh, EditedJointIsReconvertedNearItsSourceAngles) {
  Motion m = parse_bvh(kSmall, "small.bvh");
  const double d = 3.14159265358979323846 / 180;
  m.rotation(0, 3) = euler_to_quat(parse_euler_order("ZYX"), Vec3(1.5 * d, 2.5 * d, 3.5 * d));
  Motion back = parse_bvh(format_bvh(m), "back.bvh");
  for (int c = 15; c < 18; ++c) EXPECT_NEAR(back.source()->values(0, c), 1.5 + (c - 15), 1e-9);
  // Other joints untouched.
  for (int c = 0; c < 15; ++c) EXPECT_EQ(back.source()->values(0, c), m.source()->values(0, c));
}

TEST(Bvh, MoreLinesThanDeclaredWarnsAndFewerIsAnError) {
  std::string more = kSmall;
  more += "1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1\n";
  std::vector<std::string> w;
  Motion m = parse_bvh(more, "more.bvh", {}, &w);
  EXPECT_EQ(m.num_frames(), 2);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("beyond"), std::string::npos);
  std::string fewer = kSmall;
  fewer = fewer.substr(0, fewer.rfind("11 21"));
  try {
    parse_bvh(fewer, "fewer.bvh");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fewer.bvh:"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("1 of the 2 frames"), std::string::npos) << e.what();
  }
}

TEST(Bvh, EveryFileOfTheSharedDataLoadsAndRoundTrips) {
  MDN_REQUIRE_DATA(data);
  const auto files = all_bvh_files(data);
  ASSERT_GE(files.size(), 146u);
  for (const auto& path : files) {
    SCOPED_TRACE(path);
    std::vector<std::string> w;
    Motion m = read_bvh(path, {}, &w);
    ASSERT_GT(m.num_frames(), 0);
    Motion back = parse_bvh(format_bvh(m), path + " (written)");
    expect_same_hierarchy(m.skeleton(), back.skeleton(), path);
    ASSERT_EQ(m.num_frames(), back.num_frames());
    ASSERT_NEAR(m.fps(), back.fps(), 1e-9 * m.fps());
    const auto& a = m.source()->values;
    const auto& b = back.source()->values;
    ASSERT_EQ(a.rows(), b.rows());
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      const double x = a.data()[i], y = b.data()[i];
      ASSERT_TRUE(std::abs(x - y) <= std::max(1e-9, 1e-6 * std::abs(x))) << "value " << i << ": " << x << " vs " << y;
    }
  }
}

TEST(Bvh, ReconvertedRotationsMatchWhenNoSourceIsKept) {
  MDN_REQUIRE_DATA(data);
  for (const char* rel : {"cmu/02/02_01.bvh", "other/fixtures/pybvh_bvh_example.bvh", "other/bandai_namco/dataset-1_walk_normal_001.bvh",
                          "other/fixtures/pybvh_rotation_first_root.bvh"}) {
    SCOPED_TRACE(rel);
    Motion m = read_bvh(data + "/" + rel);
    Motion copy = m;
    copy.drop_source();
    Motion back = parse_bvh(format_bvh(copy), "reconverted.bvh");
    for (int f = 0; f < m.num_frames(); ++f)
      for (int j = 0; j < m.num_joints(); ++j) {
        ASSERT_LT(rotation_angle_between(m.rotation(f, j), back.rotation(f, j)), 1e-7) << f << " " << j;
        ASSERT_LT((m.translation(f, j) - back.translation(f, j)).norm(), 1e-9 * (1 + m.translation(f, j).norm()));
      }
  }
}

TEST(Bvh, CmuClipFactsMatchTheDataReadme) {
  MDN_REQUIRE_DATA(data);
  Motion m = read_bvh(data + "/cmu/02/02_01.bvh");
  EXPECT_EQ(m.num_joints(), 43);
  EXPECT_EQ(m.skeleton().end_sites().size(), 14u);
  EXPECT_EQ(m.skeleton().num_channels(), 132);
  EXPECT_EQ(m.num_frames(), 344);
  EXPECT_NEAR(m.fps(), 120.0, 1e-3);
  EXPECT_TRUE(has_reference_tpose(m));
  EXPECT_EQ(animated_joints(m, 1).size(), 17u);
  EXPECT_EQ(m.skeleton().unit_mm(), 10.0);
  // Files without the reference pose are not trimmed.
  EXPECT_FALSE(has_reference_tpose(read_bvh(data + "/other/bandai_namco/dataset-1_walk_normal_001.bvh")));
  EXPECT_FALSE(has_reference_tpose(read_bvh(data + "/other/fixtures/fairmotion_sinusoidal.bvh")));
}
