// Optional: a BVH written by `mdn convert`, imported into headless Blender, puts every joint where
// our forward kinematics does (within 1e-4 of the skeleton's height). Skipped, saying so, when
// Blender or the shared data is absent.
#include <gtest/gtest.h>

#include <cstdio>

#include "blender_check.hpp"
#include "support/test_support.hpp"

using namespace mdn::test;

TEST(Blender, ImportedJointPositionsMatchOurForwardKinematics) {
  MDN_REQUIRE_DATA(data);
  if (!blender_available()) GTEST_SKIP() << "Blender is not installed";
  const std::string bvh = temp_dir("blender") + "/converted.bvh";
  ASSERT_EQ(run_mdn({"convert", data + "/cmu/02/02_01.bvh", bvh}).exit_code, 0);
  const auto c = compare_with_blender({bvh}, 40).at(0);
  ASSERT_EQ(c.error, "");
  std::printf("Blender vs mdn: largest joint-position difference %.3g file units (height %.3g) over %d positions\n", c.worst, c.height, c.compared);
  EXPECT_EQ(c.compared, c.expected);
  EXPECT_LT(c.worst, 1e-4 * c.height) << "largest difference " << c.worst << " file units over " << c.compared << " joint positions";
}
