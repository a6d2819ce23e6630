// Ensembles of trained denoisers (nn/denoiser_model.hpp, `mdn ensemble`): the ensemble's whole-
// track estimate is the average of its members' own estimates (windowing and cross-fade are
// linear, so this holds for tracks longer than a window too); it survives a save and load; an
// ensemble of an ensemble is flat; members of another window length or pose space are refused
// with the file named; the command refuses bad input with exit 2 and writes nothing.
#include <gtest/gtest.h>

#include <random>

#include "mdn/io/input_error.hpp"
#include "mdn/nn/denoiser_model.hpp"
#include "support/test_support.hpp"
#include "support/torch_models.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

PoseMatrix track(int T, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 0.3);
  PoseMatrix x(T, 9);
  for (int t = 0; t < T; ++t)
    for (int d = 0; d < 9; ++d) x(t, d) = 0.5 * std::sin(0.1 * t + d) + n(rng);
  return x;
}

}  // namespace

TEST(DenoiserEnsemble, AveragesItsMembersAndSurvivesSaveAndLoad) {
  const std::string dir = temp_dir("ensemble");
  save_model(dir + "/a.pt", 1);
  save_model(dir + "/b.pt", 2);
  const PoseMatrix x = track(77, 5);  // several windows of 20 and a partial one
  const PoseMatrix ya = DenoiserModel::load(dir + "/a.pt").denoise(x), yb = DenoiserModel::load(dir + "/b.pt").denoise(x);
  ASSERT_GT((ya - yb).cwiseAbs().maxCoeff(), 1e-3) << "the two members must differ for the test to mean anything";

  DenoiserModel e = DenoiserModel::ensemble({dir + "/a.pt", dir + "/b.pt"});
  ASSERT_EQ(e.members.size(), 2u);
  EXPECT_LT((e.denoise(x) - 0.5 * (ya + yb)).cwiseAbs().maxCoeff(), 1e-5);

  e.save(dir + "/e.pt");
  const DenoiserModel back = DenoiserModel::load(dir + "/e.pt");
  ASSERT_EQ(back.members.size(), 2u);
  EXPECT_LT((back.denoise(x) - 0.5 * (ya + yb)).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_FALSE(back.tta);
  EXPECT_EQ(back.sidecar.at("members").at(1).at("source"), dir + "/b.pt");
  EXPECT_EQ(back.sidecar.at("members").at(0).at("command"), "seed 1");
  EXPECT_FALSE(back.sidecar.at("members").at(0).contains("skeleton"));

  save_model(dir + "/c.pt", 3);
  const PoseMatrix yc = DenoiserModel::load(dir + "/c.pt").denoise(x);
  const DenoiserModel nested = DenoiserModel::ensemble({dir + "/e.pt", dir + "/c.pt"});
  ASSERT_EQ(nested.members.size(), 3u);
  ASSERT_EQ(nested.sidecar.at("members").size(), 3u);
  EXPECT_LT((nested.denoise(x) - (ya + yb + yc) / 3.0).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(DenoiserEnsemble, RefusesMembersThatDoNotMatch) {
  const std::string dir = temp_dir("ensemble_mismatch");
  save_model(dir + "/a.pt", 1);
  save_model(dir + "/long.pt", 2, 30);
  save_model(dir + "/two_joints.pt", 3, 20, {1, 2});
  auto message = [](const std::vector<std::string>& paths) {
    try {
      DenoiserModel::ensemble(paths);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({dir + "/a.pt", dir + "/long.pt"}).find("long.pt: has windows of 30 frames"), std::string::npos);
  EXPECT_NE(message({dir + "/a.pt", dir + "/two_joints.pt"}).find("two_joints.pt: has another pose space"), std::string::npos);
  EXPECT_NE(message({dir + "/a.pt"}).find("at least two"), std::string::npos);
  EXPECT_NE(message({dir + "/a.pt", dir + "/missing.pt"}).find("missing.pt: no such model file"), std::string::npos);
}

TEST(DenoiserEnsemble, CommandWritesTheModelOrNothing) {
  const std::string dir = temp_dir("ensemble_cli");
  save_model(dir + "/a.pt", 1);
  save_model(dir + "/b.pt", 2);
  const std::string a_before = read_text(dir + "/a.pt");

  RunResult r = run_mdn({"-q", "ensemble", "--model", dir + "/a.pt", "--model", dir + "/missing.pt", "--out", dir + "/e.pt"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("missing.pt"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/e.pt"));
  EXPECT_FALSE(file_exists(dir + "/e.json"));

  r = run_mdn({"-q", "ensemble", "--model", dir + "/a.pt", "--model", dir + "/b.pt", "--out", dir + "/a.pt"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("refusing to overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir + "/a.pt"), a_before);

  // Contact detectors are JSON files: the error says which command joins them.
  r = run_mdn({"-q", "ensemble", "--model", dir + "/c.json", "--model", dir + "/d.json", "--out", dir + "/cd.json"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("c.json: not a denoiser model"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("train-contacts --ensemble"), std::string::npos) << r.err;

  r = run_mdn({"-q", "ensemble", "--model", dir + "/a.pt", "--model", dir + "/b.pt", "--out", dir + "/e.pt"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const DenoiserModel e = DenoiserModel::load(dir + "/e.pt");
  EXPECT_EQ(e.members.size(), 2u);
  EXPECT_NE(e.sidecar.at("command").get<std::string>().find("ensemble"), std::string::npos);
}
