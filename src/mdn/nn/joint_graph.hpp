// The body joints of a skeleton as a graph the skeleton-agnostic denoiser runs over: for each
// body joint, its nearest ancestor among the body joints, its body children, and a few
// descriptors that do not depend on names, order or local-frame conventions.
//
// Contract. Joint k of the graph is `body_joints[k]` of the skeleton. `parent[k]` is the graph
// index of its nearest body ancestor, or K (the index of a zero row) when it has none.
// `child_scale` [K, 1] is 1 / (number of its body children), 0 for a leaf: the children's mean
// is the sum of rows scattered to their parents (index_add over `parent`) times it.
// `features` [K, kFeatures]: tree depth over the deepest body joint's, number of body children / 3,
// leaf, has a body parent, bone length (its rest offset) over the figure's size, mean length of its
// children's offsets over the figure's size, size of its body subtree over K. The figure's size is
// the longest chain of bone lengths from the first joint that branches to a leaf: unlike the rest
// pose's extent, it does not change when an exporter turns the joints' frames.
// `of(layout)` is the same graph over a keypoint layout's bone tree (each bone's first point the
// parent; points in no bone stand alone): a layout carries no rest offsets, so its two length
// features are 0 here, and the keypoint windows measure them on each window instead
// (nn/keypoint_windows.hpp).
#pragma once

#include <torch/torch.h>

#include <vector>

#include "mdn/core/keypoint_layout.hpp"
#include "mdn/core/skeleton.hpp"

namespace mdn {

struct JointGraph {
  static constexpr int kFeatures = 7;
  int size = 0;
  torch::Tensor parent;    // [K] long
  torch::Tensor child_scale;  // [K, 1] float
  torch::Tensor features;  // [K, kFeatures] float
  std::vector<int> leaves;  // graph indices of the leaf joints

  static JointGraph of(const Skeleton& skeleton, const std::vector<int>& body_joints);
  static JointGraph of(const KeypointLayout& layout);
};

}  // namespace mdn
