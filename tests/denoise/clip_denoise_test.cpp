#include "mdn/denoise/clip_denoise.hpp"

#include <gtest/gtest.h>

#include "mdn/denoise/windowing.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/io/input_error.hpp"
#include "support/test_support.hpp"

using namespace mdn;

TEST(FillNonfinite, InterpolatesMissingFramesAndHoldsTheEnds) {
  const Skeleton sk = test::chain_skeleton();
  Motion m(sk, 30, 6);
  for (int f = 0; f < 6; ++f) m.rotation(f, 1) = axis_angle_to_quat(Vec3(0, 0, 0.1 * f));
  const double nan = std::nan("");
  m.rotation(2, 1) = Quat(nan, nan, nan, nan);
  m.rotation(0, 2) = Quat(nan, nan, nan, nan);
  m.translation(5, 0) = Vec3(nan, 0, 0);
  EXPECT_EQ(nonfinite_frames(m), (std::vector<int>{0, 2, 5}));
  const Motion f = fill_nonfinite(m, "clip");
  EXPECT_TRUE(nonfinite_frames(f).empty());
  EXPECT_NEAR(quat_to_axis_angle(f.rotation(2, 1)).z(), 0.2, 1e-12);
  EXPECT_EQ(f.rotation(0, 2).coeffs(), m.rotation(1, 2).coeffs());
  EXPECT_EQ(f.translation(5, 0), m.translation(4, 0));
  Motion all = m;
  for (int t = 0; t < 6; ++t) all.rotation(t, 3) = Quat(nan, nan, nan, nan);
  EXPECT_THROW(fill_nonfinite(all, "clip"), InputError);
}

TEST(Windowing, CrossFadeWeightsSumToOneAndShortClipsAreHandled) {
  // The identity through windows returns the track exactly, whatever the windows.
  Track x = Track::Random(137, 3);
  for (int T : {10, 60, 200})
    for (int ov : {0, 3, 9}) {
      if (ov >= T) continue;
      const Track y = denoise_windowed(x, T, ov, WindowFunction([](const Track& w) { return w; }));
      EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 1e-12) << T << " " << ov;
    }
  // Windows cover the clip, the last one flush with the end.
  EXPECT_EQ(window_starts(100, 60, 20), (std::vector<int>{0, 40}));
  EXPECT_EQ(window_starts(130, 60, 20), (std::vector<int>{0, 40, 70}));
  // A constant offset per window blends linearly-smoothly: no jump larger than the ramp allows.
  int k = 0;
  const Track z = Track::Zero(200, 1);
  const Track y = denoise_windowed(z, 60, 20, WindowFunction([&](const Track& w) { return Track(w.array() + (k++ % 2)); }));
  for (int t = 1; t < 200; ++t) EXPECT_LT(std::abs(y(t, 0) - y(t - 1, 0)), 0.1) << t;
}
