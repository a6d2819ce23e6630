// The camera of the 2D keypoint tables against what a pinhole camera must do: the mean position
// lands on the principal point, a point a metre above it f / distance px higher, a point nearer
// the camera's right to the right; a shared clip's projection agrees with numpy's, computed from
// the camera's position and axes; and the 2D protocol's noisy rows have the pixel error the noise,
// imaged at the camera's scale, must give.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>

#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/data/dataset.hpp"
#include "mdn/denoise/registry.hpp"
#include "mdn/eval/camera_projection.hpp"
#include "mdn/eval/keypoint_protocol.hpp"
#include "mdn/eval/keypoints_from_motion.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

TEST(CameraProjection, PlacesPointsAsAPinholeCameraDoes) {
  // Three points of a 17-point track, Y up: two at the mean height, one a metre above the mean.
  Keypoints w(named_layout("h36m-17", 3), 30, 1);
  for (int k = 0; k < 17; ++k) w.point(0, k)[0] = w.point(0, k)[1] = w.point(0, k)[2] = std::nan("");
  const double pts[3][3] = {{0, 0, 0}, {0, 3000, 0}, {300, -3000, 0}};
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 3; ++d) w.point(0, k)[d] = pts[k][d];  // mean (100, 0, 0)
  UpAxis up;  // Y
  PinholeCamera cam;
  cam.azimuth_rad = M_PI / 2;  // the camera stands on the +Z side of the mean, looking down -Z
  const Keypoints p = project_to_camera(w, up, cam);
  ASSERT_EQ(p.dims(), 2);
  EXPECT_TRUE(p.missing(0, 5));
  // Looking down -Z with Y up (right-handed), the camera's right is +X: the point at x = 0, 100 mm
  // on the -X side of the mean, lies left of the image centre.
  EXPECT_NEAR(p.point(0, 0)[0], cam.cx - cam.focal_px * 100 / cam.distance_mm, 1e-9);
  EXPECT_NEAR(p.point(0, 0)[1], cam.cy, 1e-9);
  EXPECT_NEAR(p.point(0, 1)[1], cam.cy - cam.focal_px * 3000 / cam.distance_mm, 1e-9) << "3 m up: 687 px higher at 5 m";
  EXPECT_NEAR(p.point(0, 2)[0], cam.cx + cam.focal_px * 200 / cam.distance_mm, 1e-9);
  EXPECT_NEAR(cam.pixels_per_mm(), 0.229, 1e-12);
  EXPECT_THROW(project_to_camera(p, up, cam), std::invalid_argument);
}

TEST(CameraProjection, AgreesWithNumpyOnASharedClip) {
  MDN_REQUIRE_DATA(data);
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const auto clips = load_clips({ClipRef{data + "/cmu/02/02_01.bvh", "02", Split::Test}}, DatasetOptions{});
  const Keypoints world = keypoints_from_motion(clips.at(0).motion, "coco-17").slice(0, 60);
  PinholeCamera cam;
  cam.azimuth_rad = 2.1;
  cam.distance_mm = 4200;
  UpAxis up;  // the cgspeed clips are Y up
  const Keypoints img = project_to_camera(world, up, cam);
  const std::string d = temp_dir("camera_numpy");
  {
    std::ofstream f(d + "/in.txt");
    f << std::setprecision(17);
    for (int t = 0; t < 60; ++t)
      for (int k = 0; k < 17; ++k) f << world.point(t, k)[0] << " " << world.point(t, k)[1] << " " << world.point(t, k)[2] << "\n";
  }
  write_text(d + "/ref.py", R"PY(
import sys, numpy as np
X = np.loadtxt(sys.argv[1])
f, cx, cy, D, az = 1145.0, 500.0, 500.0, 4200.0, 2.1
m = X.mean(axis=0)
# The camera stands D from the mean, horizontally, at azimuth az from +X towards +Z (Y up) ...
eye = m + D * np.array([np.cos(az), 0.0, np.sin(az)])
# ... and its rotation is the look-at matrix: rows right, up, forward.
fwd = (m - eye) / np.linalg.norm(m - eye)
right = np.cross(fwd, [0.0, 1.0, 0.0]); right /= np.linalg.norm(right)
upc = np.cross(right, fwd)
C = (X - eye) @ np.stack([right, upc, fwd]).T
uv = np.stack([cx + f * C[:, 0] / C[:, 2], cy - f * C[:, 1] / C[:, 2]], axis=1)
np.savetxt(sys.argv[2], uv, fmt="%.12f")
)PY");
  const RunResult r = run_shell("/usr/bin/python3 " + d + "/ref.py " + d + "/in.txt " + d + "/out.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(d + "/out.txt");
  double worst = 0;
  for (int t = 0; t < 60; ++t)
    for (int k = 0; k < 17; ++k) {
      double u = 0, v = 0;
      in >> u >> v;
      worst = std::max({worst, std::abs(u - img.point(t, k)[0]), std::abs(v - img.point(t, k)[1])});
    }
  EXPECT_LT(worst, 1e-6) << "px";
}

TEST(CameraProjection, TheTwoDimensionalProtocolImagesTheNoise) {
  MDN_REQUIRE_DATA(data);
  const MethodRegistry registry = classical_registry();
  KeypointEvalOptions o;
  o.data = small_cmu_data(data);
  o.layout = "h36m-17";
  o.methods = {"noisy", "gaussian:sigma=1.5"};
  o.noise = keypoint_noise_preset("gaussian");
  o.noise.sigma = 10;  // mm at the subject
  o.windows = 20;
  o.dims = 2;
  o.registry = &registry;
  o.quiet = true;
  const KeypointTable t = run_keypoint_evaluation(o);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.unit, "px");
  // i.i.d. N(0, s) per pixel coordinate has a mean distance of s sqrt(pi / 2); s = 10 mm x 0.229.
  const double expected = 10 * o.camera.pixels_per_mm() * std::sqrt(M_PI / 2);
  EXPECT_NEAR(t.rows[0].metrics.mpjpe, expected, 0.05 * expected);
  EXPECT_LT(t.rows[1].metrics.mpjpe, t.rows[0].metrics.mpjpe);
  EXPECT_NE(keypoint_markdown(t).find("MPJPE px"), std::string::npos);
}
