// The latent methods on priors built here: a linear one whose encoder exactly inverts its decoder
// (so exact answers are known), and the same with a fixed nonlinear decoder.
#include <gtest/gtest.h>

#include "mdn/denoise/registry.hpp"
#include "mdn/filters/keyframe_interpolation.hpp"
#include "mdn/learned/latent_methods.hpp"
#include "mdn/learned/register_learned.hpp"
#include "mdn/nn/prior.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

// A prior over the chain skeleton's 3 body joints (D = 9) with latent L = 4: decoder x = mean + A z
// (+ a fixed small nonlinear part when `nonlinear`), encoder the pseudo-inverse of A.
Prior tiny_prior(bool nonlinear) {
  torch::manual_seed(3);
  Prior p;
  p.skeleton = test::chain_skeleton();
  p.body_joints = {1, 2, 3};
  p.fixed_rotations.assign(4, Quat::Identity());
  p.fps = 30;
  VaeConfig c;
  c.input_dim = 9;
  c.latent = 4;
  c.hidden = 16;
  c.blocks = 1;
  c.linear_path = true;
  p.vae = Vae(c);
  const auto A = 0.3 * torch::randn({9, 4});
  const auto Ainv = torch::linalg::pinv(A);
  p.vae->initialise(0.1 * torch::ones({9}), 1.0, Ainv, A);
  if (nonlinear) {
    torch::NoGradGuard ng;
    for (auto& kv : p.vae->named_parameters())
      if (kv.key().rfind("dec_out", 0) == 0) kv.value().normal_(0, 0.02);
  }
  p.vae->eval();
  p.fk = TorchFk(p.skeleton, p.body_joints, p.fixed_rotations);
  p.describe_into_sidecar();
  return p;
}

}  // namespace

TEST(SinusoidDictionary, RecoversAmplitudesAndPhasesThroughALinearDecoder) {
  const Prior p = tiny_prior(false);
  SinusoidSpec spec;
  spec.harmonics = 6;
  spec.f0 = 0.4;  // < 30 / 12
  const int T = 60;
  const auto basis = sinusoid_basis(T, spec);
  auto a = torch::zeros({4, 6}), phi = torch::zeros({4, 6}), b = torch::tensor({0.1f, -0.2f, 0.05f, 0.0f});
  a[0][0] = 0.8;  phi[0][0] = 0.3;
  a[1][2] = 0.5;  phi[1][2] = -1.2;
  a[2][1] = 0.6;  phi[2][1] = 2.0;
  a[3][4] = 0.3;  phi[3][4] = 0.7;
  torch::Tensor y;
  {
    torch::NoGradGuard ng;
    Vae v = p.vae;
    y = v->decode(sinusoid_trajectory(a, phi, b, basis));
  }
  const auto r = dictionary_fast(p, to_matrix(y), spec, 1e-5, 200);
  EXPECT_LT((r.pose - to_matrix(y)).cwiseAbs().maxCoeff(), 2e-3);
  // Read the recovered parameters back through the encoder (exact inverse here): least squares
  // of the latent trajectory on the basis gives (a cos phi, a sin phi) per harmonic.
  const auto z = to_tensor(p.encode_mean(r.pose));
  const auto B = torch::cat({basis, torch::ones({T, 1})}, 1);
  const auto W = torch::linalg::solve(torch::matmul(B.t(), B), torch::matmul(B.t(), z), true);  // [13, 4]
  for (int d = 0; d < 4; ++d)
    for (int i = 0; i < 6; ++i) {
      const double c = W[i][d].item().toDouble(), s = W[6 + i][d].item().toDouble();
      const double amp = std::hypot(c, s), expect = a[d][i].item().toDouble();
      EXPECT_NEAR(amp, expect, 0.02) << d << " " << i;
      if (expect > 0) {
        double dphi = std::atan2(s, c) - phi[d][i].item().toDouble();
        dphi = std::remainder(dphi, 2 * M_PI);
        EXPECT_NEAR(dphi, 0.0, 0.03) << d << " " << i;
      }
    }
}

TEST(SinusoidDictionary, FitsThroughANonlinearDecoderAndBeatsThePapersProcedure) {
  const Prior p = tiny_prior(true);
  SinusoidSpec spec;
  spec.harmonics = 6;
  spec.f0 = 0.4;
  const auto basis = sinusoid_basis(60, spec);
  auto a = torch::zeros({4, 6}), phi = torch::zeros({4, 6}), b = torch::zeros({4});
  a[0][0] = 0.8;  phi[0][0] = 0.3;
  a[2][3] = 0.4;  phi[2][3] = -0.5;
  torch::Tensor y;
  {
    torch::NoGradGuard ng;
    Vae v = p.vae;
    y = v->decode(sinusoid_trajectory(a, phi, b, basis));
  }
  const PoseMatrix Y = to_matrix(y);
  const auto fast = dictionary_fast(p, Y, spec, 0.02, 100);
  const auto paper = dictionary_paper(p, Y, spec, 0.02, 2000, 1e-3, 0);
  EXPECT_LT((fast.pose - Y).array().square().mean(), 1e-5);
  EXPECT_LE(fast.objective, paper.objective);
  // Ground truth objective: the true parameters' amplitudes only (zero residual).
  EXPECT_LT(fast.objective, 0.02 * 1.2 * 1.05 + 1e-3);
}

TEST(LatentInterpolation, AClipAlreadyAtTheKeyframesIsReturned) {
  const std::string dir = test::temp_dir("latent");
  Prior p = tiny_prior(false);
  p.save(dir + "/tiny.pt");
  MethodRegistry reg;
  register_learned_methods(reg);
  MethodContext ctx;
  ctx.prior = dir + "/tiny.pt";
  // z piecewise linear between keys at 0, 10, ..., 50 and the last frame 59.
  const int T = 60;
  const auto keys = keyframe_indices(T, 10);
  Eigen::MatrixXd kv = Eigen::MatrixXd::Random(static_cast<int>(keys.size()), 4);
  std::vector<double> kt(keys.begin(), keys.end()), times(T);
  for (int i = 0; i < T; ++i) times[i] = i;
  const Eigen::MatrixXd z = interpolate(kt, kv, times, InterpolationKind::Linear);
  const PoseMatrix y = p.decode(z);
  auto linear = reg.make(MethodSpec::parse("latent-interp-linear"), ctx);
  TrackInfo info;
  info.fps = 30;
  EXPECT_LT((linear->denoise(y, info) - y).cwiseAbs().maxCoeff(), 1e-5);
  // Cubic reproduces a clip whose latent track is cubic in time.
  Eigen::MatrixXd zc(T, 4);
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < 4; ++k) zc(t, k) = 1e-5 * (k + 1) * t * t * t - 1e-3 * t * t + 0.02 * t - 0.1 * k;
  const PoseMatrix yc = p.decode(zc);
  auto cubic = reg.make(MethodSpec::parse("latent-interp-cubic"), ctx);
  EXPECT_LT((cubic->denoise(yc, info) - yc).cwiseAbs().maxCoeff(), 1e-4);
  // A clip with another skeleton is refused before any data flows, naming the joint.
  EXPECT_EQ(linear->requirements().joints, (std::vector<std::string>{"a", "b", "c"}));
  const Motion other(Skeleton({{"root", -1, Vec3::Zero(), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}},
                                {"x", 0, Vec3(0, 1, 0), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}}},
                               {}),
                      30, 2);
  EXPECT_NE(linear->requirements().check(other.description()).find("no joint 'a'"), std::string::npos);
}
