// `mdn denoise` writes, for every method on three shared clips (CMU at 120 fps, the same skeleton
// LF-only from three.js, a Bandai file with 6-channel joints), the very bytes the binary wrote
// before the core redesign: tests/fixtures/denoise_digests.tsv holds their SHA-256 digests and
// exit codes, made by scripts/denoise_digests.sh with that binary; this test reruns the script.
// The Bandai rows were written anew once, on purpose, when the motion root became Bandai's Hips
// below its static joint_Root (PROTOCOL.md; core/motion_analysis.hpp): Hips' rotation and the
// body translation it carries are now filtered as the root, not Hips as a body joint. The rows
// of the methods that run at 30 fps (learned, latent, sinusoid-dict) on the two 120 fps clips were
// written anew when they came to read all four phases of such a clip, not every 4th frame alone
// (denoise/clip_denoise.hpp). The One-Euro rows (the one streaming method here) were written anew
// when the offline run of a streaming method came to follow its stream's rule for the joints it
// chooses (each written as read until it moves: 1 line differs on each 120 fps clip, 4 on the
// Bandai one, each the first lines of a joint that starts still; issue 17). The mdn-denoiser row of
// the three.js pirouette was written anew when mdn-denoiser came to repair outliers first
// (denoise/outlier_repair.hpp): at 30 fps its rShldr and rHand swing 25 degrees and back within
// 80 ms around raw frames 20-26, one sample in three of the four phases, which the repair takes
// for a spike. Every other row is still the pre-redesign binary's.
// LibTorch's kernels are pinned to AVX2 by the script; on a CPU without AVX2 and FMA the learned
// rows cannot be reproduced bit for bit, and a build without LibTorch has no learned method: their
// rows are then left out, saying so.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/test_support.hpp"

using namespace mdn::test;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

bool cpu_has_avx2_fma() {
  std::ifstream f("/proc/cpuinfo");
  std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return all.find(" avx2") != std::string::npos && all.find(" fma") != std::string::npos;
}

bool learned(const std::string& row) {
  for (const char* m : {"--method latent-", "--method sinusoid-dict", "--method mdn-denoiser", "--method lstm-sinusoid", "--method neural"})
    if (row.find(m) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(DenoiseIdentity, EveryMethodWritesTheSameBytesAsBeforeTheRedesign) {
  MDN_REQUIRE_DATA(data);
  const std::string src = MDN_SOURCE_DIR;
  const auto expected = lines_of(read_text(src + "/tests/fixtures/denoise_digests.tsv"));
  ASSERT_EQ(expected.size(), 66u);
  const RunResult r = run_shell("bash " + src + "/scripts/denoise_digests.sh " + MDN_BINARY + " " + data);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto got = lines_of(r.out);
  ASSERT_EQ(got.size(), expected.size()) << r.out;
  const bool with_torch = run_mdn({"methods"}).out.find("mdn-denoiser") != std::string::npos;
  const bool pinned = cpu_has_avx2_fma() && with_torch;
  if (!with_torch) std::cout << "note: this build has no LibTorch: the learned methods' rows are left out\n";
  else if (!pinned) std::cout << "note: this CPU has no AVX2/FMA: the learned methods' rows are not compared bit for bit\n";
  int compared = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (!pinned && learned(expected[i])) continue;
    EXPECT_EQ(got[i], expected[i]);
    ++compared;
  }
  EXPECT_GE(compared, 36);  // the classical rows at least
}
