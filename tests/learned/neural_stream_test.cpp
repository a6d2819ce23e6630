// The learned streaming denoiser (learned/neural_stream.hpp) against its own network run on the
// whole window at once (nn/denoiser_nets.hpp, "gru-stream": the estimate the trainer optimises):
// pushed one frame at a time through the harness that holds a stream to its lookahead
// (denoise/stream_run.hpp), a stream hands out the same estimates, for tracks shorter than the
// lookahead, and when it serves a larger lookahead than its model's.
// A missing value is the channel's last one; with test-time augmentation, a stream averages its
// estimate with that of its mirror image. Models that do not stream, or read further ahead
// than the lookahead asked, are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mdn/data/mirror.hpp"
#include "mdn/denoise/stream_run.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/learned/neural_stream.hpp"
#include "mdn/nn/prior.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

std::shared_ptr<DenoiserModel> stream_model(int lookahead, int seed, int input_dim = 9) {
  torch::manual_seed(seed);
  DenoiserNetConfig c;
  c.arch = "gru-stream";
  c.input_dim = input_dim;
  c.hidden = 8;
  c.layers = 2;
  c.fc = 16;
  c.lookahead = lookahead;
  c.skip = true;
  auto m = std::make_shared<DenoiserModel>();
  m->skeleton = test::chain_skeleton();
  m->body_joints = {1, 2, 3};
  m->fixed_rotations.assign(m->skeleton.num_joints(), Quat::Identity());
  DenoiserNet net(c, nullptr);
  {
    torch::NoGradGuard ng;  // a fresh read-out is zero (the identity): make it do something
    for (auto& p : net->parameters()) p.add_(0.3 * torch::randn_like(p));
    net->set_normalisation(torch::full({input_dim}, 0.1), torch::full({input_dim}, 0.5));
  }
  net->eval();
  m->members = {net};
  m->tta = false;
  return m;
}

PoseMatrix whole_window(const DenoiserModel& m, const PoseMatrix& x) {
  torch::NoGradGuard ng;
  DenoiserNet net = m.members.front();
  return to_matrix(net->forward(to_tensor(x).unsqueeze(0)).first[0]);
}

TrackInfo body_info() {
  TrackInfo info;
  info.kind = TrackKind::BodyPose;
  info.fps = 30;
  info.name = "test track";
  return info;
}

}  // namespace

TEST(NeuralStream, HandsOutWhatItsNetworkEstimatesOnTheWholeWindow) {
  for (const int L : {0, 1, 3}) {
    const auto model = stream_model(L, 10 + L);
    for (const int T : {1, 2, 25}) {
      const PoseMatrix x = test::noisy_sines(T, 9, 3 + T);
      const PoseMatrix expected = whole_window(*model, x);
      for (const int declared : {L, L + 2}) {
        const auto method = make_neural_stream_method("test", model, declared);
        ASSERT_EQ(method->requirements().lookahead, declared);
        const Track got = run_as_stream(*method, view_of(x), body_info());
        EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-5) << "lookahead " << L << " (declared " << declared << "), " << T << " frames";
      }
    }
  }
}

TEST(NeuralStream, DependsOnNoFrameBeyondItsLookahead) {
  const int L = 3;
  const auto model = stream_model(L, 7);
  const PoseMatrix x = test::noisy_sines(30, 9, 1);
  PoseMatrix changed = x;
  changed.bottomRows(10).array() += 1.0;  // frames 20..29
  const auto method = make_neural_stream_method("test", model, L);
  const Track a = run_as_stream(*method, view_of(x), body_info()), b = run_as_stream(*method, view_of(changed), body_info());
  EXPECT_EQ((a.topRows(20 - L) - b.topRows(20 - L)).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT((a.row(20 - L) - b.row(20 - L)).cwiseAbs().maxCoeff(), 1e-6) << "frame 20 - L reads frame 20";
}

TEST(NeuralStream, AMissingValueIsTheChannelsLastOne) {
  const auto model = stream_model(2, 3);
  PoseMatrix x = test::noisy_sines(20, 9, 2), held = x;
  x(5, 4) = std::numeric_limits<double>::quiet_NaN();
  held(5, 4) = held(4, 4);
  x(0, 1) = std::numeric_limits<double>::quiet_NaN();
  held(0, 1) = 0.1;  // before any value: the model's mean
  const auto method = make_neural_stream_method("test", model, 2);
  const Track got = run_as_stream(*method, view_of(x), body_info());
  EXPECT_LT((got - whole_window(*model, held)).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(NeuralStream, RefusesWhatCannotStreamAtTheLookahead) {
  const auto model = stream_model(3, 1);
  EXPECT_THROW(make_neural_stream_method("m.pt", model, 2), InputError);
  auto bigru = std::make_shared<DenoiserModel>(*model);
  DenoiserNetConfig c;
  c.input_dim = 9;
  c.hidden = 4;
  c.layers = 1;
  bigru->members = {DenoiserNet(c, nullptr)};
  try {
    make_neural_stream_method("b.pt", bigru, 4);
    FAIL() << "a bigru model streamed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.pt: is a bigru model, not a streaming one"), std::string::npos) << e.what();
  }
}

TEST(NeuralStream, AveragesItselfWithItsMirrorImageWhereTheSkeletonHasOne) {
  const Motion legs = parse_bvh(
      "HIERARCHY\nROOT hip\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      " JOINT lThigh\n {\n  OFFSET 10 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 -40 0\n  }\n }\n"
      " JOINT rThigh\n {\n  OFFSET -10 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 -40 0\n  }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.0333333\n0 0 0 0 0 0 0 0 0 0 0 0\n",
      "legs");
  auto model = stream_model(2, 5, 6);
  model->skeleton = legs.skeleton();
  model->body_joints = {1, 2};
  model->fixed_rotations.assign(3, Quat::Identity());
  const Mirror mirror = find_mirror(model->skeleton, model->body_joints);
  ASSERT_TRUE(mirror.valid) << mirror.reason;
  const PoseMatrix x = test::noisy_sines(20, 6, 4);
  const PoseMatrix plain = whole_window(*model, x), mirrored = mirror_pose(whole_window(*model, mirror_pose(x, mirror)), mirror);
  ASSERT_GT((plain - mirrored).cwiseAbs().maxCoeff(), 1e-3) << "the mirror image must differ for the test to mean anything";
  model->tta = true;
  const Track with = run_as_stream(*make_neural_stream_method("test", model, 2), view_of(x), body_info());
  EXPECT_LT((with - 0.5 * (plain + mirrored)).cwiseAbs().maxCoeff(), 1e-5);
  model->tta = false;
  const Track without = run_as_stream(*make_neural_stream_method("test", model, 2), view_of(x), body_info());
  EXPECT_LT((without - plain).cwiseAbs().maxCoeff(), 1e-5);
}
