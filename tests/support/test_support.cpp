#include "support/test_support.hpp"

#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "mdn/io/skeleton_json.hpp"

namespace mdn::test {

namespace fs = std::filesystem;

std::optional<std::string> data_dir() {
  if (const char* env = std::getenv("MDN_DATA")) {
    if (fs::is_directory(env)) return std::string(env);
    return std::nullopt;
  }
  const fs::path p = fs::path(MDN_SOURCE_DIR) / ".." / "shared" / "data";
  if (fs::is_directory(p / "cmu")) return fs::weakly_canonical(p).string();
  return std::nullopt;
}

std::string temp_dir(const std::string& tag) {
  std::random_device rd;
  fs::path p = fs::temp_directory_path() / ("mdn_test_" + tag + "_" + std::to_string(rd()));
  fs::create_directories(p);
  static std::vector<fs::path> all;
  static struct Cleaner {
    ~Cleaner() {
      for (auto& d : all) {
        std::error_code ec;
        fs::remove_all(d, ec);
      }
    }
  } cleaner;
  all.push_back(p);
  return p.string();
}

nlohmann::json training_history(const std::string& model_path) {
  return read_json_file((fs::path(model_path).replace_extension(".ckpt") / "history.json").string());
}

void expect_reproducible_training(const std::function<std::vector<std::string>(const std::string&)>& args, const std::string& dir,
                                  size_t epochs, nlohmann::json* out) {
  const RunResult full = run_mdn(args(dir + "/full.pt"));
  ASSERT_EQ(full.exit_code, 0) << full.err;
  *out = training_history(dir + "/full.pt");
  ASSERT_EQ(out->size(), epochs);
  const RunResult again = run_mdn(args(dir + "/again.pt"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(training_history(dir + "/again.pt"), *out) << "the same seed on one thread must give the same curve";
}

void expect_resume_continues(std::vector<std::string> args, const std::string& model_path, size_t epochs, const nlohmann::json& full,
                             const std::vector<std::string>& keys, size_t from) {
  args.push_back("--resume");
  const RunResult r = run_mdn(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto h = training_history(model_path);
  ASSERT_EQ(h.size(), epochs);
  for (size_t e = from; e < epochs; ++e)
    for (const auto& k : keys) EXPECT_EQ(h[e][k], full[e][k]) << k << " of epoch " << e + 1;
}

std::string small_cmu_data(const std::string& data) {
  const std::string d = temp_dir("cmudata");
  for (const char* c : {"06/06_01.bvh", "06/06_02.bvh", "06/06_03.bvh", "06/06_10.bvh", "06/06_11.bvh", "06/06_12.bvh", "07/07_01.bvh",
                        "08/08_01.bvh"}) {
    const fs::path src = fs::absolute(fs::path(data) / "cmu" / c);  // a relative MDN_DATA would leave the links dangling
    fs::create_symlink(src, fs::path(d) / src.filename());
  }
  return d;
}

static std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

int free_tcp_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(s);
  return ntohs(a.sin_port);
}

RunResult run_shell(const std::string& command) {
  RunResult r;
  const std::string dir = temp_dir("run");
  const std::string out = dir + "/out", err = dir + "/err";
  const std::string full = command + " >" + quote(out) + " 2>" + quote(err);
  const int status = std::system(full.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

std::string mdn_command(const std::vector<std::string>& args) {
  std::string cmd = quote(MDN_BINARY);
  for (const auto& a : args) cmd += " " + quote(a);
  return cmd;
}

RunResult run_mdn(const std::vector<std::string>& args) { return run_shell(mdn_command(args)); }

RunResult run_two_ranks(const std::function<std::vector<std::string>(int rank)>& rank) {
  return run_shell("(" + mdn_command(rank(1)) + " & " + mdn_command(rank(0)) + "; a=$?; wait $!; b=$?; exit $((a + b)))");
}

bool python_has(const std::string& module) {
  if (!fs::exists("/usr/bin/python3")) return false;
  return run_shell("/usr/bin/python3 -c 'import " + module + "'").exit_code == 0;
}

std::string numpy(const std::string& code) {
  const RunResult r = run_shell("/usr/bin/python3 -c \"import numpy as np, json, glob, os\n" + code + "\"");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

bool file_exists(const std::string& path) { return fs::exists(path); }

Skeleton chain_skeleton() {
  std::vector<Joint> j(4);
  j[0] = {"root", -1, Vec3(0, 0, 0), {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}};
  j[1] = {"a", 0, Vec3(0, 10, 0), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}};
  j[2] = {"b", 1, Vec3(0, 10, 0), {Channel::Xrotation, Channel::Yrotation, Channel::Zrotation}};
  j[3] = {"c", 2, Vec3(5, 0, 0), {Channel::Yrotation, Channel::Zrotation, Channel::Xrotation}};
  return Skeleton(j, {EndSite{3, Vec3(0, 0, 3)}}, 10.0);
}

MethodRegistry classical_registry() {
  MethodRegistry r;
  register_classical_methods(r);
  return r;
}

std::vector<std::vector<std::string>> bvh_motion_tokens(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  bool motion = false;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("Frame Time", 0) == 0) {
      motion = true;
      continue;
    }
    if (!motion || line.empty()) continue;
    std::istringstream ls(line);
    std::vector<std::string> t;
    std::string tok;
    while (ls >> tok) t.push_back(tok);
    rows.push_back(t);
  }
  return rows;
}

const char* const kThreeFrameBvh =
    "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
    "  JOINT chest\n  {\n    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n    {\n      OFFSET 0 5 0\n    }\n  }\n}\n"
    "MOTION\nFrames: 3\nFrame Time: 0.0333333\n0 90 0 0 0 0 1 2 3\n0.1 90 0 1 0 0 1.5 2 3\n0.2 90 0 2 0 0 2 2 3\n";

mdn::Track noisy_sines(int frames, int channels, unsigned seed, double frequency) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 0.1);
  mdn::Track y(frames, channels);
  for (int i = 0; i < frames; ++i)
    for (int k = 0; k < channels; ++k) y(i, k) = std::sin(frequency * i + k) + g(rng);
  return y;
}

}  // namespace mdn::test

namespace mdn::test {
// Training commands read clips through a pose cache (data/pose_cache.hpp); a test process's caches
// go into a temporary folder of its own, not the user's.
static const bool kPoseCacheInTemp = [] {
  if (!std::getenv("MDN_CACHE")) ::setenv("MDN_CACHE", temp_dir("pose_cache").c_str(), 1);
  return true;
}();
}  // namespace mdn::test
