// What a clip holds, without its frames: the kind of motion, what it lives on, and its frame rate.
// Public header (include/mdn/mdn.hpp).
//
// Contract. A clip is one of two kinds, both stored frame-major (frames x items x values,
// row-major, as numpy and the file formats have it):
//  - rotations on a skeleton: per frame and joint a local rotation and a local translation
//    (core/motion.hpp); the skeleton gives the tree, rest offsets and channel layout;
//  - keypoints in a layout: per frame and point a 2D or 3D position and, optionally, a confidence
//    in [0, 1] (core/keypoints.hpp); the layout gives names, dimension and an optional bone tree.
// The description is what a method checks before any data flows (denoise/requirements.hpp).
// Frame rates are finite and positive everywhere: `check_fps` is the one test of that.
#pragma once

#include <memory>
#include <string>

namespace mdn {

class Skeleton;
class KeypointLayout;

enum class ClipKind { Rotations, Keypoints };
std::string clip_kind_name(ClipKind k);  // "rotations" | "keypoints"

struct ClipDescription {
  ClipKind kind = ClipKind::Rotations;
  double fps = 30.0;
  std::shared_ptr<const Skeleton> skeleton;     // rotations
  std::shared_ptr<const KeypointLayout> layout;  // keypoints
  bool confidence = false;                       // keypoints: a confidence per point and frame

  /// Joints (rotations) or points (keypoints).
  int items() const;
  /// One line: "rotations on a 43-joint skeleton at 120 fps", "2D keypoints in coco-17 at 60 fps".
  std::string summary() const;
};

/// std::invalid_argument unless `fps` is finite and positive; `what` names the value in the message.
double check_fps(double fps, const std::string& what = "frame rate");
/// Whether two frame rates are the same rate as files write them: within 1e-5 of each other,
/// relatively (BVH frame times carry 6 or 7 digits: "0.0333333" is 30.00003 fps).
bool same_fps(double a, double b);

}  // namespace mdn
