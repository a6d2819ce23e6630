// The skeleton-agnostic denoiser (nn/agnostic_net.hpp, nn/agnostic_model.hpp): a fresh network
// returns its input, or with a Gaussian base that filter; re-expressing every joint's local frame by a fixed rotation (another
// exporter's convention) changes the estimate by exactly the same re-expression; the joints'
// order does not matter; a model survives a save and load.
#include <gtest/gtest.h>

#include <random>

#include "mdn/filters/gaussian_filter.hpp"
#include "mdn/nn/agnostic_model.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

AgnosticModel random_model(int seed) {
  torch::manual_seed(seed);
  AgnosticNetConfig c;
  c.hidden = 16;
  c.blocks = 2;
  c.window = 30;
  AgnosticModel m;
  m.net = AgnosticNet(c);
  torch::NoGradGuard ng;
  for (auto& p : m.net->parameters()) p.add_(0.2 * torch::randn_like(p));  // the read-out starts at zero: make it act
  m.net->eval();
  m.sidecar = {{"kind", "mdn-denoiser"}, {"format_version", 2}, {"agnostic", true}, {"config", c.to_json()}, {"inference", {{"tta", false}}}};
  return m;
}

// A smooth, noisy motion of the chain's three rotating joints, frames x 9, each joint moving
// mostly about one axis (as joints do: the principal axes of its window are well defined).
PoseMatrix motion(int T, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 0.02);
  const double amplitude[3] = {0.8, 0.3, 0.1};
  PoseMatrix x(T, 9);
  for (int t = 0; t < T; ++t)
    for (int d = 0; d < 9; ++d) x(t, d) = 0.2 * d + amplitude[(d + d / 3) % 3] * std::sin(0.09 * t * (1 + d % 3) + d) + n(rng);
  return x;
}

// An untrained network over windows of 20 frames (its read-out starts at zero).
AgnosticModel fresh_model(double base_sigma) {
  AgnosticNetConfig c;
  c.hidden = 8;
  c.blocks = 1;
  c.window = 20;
  c.base_sigma = base_sigma;
  AgnosticModel m;
  m.net = AgnosticNet(c);
  m.net->eval();
  return m;
}

Quat q_of(const PoseMatrix& p, int t, int k) { return axis_angle_to_quat(p.block<1, 3>(t, 3 * k).transpose()); }

}  // namespace

TEST(AgnosticNet, AFreshNetworkReturnsItsInput) {
  const AgnosticModel m = fresh_model(0.0);
  const PoseMatrix x = motion(50, 1);
  const PoseMatrix y = m.denoise(x, chain_skeleton(), {1, 2, 3});
  EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 2e-5);
}

TEST(AgnosticNet, AFreshNetworkWithAGaussianBaseIsThatFilter) {
  // Each joint turning about one fixed axis: relative to its mean rotation the window is that
  // angle along that axis, so the Gaussian base over one window is the Gaussian filter of the angle.
  const AgnosticModel m = fresh_model(1.0);
  const Vec3 axes[3] = {Vec3(1, 2, 2).normalized(), Vec3(0, 0, 1), Vec3(3, -4, 0).normalized()};
  PoseMatrix x(20, 9);
  Track angle(20, 3);
  for (int t = 0; t < 20; ++t)
    for (int k = 0; k < 3; ++k) {
      angle(t, k) = 0.3 * k + 0.5 * std::sin(0.3 * t + k) + 0.05 * ((t * 7 + k) % 5 - 2);
      x.block<1, 3>(t, 3 * k) = (angle(t, k) * axes[k]).transpose();
    }
  const Track expect = gaussian_filter(angle, 1.0);
  const PoseMatrix y = m.denoise(x, chain_skeleton(), {1, 2, 3});
  for (int t = 0; t < 20; ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((y.block<1, 3>(t, 3 * k).transpose() - expect(t, k) * axes[k]).norm(), 2e-5) << "frame " << t << " joint " << k;
}

TEST(AgnosticNet, AnotherLocalFrameConventionGivesTheSameMotion) {
  const AgnosticModel m = random_model(3);
  const Skeleton sk = chain_skeleton();
  const std::vector<int> body = {1, 2, 3};
  // One window (no cross-fade, whose blend of axis-angle vectors is not itself frame-free).
  const PoseMatrix x = motion(m.config().window, 2);
  const PoseMatrix y = m.denoise(x, sk, body);
  ASSERT_GT((y - x).cwiseAbs().maxCoeff(), 1e-3);  // the network does something
  // Each joint's frame turned by a fixed rotation B_j (the root's kept): local rotations become
  // B_parent^-1 R B_j and offsets B_parent^-1 o, which is the same motion of the same figure.
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1.2);
  std::vector<Quat> B(4, Quat::Identity());
  for (int j = 1; j < 4; ++j) B[j] = axis_angle_to_quat(Vec3(n(rng), n(rng), n(rng)));
  std::vector<Joint> joints = sk.joints();
  for (int j = 1; j < 4; ++j) joints[j].offset = B[sk.parent(j)].conjugate() * joints[j].offset;
  std::vector<EndSite> ends = sk.end_sites();
  for (auto& e : ends) e.offset = B[e.parent].conjugate() * e.offset;
  const Skeleton turned(joints, ends, sk.unit_mm());
  PoseMatrix xt(x.rows(), 9);
  for (int t = 0; t < x.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int j = body[k];
      xt.block<1, 3>(t, 3 * k) = quat_to_axis_angle(B[sk.parent(j)].conjugate() * q_of(x, t, k) * B[j]).transpose();
    }
  make_axis_angle_continuous(xt);
  const PoseMatrix yt = m.denoise(xt, turned, body);
  double worst = 0;
  for (int t = 0; t < x.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int j = body[k];
      const Quat expect = B[sk.parent(j)].conjugate() * q_of(y, t, k) * B[j];
      worst = std::max(worst, rotation_angle_between(expect, q_of(yt, t, k)));
    }
  EXPECT_LT(worst, 1e-4);
}

TEST(AgnosticNet, TheOrderOfTheJointsDoesNotMatter) {
  const AgnosticModel m = random_model(4);
  const Skeleton sk = chain_skeleton();
  const PoseMatrix x = motion(45, 3);
  const PoseMatrix y = m.denoise(x, sk, {1, 2, 3});
  PoseMatrix xp(x.rows(), 9);
  const std::vector<int> order = {2, 0, 1};  // body joints 3, 1, 2
  for (int k = 0; k < 3; ++k) xp.middleCols(3 * k, 3) = x.middleCols(3 * order[k], 3);
  const PoseMatrix yp = m.denoise(xp, sk, {3, 1, 2});
  for (int k = 0; k < 3; ++k) EXPECT_LT((yp.middleCols(3 * k, 3) - y.middleCols(3 * order[k], 3)).cwiseAbs().maxCoeff(), 1e-5) << k;
}

TEST(AgnosticNet, AModelSurvivesSaveAndLoad) {
  const std::string dir = temp_dir("agnostic");
  const AgnosticModel m = random_model(5);
  m.save(dir + "/any.pt");
  EXPECT_TRUE(AgnosticModel::is_agnostic(dir + "/any.pt"));
  const AgnosticModel back = AgnosticModel::load(dir + "/any.pt");
  const PoseMatrix x = motion(40, 4);
  EXPECT_LT((back.denoise(x, chain_skeleton(), {1, 2, 3}) - m.denoise(x, chain_skeleton(), {1, 2, 3})).cwiseAbs().maxCoeff(), 1e-12);
}
