// Optional: a BVH written by `mdn convert`, imported into headless Blender, puts every joint where
// our forward kinematics does (within 1e-4 of the skeleton's height). Skipped, saying so, when
// Blender or the shared data is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/io/bvh.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

TEST(Blender, ImportedJointPositionsMatchOurForwardKinematics) {
  MDN_REQUIRE_DATA(data);
  if (run_shell("command -v blender > /dev/null 2>&1").exit_code != 0) GTEST_SKIP() << "Blender is not installed";
  const std::string d = temp_dir("blender"), bvh = d + "/converted.bvh", json = d + "/blender.json";
  ASSERT_EQ(run_mdn({"convert", data + "/cmu/02/02_01.bvh", bvh}).exit_code, 0);
  const int frames = 40;
  const RunResult b = run_shell("blender -b --factory-startup --python-exit-code 1 -P '" + std::string(MDN_SOURCE_DIR) +
                                "/tests/cli/blender_bvh_positions.py' -- '" + bvh + "' '" + json + "' " + std::to_string(frames) + " 2>&1");
  ASSERT_EQ(b.exit_code, 0) << b.out;
  const auto j = nlohmann::json::parse(read_text(json));
  const Motion m = read_bvh(bvh);
  const Eigen::MatrixX3d p = joint_positions(m);
  const int J = m.num_joints();
  const double tol = 1e-4 * m.skeleton().rest_height();
  double worst = 0;
  int compared = 0;
  for (size_t bi = 0; bi < j["bones"].size(); ++bi) {
    const int k = m.skeleton().find(j["bones"][bi].get<std::string>());
    ASSERT_GE(k, 0) << j["bones"][bi];
    for (int f = 0; f < frames; ++f) {
      const auto& q = j["frames"][f][bi];
      const Eigen::RowVector3d theirs(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
      worst = std::max(worst, (theirs - p.row(f * J + k)).norm());
      ++compared;
    }
  }
  std::printf("Blender vs mdn: largest joint-position difference %.3g file units (height %.3g) over %d positions\n", worst, m.skeleton().rest_height(), compared);
  EXPECT_EQ(compared, J * frames);
  EXPECT_LT(worst, tol) << "largest difference " << worst << " file units over " << compared << " joint positions";
}
