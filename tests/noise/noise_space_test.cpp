// Noise on rotations (noise/noise_model.hpp): R exp([e]x) gives every joint the same rotation
// error whatever rest rotation its frame carries, where adding to the axis-angle vector does not;
// the default space follows the skeleton's frames.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mdn/eval/metrics.hpp"
#include "mdn/noise/noise_model.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

// Squared geodesic angle between clean and noisy, averaged (expected 3 sigma^2 for isotropic noise).
double mean_squared_angle(const Vec3& rest, NoiseSpace space, double sigma) {
  PoseMatrix clean(4000, 3);
  for (int f = 0; f < clean.rows(); ++f) clean.row(f) = rest.transpose();
  PoseMatrix noisy = clean;
  NoiseSpec s;
  s.sigma = sigma;
  s.space = space;
  std::mt19937_64 rng(3);
  add_noise(noisy, 30, s, rng);
  return 3 * mean_squared_geodesic(noisy, clean);
}

}  // namespace

TEST(NoiseSpace, RotationNoiseIsTheSameOnEveryRestRotation) {
  const double sigma = 0.1, expect = 3 * sigma * sigma;
  for (const Vec3& rest : {Vec3(0, 0, 0), Vec3(0, 1.6, 0), Vec3(2.9, 0.3, 0.2)}) {
    EXPECT_NEAR(mean_squared_angle(rest, NoiseSpace::Rotation, sigma), expect, 0.07 * expect) << rest.transpose();
  }
  // Added to the axis-angle vector, the same sigma is another rotation error near pi (the
  // components across the axis shrink by sin|v| / |v|): not the same noise on every joint.
  EXPECT_NEAR(mean_squared_angle(Vec3(0, 0, 0), NoiseSpace::AxisAngle, sigma), expect, 0.07 * expect);
  EXPECT_LT(mean_squared_angle(Vec3(2.9, 0.3, 0.2), NoiseSpace::AxisAngle, sigma), 0.75 * expect);
}

TEST(NoiseSpace, TheDefaultFollowsTheSkeletonsFrames) {
  Motion aligned(test::chain_skeleton(), 30, 10), rotated(test::chain_skeleton(), 30, 10);
  for (int f = 0; f < 10; ++f)
    for (int j = 1; j < 4; ++j) {
      aligned.rotation(f, j) = axis_angle_to_quat(Vec3(0.2, 0.1 * f / 10, 0));
      rotated.rotation(f, j) = axis_angle_to_quat(Vec3(0, 2.5, 0.1 * f / 10));
    }
  EXPECT_EQ(default_noise_space({&aligned}, {1, 2, 3}), NoiseSpace::AxisAngle);
  EXPECT_EQ(default_noise_space({&rotated}, {1, 2, 3}), NoiseSpace::Rotation);
  EXPECT_EQ(parse_noise_space("rotation"), NoiseSpace::Rotation);
  EXPECT_THROW(parse_noise_space("euler"), std::invalid_argument);
}
