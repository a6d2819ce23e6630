#include "mdn/nn/joint_graph.hpp"

#include <algorithm>
#include <stdexcept>

namespace mdn {

namespace {

// The figure's size whatever its frames' conventions: the longest chain of bone lengths from the
// first joint that branches (the hips; a chain above it only places the figure) to a leaf.
double figure_size(const Skeleton& sk) {
  int body = 0;
  for (auto kids = sk.children(0); kids.size() == 1; kids = sk.children(body)) body = kids.front();
  if (sk.children(body).empty()) body = 0;
  std::vector<double> reach(sk.num_joints(), -1.0);
  reach[body] = 0;
  double longest = 0;
  for (int j = body + 1; j < sk.num_joints(); ++j)
    if (reach[sk.parent(j)] >= 0) longest = std::max(longest, reach[j] = reach[sk.parent(j)] + sk.joint(j).offset.norm());
  for (const auto& e : sk.end_sites())
    if (reach[e.parent] >= 0) longest = std::max(longest, reach[e.parent] + e.offset.norm());
  return std::max(longest, 1e-9);
}

// The graph of K joints whose nearest parents are `parent` (K: none), at tree depths `depth`,
// with bone lengths and mean child lengths over the figure's size (0 where unknown).
JointGraph graph_of(const std::vector<int>& parent, const std::vector<int>& depth, const std::vector<double>& bone, const std::vector<double>& child_bone) {
  const int K = static_cast<int>(parent.size());
  std::vector<int> nchild(K, 0), subtree(K, 1);
  for (int k = 0; k < K; ++k)
    if (parent[k] < K) ++nchild[parent[k]];
  // Subtree sizes: a body joint counts in every body ancestor's subtree.
  for (int k = 0; k < K; ++k)
    for (int a = parent[k]; a < K; a = parent[a]) ++subtree[a];
  const int min_depth = *std::min_element(depth.begin(), depth.end()), max_depth = *std::max_element(depth.begin(), depth.end());
  JointGraph g;
  g.size = K;
  g.parent = torch::tensor(std::vector<int64_t>(parent.begin(), parent.end()), torch::kLong);
  g.child_scale = torch::zeros({K, 1});
  g.features = torch::zeros({K, JointGraph::kFeatures});
  auto C = g.child_scale.accessor<float, 2>();
  auto F = g.features.accessor<float, 2>();
  for (int k = 0; k < K; ++k) {
    C[k][0] = nchild[k] > 0 ? 1.0f / nchild[k] : 0.0f;
    F[k][0] = static_cast<float>(max_depth > min_depth ? double(depth[k] - min_depth) / (max_depth - min_depth) : 0.0);
    F[k][1] = static_cast<float>(nchild[k] / 3.0);
    F[k][2] = nchild[k] == 0 ? 1.0f : 0.0f;
    F[k][3] = parent[k] < K ? 1.0f : 0.0f;
    F[k][4] = static_cast<float>(bone[k]);
    F[k][5] = static_cast<float>(child_bone[k]);
    F[k][6] = static_cast<float>(double(subtree[k]) / K);
    if (nchild[k] == 0) g.leaves.push_back(k);
  }
  return g;
}

}  // namespace

JointGraph JointGraph::of(const Skeleton& sk, const std::vector<int>& body) {
  const int K = static_cast<int>(body.size());
  if (K == 0) throw std::invalid_argument("a joint graph needs at least one body joint");
  std::vector<int> slot(sk.num_joints(), -1);
  for (int k = 0; k < K; ++k) slot[body[k]] = k;
  std::vector<int> parent(K, K), depth(K, 0);
  for (int k = 0; k < K; ++k) {
    int a = sk.parent(body[k]);
    while (a >= 0 && slot[a] < 0) a = sk.parent(a);
    if (a >= 0) parent[k] = slot[a];
    int d = 0;
    for (int j = body[k]; sk.parent(j) >= 0; j = sk.parent(j)) ++d;
    depth[k] = d;
  }
  const double height = figure_size(sk);
  std::vector<double> bone(K), child_bone(K);
  for (int k = 0; k < K; ++k) {
    double child_len = 0;
    int n = 0;
    for (int c : sk.children(body[k])) {
      child_len += sk.joint(c).offset.norm();
      ++n;
    }
    for (const auto& e : sk.end_sites())
      if (e.parent == body[k]) {
        child_len += e.offset.norm();
        ++n;
      }
    bone[k] = sk.joint(body[k]).offset.norm() / height;
    child_bone[k] = n ? child_len / n / height : 0.0;
  }
  return graph_of(parent, depth, bone, child_bone);
}

JointGraph JointGraph::of(const KeypointLayout& layout) {
  const int K = layout.num_points();
  if (K == 0) throw std::invalid_argument("a joint graph needs at least one point");
  std::vector<int> parent(K, K), depth(K, 0);
  for (const auto& [a, b] : layout.bones())
    if (parent[b] == K && a != b) parent[b] = a;
  for (int k = 0; k < K; ++k) {  // depth along the parents; a cycle in a malformed tree is cut
    int d = 0;
    for (int a = parent[k]; a < K && d <= K; a = parent[a]) ++d;
    if (d > K) parent[k] = K, d = 0;
    depth[k] = d;
  }
  return graph_of(parent, depth, std::vector<double>(K, 0.0), std::vector<double>(K, 0.0));
}

}  // namespace mdn
