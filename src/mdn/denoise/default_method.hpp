// The method `mdn denoise IN OUT` uses when none is named: the best shipped one that can serve the
// clip, so that the default never turns a user away. Public header (include/mdn/mdn.hpp).
//
// Contract. In order:
//  1. "mdn-denoiser", the CMU-specific ensemble, when its model is in the registry's folder and
//     the clip's skeleton has its joints (it beats everything on that skeleton);
//  2. "mdn-agnostic", the skeleton-agnostic model, when its model is there and the clip looks like
//     a human figure (`not_humanoid_reason` is empty) with at least `kMinModelFrames` frames at
//     the model's rate;
//  3. otherwise the best classical filter, "laplacian:lambda=0.5";
//  keypoint clips: "mdn-keypoints", the learned keypoint model (2D or 3D), when its model is
//  there, the clip's layout is one it was measured on against the classical filters
//  (`default_layouts`, from its sidecar: h36m-17, which it was trained on, and coco-17, which it
//  never saw; a layout without ground truth to measure on, such as OpenPose's, is not) and the
//  clip has at least `kMinModelFrames` frames; otherwise the Gaussian the
//  rotation tables chose on validation, 1.75 frames at 30 fps, scaled to the clip's rate
//  ("gaussian:sigma=3.5" at 60 fps): unlike the Laplacian-L1's lambda it does not depend on the
//  coordinates' unit (pixels, metres, millimetres).
// `reason` says which rule chose it, in words, for the command's one-line summary.
#pragma once

#include <string>
#include <vector>

#include "mdn/core/clip.hpp"
#include "mdn/denoise/registry.hpp"

namespace mdn {

constexpr int kMinModelFrames = 10;
extern const char* const kBestClassicalMethod;

struct DefaultChoice {
  std::string method;
  std::string reason;
};

DefaultChoice choose_default_method(const MethodRegistry& registry, const Clip& clip);

/// Empty when the skeleton and its moving joints `body` look like a human figure: at least 8 body
/// joints, at least 4 leaves (head, hands, feet) and chains at least 3 joints deep below the
/// branching point; otherwise the first rule that fails, in words.
std::string not_humanoid_reason(const Skeleton& skeleton, const std::vector<int>& body);

}  // namespace mdn
