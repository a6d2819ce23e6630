// 2D keypoint tracks made from 3D ones, as a video camera sees them: what `mdn eval --keypoints
// LAYOUT --keypoint-dims 2` measures 2D denoisers on, in pixels.
//
// Contract. A pinhole camera with focal length `focal_px` and principal point (cx, cy), no
// distortion, its optical axis horizontal. It stands `distance_mm` from the track's mean position
// (over every seen point and frame) in the horizontal direction at `azimuth_rad` about the up
// axis (0: along the first horizontal axis, feet/foot_rig.hpp's h0), at the height of that mean,
// and looks at it. Image x runs to the camera's right, image y down (as OpenPose and MMPose write
// them): for a point at (X, Y, Z) in the camera's frame (X right, Y up, Z forward),
// u = cx + f X / Z, v = cy - f Y / Z. Missing points stay missing; confidences are kept. The
// result has the layout of the same name in 2D (core/keypoint_layouts.hpp).
// `pixels_per_mm` is f / distance: the image scale at the mean position, by which a noise given
// in mm for 3D becomes the same noise in pixels. The defaults are Human3.6M's cameras: f about
// 1145 px on 1000 x 1000 images, the subject about 5 m away.
#pragma once

#include "mdn/core/keypoints.hpp"
#include "mdn/feet/foot_rig.hpp"

namespace mdn {

struct PinholeCamera {
  double focal_px = 1145;
  double cx = 500, cy = 500;
  double distance_mm = 5000;
  double azimuth_rad = 0;
  double pixels_per_mm() const { return focal_px / distance_mm; }
};

/// `world` in mm, 3D, with `up` its vertical axis. std::invalid_argument for a 2D track or one
/// with no seen point.
Keypoints project_to_camera(const Keypoints& world, const UpAxis& up, const PinholeCamera& camera);

}  // namespace mdn
