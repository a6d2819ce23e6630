// The evaluation harness on the real test split: the noisy row lands on PROTOCOL.md's reference,
// the exact Laplacian-L1 solver reaches an objective no higher than the paper's Adam procedure on
// every one of the 100 windows, and the metrics agree with hand computations on small cases.
#include <gtest/gtest.h>

#include "mdn/denoise/registry.hpp"
#include "mdn/eval/metrics.hpp"
#include "mdn/eval/protocol.hpp"
#include "mdn/filters/laplacian_l1.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

struct TestSplit {
  std::vector<DatasetClip> clips;
  std::vector<int> joints;
};

const TestSplit& test_split(const std::string& data) {
  static TestSplit s = [&] {
    TestSplit t;
    std::vector<ClipRef> train, test;
    for (const auto& r : scan_clips(data + "/cmu")) (r.split == Split::Test ? test : train).push_back(r);
    train.resize(8);
    t.joints = select_moving_joints(load_clips(train, DatasetOptions{}));
    t.clips = load_clips(test, DatasetOptions{});
    return t;
  }();
  return s;
}

}  // namespace

TEST(Metrics, HandComputedValues) {
  PoseMatrix a = PoseMatrix::Zero(4, 3), b = PoseMatrix::Zero(4, 3);
  b(1, 0) = 0.2;
  b(2, 1) = -0.4;
  EXPECT_NEAR(mean_squared_difference(a, b), (0.04 + 0.16) / 12, 1e-15);
  EXPECT_NEAR(mean_squared_gradient(b), (0.04 + 0.04 + 0.16 + 0.16) / 9, 1e-15);
  EXPECT_NEAR(mean_squared_laplacian(b), (0.16 + 0.04 + 0.16 + 0.64) / 6, 1e-15);
  // MPJPE of a 90 degree error at the chain's first joint: joints below it stay, those above move.
  const Skeleton sk = test::chain_skeleton();
  Motion m(sk, 30, 3);
  PoseMatrix clean = PoseMatrix::Zero(3, 9), est = clean;
  est(1, 2) = M_PI / 2;  // joint a about Z, frame 1
  const WindowMetrics w = measure_window(m, {1, 2, 3}, clean, est);
  // frame 1: joint b at (0,10)->(-10,0) rel. a: distance sqrt(200) * 10 mm; c at (5,10)->(-10,5): sqrt(15^2+5^2)... in mm
  const double db = std::sqrt(200.0) * 10, dc = std::hypot(15.0, 5.0) * 10;
  EXPECT_NEAR(w.per_frame_mpjpe[1], (db + dc) / 4, 1e-9);
  EXPECT_NEAR(w.mpjpe_mm, (db + dc) / 12, 1e-9);
  EXPECT_NEAR(w.accel, (2 * db + 2 * dc) / 4, 1e-9);  // only frame 1 has a second difference: -2 x the jump
  EXPECT_NEAR(w.per_joint_mpjpe[2], db / 3, 1e-9);
}

TEST(Protocol, NoisyRowMatchesTheReference) {
  MDN_REQUIRE_DATA(data);
  const auto& s = test_split(data);
  ASSERT_EQ(s.joints.size(), 16u);
  const WindowSet set = build_window_set(s.clips, s.joints, WindowSetSpec{});
  ASSERT_EQ(set.windows.size(), 100u);
  auto noisy = test::classical_registry().make("noisy");
  const MethodRow r = evaluate_method(*noisy, set);
  // PROTOCOL.md: noisy 0.0100 / grad 0.0226 / MPJPE 75.1 / accel 182.7 (window draw differs).
  EXPECT_NEAR(r.mse, 0.0100, 0.0005);
  EXPECT_NEAR(r.grad, 0.0226, 0.0226 * 0.1);
  EXPECT_NEAR(r.mpjpe_mm, 75.1, 75.1 * 0.1);
  EXPECT_NEAR(r.accel, 182.7, 182.7 * 0.1);
  // The same seed draws the same windows and noise.
  const WindowSet again = build_window_set(s.clips, s.joints, WindowSetSpec{});
  EXPECT_EQ(again.windows[17].noisy, set.windows[17].noisy);
}

TEST(Protocol, ExactLaplacianSolverBeatsThePapersAdamOnEveryWindow) {
  MDN_REQUIRE_DATA(data);
  const auto& s = test_split(data);
  const WindowSet set = build_window_set(s.clips, s.joints, WindowSetSpec{});
  int worse = 0;
  double sum_exact = 0, sum_adam = 0;
  for (const auto& w : set.windows) {
    const auto e = laplacian_l1_exact(w.noisy, 0.1);
    const auto a = laplacian_l1_adam(w.noisy, 0.1, 10000, 0.05);
    if (e.objective > a.objective) ++worse;
    sum_exact += e.objective;
    sum_adam += a.objective;
  }
  EXPECT_EQ(worse, 0);
  EXPECT_LT(sum_exact, sum_adam);
  RecordProperty("mean_objective_exact", std::to_string(sum_exact / set.windows.size()));
  RecordProperty("mean_objective_adam", std::to_string(sum_adam / set.windows.size()));
  std::printf("mean objective over 100 windows: exact %.6f, paper's Adam %.6f\n", sum_exact / set.windows.size(), sum_adam / set.windows.size());
}
