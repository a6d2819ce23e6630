#include "mdn/denoise/default_method.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mdn/data/pose_vector.hpp"

namespace mdn {

const char* const kBestClassicalMethod = "laplacian:lambda=0.5";

std::string not_humanoid_reason(const Skeleton& sk, const std::vector<int>& body) {
  if (body.size() < 8) return std::to_string(body.size()) + " moving joint" + (body.size() == 1 ? "" : "s") + " where a human figure has at least 8";
  int leaves = 0, deepest = 0;
  std::vector<int> depth(sk.num_joints(), 0);
  for (int j = 1; j < sk.num_joints(); ++j) depth[j] = depth[sk.parent(j)] + 1;
  for (int j = 0; j < sk.num_joints(); ++j)
    if (sk.children(j).empty()) {
      ++leaves;
      deepest = std::max(deepest, depth[j]);
    }
  if (leaves < 4) return std::to_string(leaves) + " limb ends where a human figure has head, hands and feet";
  if (deepest < 3) return "limbs at most " + std::to_string(deepest) + " joints deep";
  return {};
}

DefaultChoice choose_default_method(const MethodRegistry& registry, const Clip& clip) {
  if (clip.kind() != ClipKind::Rotations) {
    const std::string gaussian = fmt::format("gaussian:sigma={:g}", 1.75 * clip.fps() / 30.0);
    if (!registry.available("mdn-keypoints"))
      return {gaussian, "a Gaussian of 0.058 s, the rotation tables' best on validation at 30 fps: the keypoint model is not installed"};
    const std::string layout = clip.keypoints().layout().name();
    const auto model = registry.make("mdn-keypoints");
    const auto& measured = model->requirements().default_layouts;
    if (std::find(measured.begin(), measured.end(), layout) == measured.end())
      return {gaussian, "a Gaussian of 0.058 s: the keypoint model was not measured on the " + layout + " layout (--method mdn-keypoints runs it)"};
    if (clip.num_frames() < kMinModelFrames)
      return {gaussian, fmt::format("a Gaussian of 0.058 s: {} frames are too few for the keypoint model", clip.num_frames())};
    return {"mdn-keypoints", "the learned keypoint model, measured on the " + layout + " layout"};
  }
  const Motion& m = clip.motion();
  if (registry.available("mdn-denoiser") && registry.make("mdn-denoiser")->requirements().check(clip.description()).empty())
    return {"mdn-denoiser", "the CMU-skeleton model: the clip has its joints"};
  if (registry.available("mdn-agnostic")) {
    const auto agnostic = registry.make("mdn-agnostic");
    const double rate = agnostic->requirements().run_fps(m.fps());
    const int frames = static_cast<int>(std::floor(m.num_frames() * rate / m.fps()));
    const std::string why = not_humanoid_reason(m.skeleton(), default_body_joints(m));
    if (!why.empty()) return {kBestClassicalMethod, "the best classical filter: not a human figure to the learned models, " + why};
    if (frames < kMinModelFrames)
      return {kBestClassicalMethod, "the best classical filter: " + std::to_string(m.num_frames()) + " frames are too few for the learned models"};
    return {"mdn-agnostic", "the skeleton-agnostic model: a skeleton the CMU model does not know"};
  }
  return {kBestClassicalMethod, "the best classical filter: no learned model is shipped for this skeleton"};
}

}  // namespace mdn
