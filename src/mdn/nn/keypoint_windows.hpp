// Keypoint windows as the skeleton-agnostic network (nn/agnostic_net.hpp) reads them: the same
// network, weights and blocks serve rotations on any skeleton and keypoints in any layout.
//
// Contract. A window is T x (K D) coordinates (D 2 or 3, frame-major as core/keypoints.hpp, no
// NaN: missing points filled before, as the clip driver fills them). A 2D window is read as 3D
// points in the plane z = 0. Each window is put in its own frame, so that the network depends on
// neither the producer's units, its axes, where the subject stands nor the layout's order:
//  - the origin is the mean of every point over the window, the unit its scale: the root mean
//    square distance of the points from their frame's centroid (a body's size, whatever the
//    units: mm, m or pixels);
//  - the axes are the principal axes of the points about their frames' centroids (signs by the
//    third moment, right-handed): turning the input by any rotation turns the output with it;
//  - z [B, T, K, 3] are the coordinates in that frame, `spread` [B, K, 3] each point's standard
//    deviation along the axes over the window, and `features` [B, K, kFeatures] the layout
//    graph's (JointGraph::of(layout)) with its two length features measured on the window: each
//    point's median distance to its parent, and to its children, over the scale.
// `keypoints_from_canonical` maps network coordinates back to the windows' own (T x K D, the
// third coordinate of a 2D window dropped); `canonical_coordinates` expresses other windows of the
// same shape (the clean ones, in training) in the frames of `c`.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "mdn/filters/track.hpp"
#include "mdn/nn/agnostic_net.hpp"
#include "mdn/nn/joint_graph.hpp"

namespace mdn {

struct KeypointFrames {
  CanonicalWindows windows;  // z, spread, features (mean and axes unused)
  torch::Tensor origin;      // [B, 3]
  torch::Tensor axes;        // [B, 3, 3] columns
  torch::Tensor scale;       // [B]
  int dims = 3;
};

KeypointFrames canonical_keypoints(const std::vector<Track>& windows, int dims, const JointGraph& graph);
torch::Tensor canonical_coordinates(const KeypointFrames& c, const std::vector<Track>& windows);
std::vector<Track> keypoints_from_canonical(const KeypointFrames& c, const torch::Tensor& z);

}  // namespace mdn
