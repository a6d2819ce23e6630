// A caller's pose arrays (denoise/pose_arrays.hpp, the pose stream of denoise/rotation_stream.hpp):
// with translations and keep_contacts, on the hand-made walker whose left foot is planted for a
// known span, the offline arrays give what the clip driver gives for the same motion, the stream
// hands out what MotionStream (`mdn stream`) hands out for the same frames, the root's position
// comes back as given (not the rest offset), and the planted foot is held where without the pins
// it slides. Bad translations and a figure without legs are refused, naming frame and joint.
#include <gtest/gtest.h>

#include <cmath>

#include "mdn/core/clip.hpp"
#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/denoise/motion_stream.hpp"
#include "mdn/denoise/pose_arrays.hpp"
#include "mdn/denoise/registry.hpp"
#include "mdn/denoise/rotation_stream.hpp"
#include "mdn/feet/foot_rig.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/noise/noise_model.hpp"
#include "support/planted_walker.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

struct Arrays {
  std::vector<double> rotations, translations;
};

Arrays arrays_of(const Motion& m) {
  const size_t J = static_cast<size_t>(m.num_joints());
  Arrays a{std::vector<double>(4 * J * m.num_frames()), std::vector<double>(3 * J * m.num_frames())};
  for (int f = 0; f < m.num_frames(); ++f) write_pose(m, f, a.rotations.data() + 4 * J * f, a.translations.data() + 3 * J * f);
  return a;
}

// The largest distance the left ankle moves from where it is on frame `from`, over [from, to).
double left_ankle_spread(const Motion& m, const FootRig& rig, int from, int to) {
  const Eigen::MatrixXd p = foot_point_positions_mm(m, rig);
  double spread = 0;
  for (int f = from; f < to; ++f) spread = std::max(spread, (p.block<1, 3>(f, 0) - p.block<1, 3>(from, 0)).norm());
  return spread;
}

// What a pose stream with translations hands out for every frame of `m` (its arrays `in`).
Motion run_pose_stream(const Method& method, const Motion& m, const Arrays& in, const PoseStreamOptions& o) {
  const int J = m.num_joints();
  RotationStream poses(method, m.shared_skeleton(), m.fps(), "walker", o);
  EXPECT_EQ(poses.channels(), 7 * J);
  Motion out(m.shared_skeleton(), m.fps(), m.num_frames());
  std::vector<double> frame(7 * J), est(7 * J);
  int handed = 0;
  for (int f = 0; f <= m.num_frames(); ++f) {
    bool ready;
    if (f < m.num_frames()) {
      std::copy_n(in.rotations.data() + 4 * J * f, 4 * J, frame.data());
      std::copy_n(in.translations.data() + 3 * J * f, 3 * J, frame.data() + 4 * J);
      ready = poses.push(frame.data(), est.data());
    } else {
      ready = poses.flush(est.data());
    }
    for (; ready; ready = f == m.num_frames() && poses.flush(est.data())) {
      read_pose(out, handed, est.data(), est.data() + 4 * J, "out", handed);
      ++handed;
    }
  }
  EXPECT_EQ(handed, m.num_frames());
  return out;
}

template <class F>
void expect_input_error(F&& call, const std::string& name, const std::string& what) {
  try {
    call();
    ADD_FAILURE() << "no error; expected " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

Motion noisy_walker(double sigma = 0.1) {  // noise on the legs
  NoiseSpec spec;
  spec.sigma = sigma;
  return noisy_motion(walk(), {1, 2, 3, 4, 5, 6}, spec, 7);
}

}  // namespace

TEST(PoseArrays, WithTranslationsAndKeepContactsAreTheClipDriversRunAndHoldThePlantedFoot) {
  const Motion noisy = noisy_walker();
  const FootRig rig = find_foot_rig(noisy.skeleton());
  const MethodRegistry reg = classical_registry();
  const auto method = reg.make("gaussian:sigma=2");
  const Arrays in = arrays_of(noisy);
  ClipDenoiseOptions pinned;
  pinned.keep_contacts = true;
  const Motion got = denoise_pose_arrays(*method, noisy.shared_skeleton(), in.rotations.data(), in.translations.data(), kFrames, 30, pinned);
  const Motion want = denoise_clip(*method, Clip(Motion(noisy)), {}, pinned, "walker").motion();
  const Motion unpinned = denoise_pose_arrays(*method, noisy.shared_skeleton(), in.rotations.data(), in.translations.data(), kFrames, 30);
  for (int f = 0; f < kFrames; ++f)
    for (int j = 0; j < noisy.num_joints(); ++j) {
      EXPECT_LT((got.rotation(f, j).coeffs() - want.rotation(f, j).coeffs()).norm(), 1e-12);
      EXPECT_LT((got.translation(f, j) - want.translation(f, j)).norm(), 1e-9);
    }
  EXPECT_NEAR(got.translation(60, 0).y(), 95, 1e-9) << "the root's height as given, not its rest offset (0)";
  const int from = kPlantBegin + 6, to = kPlantEnd - 6;  // inside the blends
  EXPECT_GT(left_ankle_spread(unpinned, rig, from, to), 5.0);
  EXPECT_LT(left_ankle_spread(got, rig, from, to), 1.0);
}

TEST(PoseStream, WithTranslationsAndKeepContactsHandsOutWhatMotionStreamDoes) {
  // A third of the offline test's noise: a classical stream's estimate of the sigma 0.1 copy
  // strays more than the pins' lock radius (120 mm) from the pin, which then lets the foot go.
  const Motion noisy = noisy_walker(0.03);
  const FootRig rig = find_foot_rig(noisy.skeleton());
  const MethodRegistry reg = classical_registry();
  const auto method = reg.make("kalman:lookahead=2");
  PoseStreamOptions o;
  o.translations = true;
  o.keep_contacts = true;
  const Arrays in = arrays_of(noisy);
  const Motion got = run_pose_stream(*method, noisy, in, o);
  MotionStream frames(*method, noisy.shared_skeleton(), 30, {}, false, "walker");
  frames.keep_contacts();
  std::vector<Motion> want;
  for (int f = 0; f < kFrames; ++f) frames.push(noisy.slice(f, f + 1), want);
  frames.flush(want);
  ASSERT_EQ(static_cast<int>(want.size()), kFrames);
  for (int f = 0; f < kFrames; ++f)
    for (int j = 0; j < noisy.num_joints(); ++j) {
      EXPECT_LT((got.rotation(f, j).coeffs() - want[f].rotation(0, j).coeffs()).norm(), 1e-12);
      EXPECT_LT((got.translation(f, j) - want[f].translation(0, j)).norm(), 1e-9);
    }
  EXPECT_NEAR(got.translation(60, 0).y(), 95, 1e-9);
  // Once eased onto its pin (a stream decides the plant some frames late) and before it eases off
  // (feet/foot_pin_stream.hpp).
  const int from = kPlantBegin + 16, to = kPlantEnd - 6;
  EXPECT_LT(left_ankle_spread(got, rig, from, to), 1.0);
  const Motion free_run = run_pose_stream(*method, noisy, in, PoseStreamOptions{true, false, false, {}});
  EXPECT_GT(left_ankle_spread(free_run, rig, from, to), 5.0);
}

TEST(PoseStream, RefusesBadTranslationsAndAFigureWithoutLegs) {
  const Motion noisy = noisy_walker();
  const MethodRegistry reg = classical_registry();
  const auto method = reg.make("one-euro");
  const int J = noisy.num_joints();
  RotationStream poses(*method, noisy.shared_skeleton(), 30, "live", PoseStreamOptions{true, false, false, {}});
  std::vector<double> frame(7 * J, 0.0), out(7 * J);
  for (int j = 0; j < J; ++j) frame[4 * j] = 1;
  EXPECT_FALSE(poses.push(frame.data(), out.data()));
  frame[4 * J + 3 * 2 + 1] = std::nan("");
  expect_input_error([&] { poses.push(frame.data(), out.data()); }, "live", "frame 1, joint 'LeftLeg': a translation that is not finite");
  const Arrays in = arrays_of(noisy);
  std::vector<double> t = in.translations;
  t[3 * J * 5] = INFINITY;
  expect_input_error([&] { denoise_pose_arrays(*method, noisy.shared_skeleton(), in.rotations.data(), t.data(), kFrames, 30); },
                     "rotations", "frame 5, joint 'Hips': a translation that is not finite");
  const std::vector<Channel> rot = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  const auto arm = std::make_shared<const Skeleton>(std::vector<Joint>{{"Root", -1, Vec3(0, 0, 0), rot}, {"Upper", 0, Vec3(0, 0, 0), rot},
                                                                       {"Lower", 1, Vec3(0, 10, 0), rot}},
                                                    std::vector<EndSite>{EndSite{2, Vec3(0, 10, 0)}}, 10.0);
  PoseStreamOptions pins;
  pins.keep_contacts = true;
  expect_input_error([&] { RotationStream s(*method, arm, 30, "arm", pins); }, "arm", "no legs");
}
