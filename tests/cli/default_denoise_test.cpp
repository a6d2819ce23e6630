// `mdn denoise IN OUT` with no method never turns a file away (issue 15): on every BVH of the
// shared data (CMU, Bandai, the odd skeletons of other/: 24 to 120 fps, 4 to 71 joints, 6-channel
// joints, mixed orders) and on an SMPL-H .npz written by `mdn convert`, it exits 0, says which
// method it chose and why, keeps the frame count and the skeleton, and writes the channels of every
// joint that does not move, and cgspeed's reference T-pose frame, byte for byte as read; every
// output, imported into headless Blender (where it is installed), puts each joint where mdn's
// forward kinematics does over its first 30 frames. Each folder is one batch run (`mdn denoise
// FOLDER OUT`), whose per-file summary says each file's method and why.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "blender_check.hpp"
#include "mdn/core/motion_analysis.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/io/motion_file.hpp"
#include "mdn/io/reference_pose.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;
namespace fs = std::filesystem;

namespace {

void check_folder(const std::string& folder) {
  // One batch run over the folder (its one-file runs write the same bytes: the batch tests check
  // it), every output then checked on its own.
  const std::string dir = temp_dir("default");
  const RunResult r = run_mdn({"-q", "denoise", folder, dir + "/out", "--ext", "bvh", "-j", "2", "--summary", dir + "/summary.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(read_text(dir + "/summary.json"));
  int files = 0;
  std::vector<std::string> paths, outputs;
  for (const auto& f : summary.at("per_file")) {
    const std::string in = f.at("input"), out = f.at("output");
    ASSERT_EQ(f.at("status"), "done") << in;
    EXPECT_NE(f.at("method").get<std::string>().find("(default: "), std::string::npos) << in << ": " << f.at("method");
    paths.push_back(in);
    const std::string a = read_text(in), b = read_text(out);
    const auto ta = bvh_motion_tokens(a), tb = bvh_motion_tokens(b);
    const Motion m = read_bvh(in), o = read_bvh(out);
    EXPECT_EQ(o.skeleton().topology_difference(m.skeleton()), "") << in;
    for (int j = 0; j < m.num_joints(); ++j) EXPECT_EQ(o.skeleton().joint(j).offset, m.skeleton().joint(j).offset) << in;
    ASSERT_EQ(static_cast<int>(tb.size()), m.num_frames()) << in;
    const int first = has_reference_tpose(m) ? 1 : 0;
    const auto moving = animated_joints(m, first);
    std::vector<bool> still(m.num_joints(), true);
    for (int j : moving) still[j] = false;
    for (int f = 0; f < m.num_frames(); ++f)
      for (int j = 0; j < m.num_joints(); ++j) {
        if (!still[j] && f >= first) continue;
        const int c0 = m.skeleton().channel_offset(j), n = static_cast<int>(m.skeleton().joint(j).channels.size());
        for (int c = c0; c < c0 + n; ++c) ASSERT_EQ(ta[f][c], tb[f][c]) << in << " frame " << f << " joint " << m.skeleton().joint(j).name;
      }
    outputs.push_back(out);
    ++files;
  }
  int expected = 0;
  for (const auto& e : fs::recursive_directory_iterator(folder)) expected += e.path().extension() == ".bvh";
  EXPECT_EQ(files, expected) << "every BVH of " << folder;
  EXPECT_GT(files, 0);
  std::cout << folder << ": " << files << " files\n";
  if (!blender_available()) {
    std::cout << "Blender is not installed: the outputs were not read back in Blender\n";
    return;
  }
  const auto read_back = compare_with_blender(outputs, 30);
  double worst_relative = 0;
  for (size_t i = 0; i < read_back.size(); ++i) {
    const auto& c = read_back[i];
    EXPECT_EQ(c.error, "") << paths[i];
    EXPECT_EQ(c.compared, c.expected) << paths[i];
    EXPECT_LT(c.worst, 1e-4 * c.height) << paths[i] << ": Blender puts a joint " << c.worst << " file units from mdn's position";
    worst_relative = std::max(worst_relative, c.worst / c.height);
  }
  std::cout << "Blender read back " << read_back.size() << " outputs; largest joint-position difference " << worst_relative << " x the rest height\n";

}

}  // namespace

TEST(DefaultDenoise, EveryOddSkeletonOfTheSharedData) {
  MDN_REQUIRE_DATA(data);
  check_folder(data + "/other");
}

TEST(DefaultDenoise, EveryBandaiClip) {
  MDN_REQUIRE_DATA(data);
  check_folder(data + "/bandai");
}

TEST(DefaultDenoise, EveryCmuClip) {
  MDN_REQUIRE_DATA(data);
  check_folder(data + "/cmu");
}

TEST(DefaultDenoise, AnSmplHNpzWrittenByConvert) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("smplh");
  // 120 frames at 60 fps of smooth SMPL-H poses (52 joints x 3), a root walking forward.
  const RunResult made = run_shell("/usr/bin/python3 -c \"import numpy as np; t=np.arange(120)[:,None]/60.0; k=np.arange(156)[None,:]; "
                                   "p=0.3*np.sin(2*np.pi*(0.5+0.01*k)*t+k)*(k<66)+0.05*np.random.default_rng(1).normal(size=(120,156)); "
                                   "tr=np.concatenate([0*t, 0.9+0*t, 1.2*t],1); "
                                   "np.savez('" + d + "/raw.npz', poses=p, trans=tr, mocap_framerate=np.array(60.0), betas=np.zeros(16), gender=np.array('female'))\"");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  RunResult r = run_mdn({"convert", d + "/raw.npz", d + "/clip.bvh"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mdn({"convert", d + "/clip.bvh", d + "/clip.npz"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mdn({"denoise", d + "/clip.npz", d + "/clean.npz"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(default: "), std::string::npos) << r.err;
  const Motion in = read_motion(d + "/clip.npz"), out = read_motion(d + "/clean.npz");
  EXPECT_EQ(out.num_frames(), in.num_frames());
  EXPECT_EQ(out.skeleton().topology_difference(in.skeleton()), "");
}

TEST(DefaultDenoise, AModelForAnotherSkeletonNamesTheFileAndTheMissingJoint) {
  MDN_REQUIRE_DATA(data);
  if (run_mdn({"methods"}).out.find("mdn-denoiser") == std::string::npos) GTEST_SKIP() << "this mdn was built without LibTorch";
  const std::string in = data + "/bandai/" + "dataset-1_walk_normal_001.bvh";
  ASSERT_TRUE(file_exists(in)) << in;
  const std::string out = temp_dir("wrong_model") + "/out.bvh";
  const std::string cmu_model = std::string(MDN_SOURCE_DIR) + "/models/mdn-denoiser.pt";
  for (const std::vector<std::string>& method : {std::vector<std::string>{"--method", "mdn-denoiser"},
                                                 std::vector<std::string>{"--method", "neural", "--model", cmu_model}}) {
    std::vector<std::string> args = {"denoise", in, out};
    args.insert(args.end(), method.begin(), method.end());
    const RunResult r = run_mdn(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(in), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("has no joint 'abdomen'"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(file_exists(out));
  }
}
