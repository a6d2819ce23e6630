#include "blender_check.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/io/bvh.hpp"
#include "support/test_support.hpp"

namespace mdn::test {

bool blender_available() { return run_shell("command -v blender > /dev/null 2>&1").exit_code == 0; }

std::vector<BlenderComparison> compare_with_blender(const std::vector<std::string>& bvh_files, int frames) {
  const std::string d = temp_dir("blender_check"), listing = d + "/list.tsv";
  {
    std::ofstream list(listing);
    for (size_t i = 0; i < bvh_files.size(); ++i) list << bvh_files[i] << '\t' << d << "/" << i << ".json\n";
  }
  const RunResult b = run_shell("blender -b --factory-startup --python-exit-code 1 -P '" + std::string(MDN_SOURCE_DIR) +
                                "/tests/cli/blender_bvh_positions.py' -- '" + listing + "' " + std::to_string(frames) + " 2>&1");
  std::vector<BlenderComparison> result;
  for (size_t i = 0; i < bvh_files.size(); ++i) {
    BlenderComparison c;
    c.file = bvh_files[i];
    const std::string json = d + "/" + std::to_string(i) + ".json";
    if (b.exit_code != 0 || !file_exists(json)) {
      c.error = "Blender wrote nothing (exit " + std::to_string(b.exit_code) + "): " + b.out.substr(b.out.size() > 2000 ? b.out.size() - 2000 : 0);
      result.push_back(c);
      continue;
    }
    const auto j = nlohmann::json::parse(read_text(json));
    const Motion m = read_bvh(bvh_files[i]);
    const Eigen::MatrixX3d p = joint_positions(m);
    const int J = m.num_joints(), F = std::min<int>(frames, m.num_frames());
    c.height = m.skeleton().rest_height();
    c.expected = J * F;
    if (static_cast<int>(j["frames"].size()) != F) c.error = "Blender has " + std::to_string(j["frames"].size()) + " frames, mdn " + std::to_string(F);
    for (size_t bi = 0; bi < j["bones"].size() && c.error.empty(); ++bi) {
      const int k = m.skeleton().find(j["bones"][bi].get<std::string>());
      if (k < 0) {
        c.error = "Blender has a bone '" + j["bones"][bi].get<std::string>() + "' mdn does not";
        break;
      }
      for (int f = 0; f < F; ++f) {
        const auto& q = j["frames"][f][bi];
        const Eigen::RowVector3d theirs(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
        c.worst = std::max(c.worst, (theirs - p.row(f * J + k)).norm());
        ++c.compared;
      }
    }
    result.push_back(c);
  }
  return result;
}

}  // namespace mdn::test
