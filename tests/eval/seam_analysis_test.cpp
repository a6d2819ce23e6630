// The seam measurement tells a method whose windows show from one whose windows do not.
#include "mdn/eval/seam_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mdn/data/pose_vector.hpp"
#include "mdn/denoise/windowing.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

// Windows of 30 frames; each window's estimate is the noisy track (or the clean one) plus an
// offset that differs from window to window, so where two windows cross-fade the output bends.
class WindowedOffset : public Method {
 public:
  WindowedOffset(PoseMatrix clean, double jump) : clean_(std::move(clean)), jump_(jump) { req_.window = 30; }
  std::string name() const override { return "windowed-offset"; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  void run(const TrackView&, TrackSpan out, const TrackInfo&) const override {
    int w = 0;
    out = denoise_windowed(clean_, 30, 10, WindowFunction([&](const Track& x) {
      Track y = x;
      y.array() += jump_ * ((w++ % 2) ? 1.0 : -1.0);
      return y;
    }));
  }

 private:
  PoseMatrix clean_;
  double jump_;
  MethodRequirements req_;
};

std::vector<DatasetClip> clips_of(const Motion& m) {
  DatasetClip c;
  c.motion = m;
  return {c};
}

Motion moving_chain(int frames) {
  Motion m(test::chain_skeleton(), 30.0, frames);
  const std::vector<int> joints = {1, 2, 3};
  PoseMatrix p(frames, 9);
  for (int f = 0; f < frames; ++f)
    for (int k = 0; k < 9; ++k) p(f, k) = 0.4 * std::sin(0.07 * f * (1 + k % 3) + k);
  set_body_pose(m, joints, p);
  return m;
}

}  // namespace

TEST(SeamAnalysis, SeamsThatBendShowNearTheEdgesAndNowhereElse) {
  const Motion m = moving_chain(300);
  const std::vector<int> joints = {1, 2, 3};
  WindowedOffset visible(body_pose(m, joints), 0.05), invisible(body_pose(m, joints), 0.0);
  const auto a = seam_accel(visible, clips_of(m), joints, NoiseSpec{}, 0);
  const auto b = seam_accel(invisible, clips_of(m), joints, NoiseSpec{}, 0);
  EXPECT_EQ(a.window, 30);
  EXPECT_EQ(a.clips, 1);
  EXPECT_GT(a.frames_near, 0);
  EXPECT_GT(a.frames_elsewhere, 0);
  // The offsets are constant inside a window and cross-faded over the 10 overlap frames: the
  // acceleration error lives around the windows' edges.
  EXPECT_GT(a.accel_near, 3 * a.accel_elsewhere);
  // The estimate is the clean track there: no error anywhere.
  EXPECT_LT(b.accel_near, 1e-6);
  EXPECT_LT(b.accel_elsewhere, 1e-6);
}

TEST(SeamAnalysis, ClipsWithoutASeamAreLeftOut) {
  const Motion m = moving_chain(35);
  const std::vector<int> joints = {1, 2, 3};
  WindowedOffset d(body_pose(m, joints), 0.05);
  const auto r = seam_accel(d, clips_of(m), joints, NoiseSpec{}, 0);
  EXPECT_EQ(r.clips, 0);
  EXPECT_EQ(r.frames_near + r.frames_elsewhere, 0);
}
