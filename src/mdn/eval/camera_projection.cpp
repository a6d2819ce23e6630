#include "mdn/eval/camera_projection.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Core>

#include "mdn/core/keypoint_layouts.hpp"

namespace mdn {

Keypoints project_to_camera(const Keypoints& world, const UpAxis& up, const PinholeCamera& camera) {
  if (world.dims() != 3) throw std::invalid_argument("project_to_camera: the track is not 3D");
  const int T = world.num_frames(), P = world.num_points();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  long seen = 0;
  for (int f = 0; f < T; ++f)
    for (int k = 0; k < P; ++k)
      if (!world.missing(f, k)) mean += Eigen::Map<const Eigen::Vector3d>(world.point(f, k)), ++seen;
  if (seen == 0) throw std::invalid_argument("project_to_camera: no point is seen");
  mean /= static_cast<double>(seen);

  // The camera's frame in world axes: forward from the camera to the mean, right, and up.
  Eigen::Vector3d upv = Eigen::Vector3d::Zero(), h0 = Eigen::Vector3d::Zero(), h1 = Eigen::Vector3d::Zero();
  upv[up.axis] = up.sign;
  h0[up.h0()] = 1;
  h1[up.h1()] = 1;
  const Eigen::Vector3d towards_camera = std::cos(camera.azimuth_rad) * h0 + std::sin(camera.azimuth_rad) * h1;
  const Eigen::Vector3d eye = mean + camera.distance_mm * towards_camera;
  const Eigen::Vector3d forward = -towards_camera;
  const Eigen::Vector3d right = forward.cross(upv);

  const KeypointLayout& l = world.layout();  // the same points and bones, in 2D (any layout, named or not)
  Keypoints out(std::make_shared<const KeypointLayout>(l.name(), l.point_names(), 2, l.bones()), world.fps(), T, world.has_confidence());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int f = 0; f < T; ++f)
    for (int k = 0; k < P; ++k) {
      double* uv = out.point(f, k);
      if (world.has_confidence()) out.set_confidence(f, k, world.confidence(f, k));
      if (world.missing(f, k)) {
        uv[0] = uv[1] = nan;
        continue;
      }
      const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(world.point(f, k)) - eye;
      const double z = d.dot(forward);
      uv[0] = camera.cx + camera.focal_px * d.dot(right) / z;
      uv[1] = camera.cy - camera.focal_px * d.dot(upv) / z;
    }
  return out;
}

}  // namespace mdn
