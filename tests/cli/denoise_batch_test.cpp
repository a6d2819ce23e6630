// `mdn denoise IN... OUT` as a batch (issue 20): a tree of clips of several skeletons, run on two
// threads, gives each file the bytes its own one-file run writes, and a bad file fails alone; a
// run killed halfway, started again, leaves the finished files untouched and does the rest; bad
// batch options get one line and exit 2.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;
namespace fs = std::filesystem;

namespace {

void link(const std::string& data, const std::string& from, const std::string& to) {
  fs::create_directories(fs::path(to).parent_path());
  fs::create_symlink(fs::absolute(fs::path(data) / from), to);
}

nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_text(path)); }

std::map<std::string, long long> mtimes_ns(const std::string& folder) {
  std::map<std::string, long long> m;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    if (!e.is_regular_file()) continue;
    struct stat st {};
    ::stat(e.path().c_str(), &st);
    m[fs::relative(e.path(), folder).string()] = st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
  }
  return m;
}

}  // namespace

TEST(DenoiseBatch, EveryFileGetsTheBytesOfItsOneFileRunAndABadFileFailsAlone) {
  MDN_REQUIRE_DATA(data);
  const std::string d = temp_dir("batch"), in = d + "/takes", out = d + "/clean";
  const std::vector<std::string> files = {"cmu/02/02_01.bvh",
                                          "bandai/dataset-1_dash_normal_001.bvh",
                                          "bandai/dataset-1_run_normal_001.bvh",
                                          "other/animated_drawings/cmu1_jumping_jacks.bvh",
                                          "other/fixtures/pybvh_bvh_example.bvh",
                                          "other/fixtures/fairmotion_sinusoidal.bvh"};
  for (const auto& f : files) link(data, f, in + "/" + f);
  const std::string text = read_text(data + "/cmu/02/02_01.bvh");
  fs::create_directories(in + "/broken");
  write_text(in + "/broken/truncated.bvh", text.substr(0, text.size() / 2 - 7));
  const RunResult r = run_mdn({"denoise", in, out, "-j", "2"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("1 of 7 files failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("truncated.bvh"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(out + "/broken/truncated.bvh"));
  const auto s = read_json(out + "/denoise-summary.json");
  EXPECT_EQ(s["files"], 7);
  EXPECT_EQ(s["done"], 6);
  EXPECT_EQ(s["failed"], 1);
  ASSERT_EQ(s["failures"].size(), 1u);
  EXPECT_NE(s["failures"][0]["message"].get<std::string>().find("truncated.bvh"), std::string::npos);
  long frames = 0;
  for (const auto& f : files) {
    const std::string one = d + "/one_" + fs::path(f).filename().string();
    const RunResult o = run_mdn({"denoise", in + "/" + f, one});
    ASSERT_EQ(o.exit_code, 0) << o.err;
    EXPECT_EQ(read_text(out + "/" + f), read_text(one)) << f << ": the batch's output differs from the one-file run's";
  }
  for (const auto& f : s["per_file"])
    if (f["status"] == "done") frames += f["frames"].get<long>();
  EXPECT_EQ(s["frames"].get<long>(), frames);
  // A second run finds every good file done and tries the broken one again.
  const RunResult again = run_mdn({"denoise", in, out, "-j", "2"});
  EXPECT_EQ(again.exit_code, 2);
  const auto s2 = read_json(out + "/denoise-summary.json");
  EXPECT_EQ(s2["skipped"], 6);
  EXPECT_EQ(s2["failed"], 1);
}

TEST(DenoiseBatch, AKilledRunResumesWithoutRedoingTheFinishedFiles) {
  MDN_REQUIRE_DATA(data);
  const std::string d = temp_dir("batch_kill"), in = small_cmu_data(data), out = d + "/clean";
  const std::vector<std::string> args = {"denoise", in, out, "-j", "1", "--method", "laplacian-adam:iterations=1000"};
  std::string cmd = MDN_BINARY;
  for (const auto& a : args) cmd += " '" + a + "'";
  run_shell("(" + cmd + " & pid=$!; until [ \"$(ls '" + out + "' 2>/dev/null | grep -c 'bvh$')\" -ge 3 ] || ! kill -0 $pid 2>/dev/null; do sleep 0.01; done; kill -9 $pid; wait $pid; exit 0)");
  const auto before = mtimes_ns(out);
  size_t finished = 0, temporaries = 0;
  for (const auto& [name, t] : before) (name[0] == '.' ? temporaries : finished) += 1;
  ASSERT_GE(finished, 3u);
  ASSERT_LT(finished, 8u) << "the run ended before the kill; the test needs a slower method";
  const RunResult r = run_mdn({"denoise", in, out, "-j", "1", "--method", "laplacian-adam:iterations=1000"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = read_json(out + "/denoise-summary.json");
  EXPECT_EQ(s["skipped"].get<size_t>(), finished);
  EXPECT_EQ(s["done"].get<size_t>(), 8 - finished);
  const auto after = mtimes_ns(out);
  for (const auto& [name, t] : before) {
    if (name[0] != '.') {
      EXPECT_EQ(after.at(name), t) << name << " was written again";
    }
  }
  size_t clips = 0;
  for (const auto& [name, t] : after) {
    EXPECT_NE(name[0], '.') << name << ": the killed run's temporary file is still there";
    clips += name.size() > 4 && name.substr(name.size() - 4) == ".bvh";
  }
  EXPECT_EQ(clips, 8u);
  // Every output, the ones from before the kill included, equals an uninterrupted run's.
  const RunResult whole = run_mdn({"denoise", in, d + "/whole", "-j", "2", "--method", "laplacian-adam:iterations=1000"});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  for (const auto& e : fs::directory_iterator(in)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(read_text(out + "/" + name), read_text(d + "/whole/" + name)) << name;
  }
}

TEST(DenoiseBatch, BadBatchOptionsGetOneLineAndExitTwo) {
  const std::string d = temp_dir("batch_bad");
  fs::create_directories(d + "/in");
  write_text(d + "/in/a.bvh", kThreeFrameBvh);
  write_text(d + "/in/b.bvh", kThreeFrameBvh);
  write_text(d + "/file.bvh", kThreeFrameBvh);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"denoise", d + "/in", d + "/out", "--shard", "3/2"}, "--shard"},
      {{"denoise", d + "/in", d + "/out", "-j", "0"}, "-j"},
      {{"denoise", d + "/in", d + "/file.bvh"}, "is a file"},
      {{"denoise", d + "/in", d + "/in"}, "output folder is one of the inputs"},
      {{"denoise", d + "/in/*.npz", d + "/out"}, "no file matches"},
      {{"denoise", d + "/in", d + "/out", "--ext", "fbx"}, "no file to denoise"},
      {{"denoise", d + "/in", d + "/out", "--method", "nope"}, "nope"},
      {{"denoise", d + "/file.bvh", d + "/o.bvh", "--shard", "1/2"}, "--shard"},
      {{"denoise", d + "/in", d + "/out", "--summary", d + "/nowhere/s.json"}, "folder does not exist"},
  };
  for (const auto& [args, says] : cases) {
    const RunResult r = run_mdn(args);
    EXPECT_EQ(r.exit_code, 2) << args[2] << " " << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(d + "/out"));
}
