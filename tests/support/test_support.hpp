// Test helpers: where the shared data is (MDN_DATA or ../shared/data beside the checkout; tests
// that need it skip, saying so, when it is absent), temporary folders, running the mdn binary,
// and small hand-made skeletons.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/denoise/registry.hpp"

namespace mdn::test {

/// The shared data folder, or nullopt.
std::optional<std::string> data_dir();
/// A test-local empty folder under the system temp dir, removed at exit.
std::string temp_dir(const std::string& tag);
/// A folder of symbolic links to eight CMU clips of the shared data `data`, enough for the split:
/// train 06_01-03 and 06_10-12, validation 07_01, test 08_01.
std::string small_cmu_data(const std::string& data);
/// A training run's history.json, from the checkpoint folder beside `model_path` (NAME.ckpt).
nlohmann::json training_history(const std::string& model_path);
/// Runs the training command `args(model_path)` twice, to DIR/full.pt and DIR/again.pt, asserts
/// that both succeed with `epochs` epochs and identical histories, and stores the history in `out`.
/// Call through ASSERT_NO_FATAL_FAILURE.
void expect_reproducible_training(const std::function<std::vector<std::string>(const std::string&)>& args, const std::string& dir,
                                  size_t epochs, nlohmann::json* out);
/// Runs the training command `args` with --resume on a run stopped before `epochs` epochs, and
/// asserts that it ends with `epochs` epochs whose `keys` equal those of the uninterrupted
/// history `full` from epoch `from` on. Call through ASSERT_NO_FATAL_FAILURE.
void expect_resume_continues(std::vector<std::string> args, const std::string& model_path, size_t epochs, const nlohmann::json& full,
                             const std::vector<std::string>& keys, size_t from = 1);

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
/// Runs the mdn binary with `args` (shell-quoted here).
RunResult run_mdn(const std::vector<std::string>& args);
/// Runs a shell command line.
RunResult run_shell(const std::string& command);
/// The shell line that runs the mdn binary with `args` (shell-quoted here).
std::string mdn_command(const std::vector<std::string>& args);
/// Runs the mdn commands `rank(1)` (in the background) and `rank(0)` at once, as two ranks of a
/// data-parallel run; the exit code is the sum of theirs, the output both together.
RunResult run_two_ranks(const std::function<std::vector<std::string>(int rank)>& rank);

/// A TCP port on the loopback address that was free a moment ago (for a rendezvous).
int free_tcp_port();

/// Whether /usr/bin/python3 can import `module`.
bool python_has(const std::string& module);
/// Runs /usr/bin/python3 on `code` after `import numpy as np, json, glob, os`; expects (gtest) that
/// it exits 0 and returns its stdout. `code` must not hold a double quote.
std::string numpy(const std::string& code);

void write_text(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);
/// `channels` sines sin(frequency * t + c) with Gaussian noise of sigma 0.1 (seeded).
mdn::Track noisy_sines(int frames, int channels, unsigned seed, double frequency = 0.1);
/// A three-frame BVH of two joints (a hip with position channels, a chest), for command tests.
extern const char* const kThreeFrameBvh;
bool file_exists(const std::string& path);

/// The values of a BVH text's MOTION lines, as written, one row per frame.
std::vector<std::vector<std::string>> bvh_motion_tokens(const std::string& text);

/// A registry of the classical methods (no models folder).
MethodRegistry classical_registry();

/// A 4-joint chain (root with 6 channels, three 3-channel joints, one End Site).
Skeleton chain_skeleton();

}  // namespace mdn::test

#define MDN_REQUIRE_DATA(var)                                                       \
  auto var##_opt = ::mdn::test::data_dir();                                       \
  if (!var##_opt) GTEST_SKIP() << "shared data not found (set MDN_DATA or put it at ../shared/data)"; \
  const std::string var = *var##_opt
