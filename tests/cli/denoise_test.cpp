// `mdn denoise` on a real clip: untouched channels keep the input's text byte for byte, the body
// channels get smoother, the cgspeed T-pose frame is left alone.
#include <gtest/gtest.h>

#include <sstream>

#include "mdn/data/pose_vector.hpp"
#include "mdn/eval/metrics.hpp"
#include "mdn/io/bvh.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;


TEST(Denoise, GaussianKeepsUntouchedChannelsByteForByteAndSmoothsTheBody) {
  MDN_REQUIRE_DATA(data);
  const std::string in = data + "/cmu/02/02_01.bvh", d = temp_dir("denoise"), out = d + "/out.bvh";
  const RunResult r = run_mdn({"denoise", in, out, "--method", "gaussian"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = bvh_motion_tokens(read_text(in)), b = bvh_motion_tokens(read_text(out));
  ASSERT_EQ(a.size(), b.size());
  const Motion src = read_bvh(in), den = read_bvh(out);
  const auto body = default_body_joints(src);
  std::vector<bool> touched(src.skeleton().num_channels(), false);
  for (int j : body)
    for (size_t c = 0; c < 3; ++c) touched[src.skeleton().channel_offset(j) + c] = true;
  for (int c = 0; c < 6; ++c) touched[c] = true;  // the root is smoothed too (no --keep-root)
  long untouched = 0;
  for (size_t f = 0; f < a.size(); ++f) {
    ASSERT_EQ(a[f].size(), b[f].size());
    for (size_t c = 0; c < a[f].size(); ++c)
      if (!touched[c] || f == 0) {  // frame 0 is the reference T-pose: left alone
        ASSERT_EQ(a[f][c], b[f][c]) << "frame " << f << " channel " << c;
        ++untouched;
      }
  }
  EXPECT_EQ(untouched, static_cast<long>(a.size()) * (132 - 54) + 54);
  const PoseMatrix ps = body_pose(src.slice(1, src.num_frames()), body), pd = body_pose(den.slice(1, den.num_frames()), body);
  EXPECT_LT(mean_squared_gradient(pd), 0.8 * mean_squared_gradient(ps));
  // --keep-root leaves the root channels alone as well.
  const RunResult k = run_mdn({"denoise", in, d + "/keep.bvh", "--method", "gaussian", "--keep-root"});
  ASSERT_EQ(k.exit_code, 0) << k.err;
  const auto kk = bvh_motion_tokens(read_text(d + "/keep.bvh"));
  for (size_t f = 0; f < a.size(); ++f)
    for (int c = 0; c < 6; ++c) ASSERT_EQ(a[f][c], kk[f][c]);
}

TEST(Denoise, FillTreatsNanFramesAsMissing) {
  const std::string d = temp_dir("fill");
  std::string bvh = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                    "JOINT a\n{\nOFFSET 0 10 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 5 0\n}\n}\n}\n"
                    "MOTION\nFrames: 5\nFrame Time: 0.0333333\n";
  for (int f = 0; f < 5; ++f) bvh += f == 2 ? "0 0 0 0 0 0 nan nan nan\n" : "0 0 0 0 0 0 " + std::to_string(10 * f) + " 0 0\n";
  write_text(d + "/nan.bvh", bvh);
  RunResult r = run_mdn({"denoise", d + "/nan.bvh", d + "/o.bvh", "--method", "gaussian"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("frame 2, channel a.Zrotation"), std::string::npos) << r.err;
  r = run_mdn({"denoise", d + "/nan.bvh", d + "/o.bvh", "--method", "gaussian:sigma=0.01", "--fill", "--keep-root"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Motion m = read_bvh(d + "/o.bvh");
  EXPECT_NEAR(m.source()->values(2, 6), 20.0, 1e-6);  // slerp half way between 10 and 30 degrees about Z
  EXPECT_EQ(read_text(d + "/o.bvh").find("nan"), std::string::npos);
}
