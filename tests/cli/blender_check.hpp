// Headless Blender as the independent reader of the BVH files mdn writes: each file is imported
// (one Blender process for the whole list, tests/cli/blender_bvh_positions.py) and every bone's
// world head over the first `frames` frames is compared with mdn's forward kinematics of the same
// file. `blender_available()` is false where Blender is not installed (the callers skip, saying so).
#pragma once

#include <string>
#include <vector>

namespace mdn::test {

bool blender_available();

struct BlenderComparison {
  std::string file;
  double worst = 0;   // largest joint-position difference, file units
  double height = 0;  // the skeleton's rest height, file units
  int compared = 0;   // joint positions compared
  int expected = 0;   // joints x frames compared
  std::string error;  // non-empty where Blender gave nothing usable
};

/// Runs Blender once over `bvh_files`; one comparison per file, in order.
std::vector<BlenderComparison> compare_with_blender(const std::vector<std::string>& bvh_files, int frames);

}  // namespace mdn::test
