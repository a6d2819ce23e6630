// The skeleton-agnostic network over keypoint windows (nn/keypoint_windows.hpp, the keypoint path
// of nn/agnostic_model.hpp): each window's own frame maps back to the input exactly; a trained-
// like (random) network's estimate turns, moves and scales with its input (units, axes, where the
// subject stands do not matter), does not depend on the order of the layout's points, and reads
// 2D tracks as well; the graph of a layout follows its bones.
#include <gtest/gtest.h>

#include <random>

#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/nn/agnostic_model.hpp"
#include "mdn/nn/keypoint_windows.hpp"
#include "mdn/core/rotation.hpp"

using namespace mdn;

namespace {

AgnosticModel random_keypoint_model(int seed, int window) {
  torch::manual_seed(seed);
  AgnosticNetConfig c;
  c.hidden = 16;
  c.blocks = 2;
  c.window = window;
  c.base_sigma = 1.0;
  AgnosticModel m;
  m.net = AgnosticNet(c);
  torch::NoGradGuard ng;
  for (auto& p : m.net->parameters()) p.add_(0.2 * torch::randn_like(p));  // the read-out starts at zero: make it act
  m.net->eval();
  m.keypoints = true;
  return m;
}

// A walking-like figure of the layout's points: each point at its own place (mm), swinging.
Track figure(const KeypointLayout& layout, int T, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 8);
  const int P = layout.num_points(), D = layout.dims();
  Track x(T, P * D);
  for (int t = 0; t < T; ++t)
    for (int p = 0; p < P; ++p)
      for (int d = 0; d < D; ++d)
        x(t, p * D + d) = 300 * std::sin(1.7 * p + 2.1 * d) + (d == 1 ? 900 - 50 * p : 0) + 60 * std::sin(0.15 * t * (1 + p % 3) + p + d) + 4 * t + n(rng);
  return x;
}

}  // namespace

TEST(KeypointWindows, TheirOwnFrameMapsBackToTheInput) {
  for (const int dims : {3, 2}) {
    const auto layout = named_layout("h36m-17", dims);
    const JointGraph g = JointGraph::of(*layout);
    const std::vector<Track> ws = {figure(*layout, 30, 1), figure(*layout, 30, 2)};
    const KeypointFrames c = canonical_keypoints(ws, dims, g);
    const std::vector<Track> back = keypoints_from_canonical(c, c.windows.z);
    for (size_t i = 0; i < ws.size(); ++i) EXPECT_LT((back[i] - ws[i]).cwiseAbs().maxCoeff(), 2e-3) << dims << "D window " << i;  // mm, float32
    // The unit is the figure's size: the coordinates are of order one whatever the input's unit.
    EXPECT_NEAR(c.windows.z.pow(2).sum(-1).mean().item<double>(), 1.0, 0.5);
    EXPECT_TRUE(torch::allclose(canonical_coordinates(c, ws), c.windows.z, 1e-5, 1e-5));
  }
}

TEST(KeypointWindows, TheLayoutGraphFollowsItsBones) {
  const JointGraph g = JointGraph::of(*named_layout("h36m-17", 3));
  ASSERT_EQ(g.size, 17);
  EXPECT_EQ(g.parent[0].item<int64_t>(), 17);  // the pelvis: the root
  EXPECT_EQ(g.parent[3].item<int64_t>(), 2);   // right ankle <- right knee
  EXPECT_EQ(g.parent[11].item<int64_t>(), 8);  // left shoulder <- thorax
  EXPECT_FLOAT_EQ(g.child_scale[8][0].item<float>(), 1.0f / 3);  // thorax: neck and two shoulders
  EXPECT_EQ(g.leaves, (std::vector<int>{3, 6, 10, 13, 16}));
}

TEST(KeypointModel, ItsEstimateTurnsMovesAndScalesWithItsInput) {
  const AgnosticModel m = random_keypoint_model(3, 30);
  const auto layout = named_layout("h36m-17", 3);
  const Track x = figure(*layout, 30, 4);  // one window: no cross-fade
  const Track y = m.denoise_keypoints(x, *layout);
  ASSERT_GT((y - x).cwiseAbs().maxCoeff(), 1.0);  // the network does something (mm)
  // Metres instead of mm, another camera's axes, the subject elsewhere.
  const Mat3 R = axis_angle_to_quat(Vec3(0.4, -1.1, 2.0)).toRotationMatrix();
  const Vec3 shift(1200, -300, 4500);
  const double unit = 0.001;
  const auto moved = [&](const Track& a) {
    Track b(a.rows(), a.cols());
    for (Eigen::Index t = 0; t < a.rows(); ++t)
      for (int p = 0; p < 17; ++p) b.block<1, 3>(t, 3 * p) = (unit * (R * a.block<1, 3>(t, 3 * p).transpose() + shift)).transpose();
    return b;
  };
  const Track ym = m.denoise_keypoints(moved(x), *layout);
  EXPECT_LT((ym - moved(y)).cwiseAbs().maxCoeff() / unit, 0.05);  // mm
}

TEST(KeypointModel, TheOrderOfThePointsDoesNotMatter) {
  const AgnosticModel m = random_keypoint_model(5, 30);
  const auto layout = named_layout("h36m-17", 3);
  const Track x = figure(*layout, 50, 6);  // two cross-faded windows
  const Track y = m.denoise_keypoints(x, *layout);
  // The same points listed in another order, the bones renumbered with them.
  std::vector<int> order(17);
  for (int i = 0; i < 17; ++i) order[i] = (i * 5 + 3) % 17;  // new index i holds old point order[i]
  std::vector<int> where(17);
  for (int i = 0; i < 17; ++i) where[order[i]] = i;
  std::vector<std::string> names(17);
  for (int i = 0; i < 17; ++i) names[i] = layout->point_names()[order[i]];
  std::vector<std::pair<int, int>> bones;
  for (const auto& [a, b] : layout->bones()) bones.push_back({where[a], where[b]});
  const KeypointLayout shuffled("custom", names, 3, bones);
  Track xs(x.rows(), x.cols());
  for (int i = 0; i < 17; ++i) xs.middleCols(3 * i, 3) = x.middleCols(3 * order[i], 3);
  const Track ys = m.denoise_keypoints(xs, shuffled);
  for (int i = 0; i < 17; ++i) EXPECT_LT((ys.middleCols(3 * i, 3) - y.middleCols(3 * order[i], 3)).cwiseAbs().maxCoeff(), 0.01) << i;
}

TEST(KeypointModel, ItReads2DTracksAndTurnsThemInTheImagePlane) {
  const AgnosticModel m = random_keypoint_model(7, 30);
  const auto layout = named_layout("coco-17", 2);
  const Track x = figure(*layout, 30, 8);
  const Track y = m.denoise_keypoints(x, *layout);
  ASSERT_EQ(y.cols(), 34);
  ASSERT_GT((y - x).cwiseAbs().maxCoeff(), 0.5);
  const double a = 0.7;
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  const auto turned = [&](const Track& v) {
    Track b(v.rows(), v.cols());
    for (Eigen::Index t = 0; t < v.rows(); ++t)
      for (int p = 0; p < 17; ++p) b.block<1, 2>(t, 2 * p) = (R * v.block<1, 2>(t, 2 * p).transpose() + Eigen::Vector2d(640, 360)).transpose();
    return b;
  };
  EXPECT_LT((m.denoise_keypoints(turned(x), *layout) - turned(y)).cwiseAbs().maxCoeff(), 0.05);
}
