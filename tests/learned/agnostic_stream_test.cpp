// The skeleton-agnostic streaming denoiser (learned/agnostic_stream.hpp) against what its trainer
// optimises (nn/agnostic_net.hpp's stream_windows / stream_estimates): pushed one frame at a time
// through the harness that holds a stream to its lookahead (denoise/stream_run.hpp), a stream of
// lookahead l hands out the network's estimate at position T - 1 - l of the window that ends l
// frames later, for every l the model serves, held back for a larger one; no estimate depends on a
// frame past its lookahead; the first frames (a window not yet full) and the last ones (the flush)
// come out too; an offline model is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mdn/denoise/stream_run.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/learned/agnostic_stream.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

constexpr int kWindow = 12, kModelLookahead = 3;

std::shared_ptr<AgnosticModel> stream_model(int seed, int stream_lookahead = kModelLookahead) {
  torch::manual_seed(seed);
  AgnosticNetConfig c;
  c.hidden = 8;
  c.blocks = 2;
  c.window = kWindow;
  c.temporal = "fc";
  c.base_sigma = 1;
  c.stream_lookahead = stream_lookahead;
  auto m = std::make_shared<AgnosticModel>();
  m->net = AgnosticNet(c);
  torch::NoGradGuard ng;
  for (auto& p : m->net->parameters()) p.add_(0.2 * torch::randn_like(p));  // the read-out starts at zero: make it act
  m->net->eval();
  return m;
}

std::shared_ptr<const Skeleton> chain() { return std::make_shared<const Skeleton>(test::chain_skeleton()); }

TrackInfo body_info() {
  TrackInfo info;
  info.kind = TrackKind::BodyPose;
  info.fps = 30;
  info.skeleton = chain();
  info.joints = {1, 2, 3};
  info.name = "test track";
  return info;
}

// Axis-angle [frames, 9] of unit quaternions [frames, 3, 4], each nearest the noisy value.
PoseMatrix axis_angle_of(const torch::Tensor& q, const PoseMatrix& near) {
  const auto a = q.to(torch::kDouble).contiguous();
  PoseMatrix out(a.size(0), 9);
  for (int64_t t = 0; t < a.size(0); ++t)
    for (int j = 0; j < 3; ++j) {
      const Quat e(a[t][j][0].item<double>(), a[t][j][1].item<double>(), a[t][j][2].item<double>(), a[t][j][3].item<double>());
      out.block<1, 3>(t, 3 * j) = axis_angle_near(e.normalized(), near.block<1, 3>(t, 3 * j).transpose()).transpose();
    }
  return out;
}

}  // namespace

TEST(AgnosticStream, HandsOutWhatItsTrainerOptimises) {
  // A sample of T + 2 frames: the trainer's estimates for each lookahead l are the three
  // consecutive frames T - 1 - l + w, w = 0..2, each from the window that ends l frames after it.
  const auto model = stream_model(4);
  const PoseMatrix x = test::noisy_sines(kWindow + 2, 9, 8);
  torch::Tensor trained;
  {
    torch::NoGradGuard ng;
    const auto q = model->net->denoise(stream_windows({x}, kWindow), JointGraph::of(*chain(), {1, 2, 3}));
    trained = stream_estimates(q, kModelLookahead + 1);  // [N, 3, K, 4]
  }
  for (int l = 0; l <= kModelLookahead; ++l)
    for (const int declared : {l, l + 2}) {
      if (l < kModelLookahead && declared != l) continue;  // a larger lookahead than the model's holds back its own
      const auto method = make_agnostic_stream_method("test", model, declared, "m.pt");
      ASSERT_EQ(method->requirements().lookahead, declared);
      const Track got = run_as_stream(*method, view_of(x), body_info());
      ASSERT_EQ(got.rows(), x.rows());
      const int first = kWindow - 1 - l;
      const PoseMatrix expected = axis_angle_of(trained[kModelLookahead - l], x.middleRows(first, 3));
      EXPECT_LT((got.middleRows(first, 3) - expected).cwiseAbs().maxCoeff(), 1e-5) << "lookahead " << l << " (declared " << declared << ")";
    }
}

TEST(AgnosticStream, AFullWindowIsPrecededByItsFirstFrameRepeated) {
  const auto model = stream_model(5);
  const PoseMatrix x = test::noisy_sines(5, 9, 2);  // shorter than a window
  PoseMatrix padded(kWindow, 9);
  for (int t = 0; t < kWindow; ++t) padded.row(t) = x.row(std::max(0, t - (kWindow - 5)));
  torch::Tensor q;
  {
    torch::NoGradGuard ng;
    q = model->net->denoise({padded}, JointGraph::of(*chain(), {1, 2, 3}))[0];
  }
  const auto method = make_agnostic_stream_method("test", model, 2, "m.pt");
  const Track got = run_as_stream(*method, view_of(x), body_info());
  ASSERT_EQ(got.rows(), 5);
  // Frame 2 came from the window after frame 4 (position T - 3); frames 3 and 4 from the flush.
  const PoseMatrix expected = axis_angle_of(q.narrow(0, kWindow - 3, 3), x.bottomRows(3));
  EXPECT_LT((got.bottomRows(3) - expected).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(AgnosticStream, DependsOnNoFrameBeyondItsLookahead) {
  const auto model = stream_model(7);
  const PoseMatrix x = test::noisy_sines(40, 9, 1);
  PoseMatrix changed = x;
  changed.bottomRows(10).array() += 0.5;  // frames 30..39
  for (const int L : {0, 2, 5}) {
    const auto method = make_agnostic_stream_method("test", model, L, "m.pt");
    const Track a = run_as_stream(*method, view_of(x), body_info()), b = run_as_stream(*method, view_of(changed), body_info());
    const int reads = std::min(L, kModelLookahead);
    EXPECT_EQ((a.topRows(30 - reads) - b.topRows(30 - reads)).cwiseAbs().maxCoeff(), 0.0) << "lookahead " << L;
    EXPECT_GT((a.row(30 - reads) - b.row(30 - reads)).cwiseAbs().maxCoeff(), 1e-6) << "frame 30 - " << reads << " reads frame 30";
  }
}

TEST(AgnosticStream, AMissingValueIsTheChannelsLastOne) {
  const auto model = stream_model(3);
  PoseMatrix x = test::noisy_sines(20, 9, 2), held = x;
  x(5, 4) = std::numeric_limits<double>::quiet_NaN();
  held(5, 4) = held(4, 4);
  const auto method = make_agnostic_stream_method("test", model, 1, "m.pt");
  const Track a = run_as_stream(*method, view_of(x), body_info()), b = run_as_stream(*method, view_of(held), body_info());
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
}

TEST(AgnosticStream, RefusesAModelTrainedOffline) {
  try {
    make_agnostic_stream_method("test", stream_model(1, -1), 2, "offline.pt");
    FAIL() << "an offline model streamed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("offline.pt: was not trained for streams"), std::string::npos) << e.what();
  }
  const auto method = make_agnostic_stream_method("test", stream_model(1), 2, "m.pt");
  TrackInfo no_skeleton = body_info();
  no_skeleton.skeleton.reset();
  EXPECT_THROW(method->open_stream(no_skeleton, 9), InputError);
}
