// Requirements (denoise/requirements.hpp) are checked against a clip's description before any
// data flows, and the clip driver (denoise/clip_denoise.hpp) serves both kinds of clip.
#include <gtest/gtest.h>

#include <cmath>

#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/denoise/registry.hpp"
#include "mdn/filters/gaussian_filter.hpp"
#include "mdn/io/input_error.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

std::shared_ptr<const KeypointLayout> three_points(int dims) {
  return std::make_shared<const KeypointLayout>("custom", std::vector<std::string>{"hip", "knee", "ankle"}, dims,
                                                std::vector<std::pair<int, int>>{{0, 1}, {1, 2}});
}

// A method that takes only body poses of joints "a" and "b", at 30 fps: as a learned model states it.
class PoseOnly : public Method {
 public:
  PoseOnly() {
    req_.kinds = {ClipKind::Rotations};
    req_.any_channels = false;
    req_.joints = {"a", "b"};
    req_.fps = 30;
  }
  std::string name() const override { return "pose-only"; }
  const MethodRequirements& requirements() const override { return req_; }
  mutable int runs = 0;

 protected:
  void run(const TrackView& in, TrackSpan out, const TrackInfo&) const override {
    ++runs;
    out = in;
  }

 private:
  MethodRequirements req_;
};

// At 30 fps, every frame of its output is the mean of its input track: what it returns shows which
// input frames it was given.
class MeanAt30 : public PoseOnly {
 protected:
  void run(const TrackView& in, TrackSpan out, const TrackInfo&) const override {
    for (Eigen::Index c = 0; c < in.cols(); ++c) out.col(c).setConstant(in.col(c).mean());
  }
};

double angle_of(const Quat& q) { return 2 * std::atan2(q.vec().norm(), std::abs(q.w())); }

}  // namespace

TEST(Requirements, EachRuleNamesWhatIsWrong) {
  MethodRequirements r;
  r.kinds = {ClipKind::Rotations};
  r.joints = {"a", "zz"};
  const Motion chain(test::chain_skeleton(), 30, 4);
  EXPECT_EQ(r.check(chain.description()), "skeleton does not match the model: it has no joint 'zz'");
  r.joints = {"a"};
  EXPECT_EQ(r.check(chain.description()), "");
  const Keypoints k(three_points(3), 30, 4);
  EXPECT_EQ(r.check(k.description()), "the method does not take keypoints (it takes rotations)");
  r.kinds = {ClipKind::Rotations, ClipKind::Keypoints};
  r.min_fps = 40;
  r.min_fps_reason = "cutoff 20 Hz is not below the Nyquist rate";
  EXPECT_EQ(r.check(k.description()), "cutoff 20 Hz is not below the Nyquist rate (the clip runs at 30 fps)");
  r.fps = 60;  // run at 60 fps: the clip is resampled, its own rate does not matter
  EXPECT_EQ(r.check(k.description()), "");
  try {
    r.fps = 0;
    r.require(k.description(), "take.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "take.json: cutoff 20 Hz is not below the Nyquist rate (the clip runs at 30 fps)");
  }
}

TEST(Requirements, AButterworthAboveNyquistIsRefusedBeforeAnyDataFlows) {
  const MethodRegistry reg = test::classical_registry();
  const auto bw = reg.make("butterworth:cutoff=20");
  Motion m(test::chain_skeleton(), 30, 10);
  try {
    denoise_clip(*bw, Clip(m), {}, {}, "walk.bvh");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("walk.bvh: butterworth: cutoff 20 Hz is not below the Nyquist rate"), std::string::npos) << e.what();
  }
  m.set_fps(60);
  for (int f = 0; f < 10; ++f) m.rotation(f, 1) = axis_angle_to_quat(Vec3(0, 0, 0.1 * f * f));
  EXPECT_NO_THROW(denoise_clip(*bw, Clip(m), {}, {}, "walk.bvh"));
}

TEST(Requirements, AMethodForOtherJointsOrKindsNeverRuns) {
  PoseOnly method;
  const Keypoints k(three_points(2), 30, 5);
  EXPECT_THROW(denoise_clip(method, Clip(k), {}, {}, "cam1"), InputError);
  Skeleton other({{"root", -1, Vec3::Zero(), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}},
                  {"x", 0, Vec3(0, 1, 0), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}}},
                 {});
  try {
    denoise_clip(method, Clip(Motion(other, 30, 5)), {}, {}, "studio.bvh");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "studio.bvh: skeleton does not match the model: it has no joint 'a'");
  }
  EXPECT_EQ(method.runs, 0);
  // Its own skeleton: the body pose of a and b at 30 fps; the root is left alone (body poses only).
  Motion m(test::chain_skeleton(), 30, 5);
  for (int f = 0; f < 5; ++f) m.translation(f, 0) = Vec3(f, 0, 0);
  const Clip out = denoise_clip(method, Clip(m), {}, {}, "chain.bvh");
  EXPECT_EQ(method.runs, 1);
  for (int f = 0; f < 5; ++f) EXPECT_EQ(out.motion().translation(f, 0), m.translation(f, 0));
}

TEST(ClipDriver, KeypointsAreFilteredPerCoordinateAndConfidencesKept) {
  Keypoints k(three_points(2), 60, 50, true);
  for (int f = 0; f < 50; ++f)
    for (int p = 0; p < 3; ++p) {
      k.point(f, p)[0] = 100 + 10 * std::sin(0.2 * f + p) + ((f * 7 + p) % 5) - 2.0;
      k.point(f, p)[1] = 200 - 3.0 * f + ((f * 3 + p) % 4);
      k.set_confidence(f, p, 0.5 + 0.01 * f);
    }
  const MethodRegistry reg = test::classical_registry();
  const Clip out = denoise_clip(*reg.make("gaussian:sigma=2"), Clip(k), {}, {}, "cam1");
  ASSERT_EQ(out.kind(), ClipKind::Keypoints);
  const Keypoints& y = out.keypoints();
  for (int p = 0; p < 3; ++p)
    for (int d = 0; d < 2; ++d) {
      Track column(50, 1);
      for (int f = 0; f < 50; ++f) column(f, 0) = k.point(f, p)[d];
      const Track expect = gaussian_filter(column, 2.0);
      for (int f = 0; f < 50; ++f) EXPECT_DOUBLE_EQ(y.point(f, p)[d], expect(f, 0)) << f << " " << p << " " << d;
    }
  for (int f = 0; f < 50; ++f) EXPECT_EQ(y.confidence(f, 1), k.confidence(f, 1));
}

TEST(ClipDriver, AFixedRateMethodSeesEveryFrameOfAFasterClip) {
  // 120 fps, joint a turned 0.4 rad about z on every 4th frame and not at all on the others: read
  // at 30 fps from frame 0 alone, the clip would look turned throughout; its four phases see the
  // mean turn, 0.1 rad (0.0998 as the normalised quaternion sum of one 0.4 and three 0 turns), on
  // the frames all four phases span (3 to 76).
  Motion m(test::chain_skeleton(), 120, 80);
  for (int f = 0; f < 80; ++f) m.rotation(f, 1) = Quat(Eigen::AngleAxisd(f % 4 == 0 ? 0.4 : 0.0, Vec3::UnitZ()));
  const Motion out = denoise_clip(MeanAt30(), Clip(m), {}, {}, "fast.bvh").motion();
  const double expect = 2 * std::atan(std::sin(0.2) / (std::cos(0.2) + 3));
  for (int f = 3; f <= 76; ++f) EXPECT_NEAR(angle_of(out.rotation(f, 1)), expect, 1e-9) << f;
  for (int f = 0; f < 80; ++f) EXPECT_EQ(out.rotation(f, 3).coeffs(), m.rotation(f, 3).coeffs()) << "joint c is not the method's";
}

TEST(ClipDriver, AFixedRateIdentityOnAFasterClipKeepsASteadyTurn) {
  // 100 fps (not a multiple of 30): three phases read by interpolation, each sampled back and
  // averaged where they span the frame; a turn at constant speed comes back as it was, up to the
  // last frame a phase reaches (later ones hold it).
  Motion m(test::chain_skeleton(), 100, 90);
  for (int f = 0; f < 90; ++f) m.rotation(f, 2) = Quat(Eigen::AngleAxisd(0.01 * f, Vec3(1, 2, 2).normalized()));
  const Motion out = denoise_clip(PoseOnly(), Clip(m), {}, {}, "fast.bvh").motion();
  for (int f = 0; f <= 87; ++f) EXPECT_LT(out.rotation(f, 2).angularDistance(m.rotation(f, 2)), 1e-9) << f;
}

TEST(TrackViews, ACallersRowMajorBufferIsReadAndWrittenInPlace) {
  // frames x channels, row-major, as numpy or a C caller holds it.
  std::vector<double> in(40 * 3), out(40 * 3, -1);
  for (int f = 0; f < 40; ++f)
    for (int c = 0; c < 3; ++c) in[f * 3 + c] = std::cos(0.1 * f * (c + 1)) + 0.01 * ((f + c) % 3);
  const MethodRegistry reg = test::classical_registry();
  TrackInfo info;
  info.kind = TrackKind::Coordinates;
  reg.make("savgol:window=9:order=2")->denoise(row_major_view(in.data(), 40, 3), row_major_span(out.data(), 40, 3), info);
  Track x(40, 3);
  for (int f = 0; f < 40; ++f)
    for (int c = 0; c < 3; ++c) x(f, c) = in[f * 3 + c];
  const Track expect = reg.make("savgol:window=9:order=2")->denoise(x, info);
  for (int f = 0; f < 40; ++f)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(out[f * 3 + c], expect(f, c));
}
