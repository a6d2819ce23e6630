// The command's global habits: `-q` before or after the subcommand, and `mdn --version` naming the
// version and each shipped model with a CRC-32 that Python's zlib computes the same.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/test_support.hpp"

using namespace mdn::test;

namespace {
const std::string kBvh = kThreeFrameBvh;
}  // namespace

TEST(GlobalFlags, QuietIsAcceptedAfterTheSubcommand) {
  const std::string d = temp_dir("global_flags");
  write_text(d + "/a.bvh", kBvh);
  const RunResult loud = run_mdn({"noise", d + "/a.bvh", d + "/loud.bvh", "--seed", "3"});
  ASSERT_EQ(loud.exit_code, 0) << loud.err;
  const RunResult before = run_mdn({"-q", "noise", d + "/a.bvh", d + "/before.bvh", "--seed", "3"});
  const RunResult after = run_mdn({"noise", d + "/a.bvh", d + "/after.bvh", "--seed", "3", "-q"});
  ASSERT_EQ(after.exit_code, 0) << after.err;
  EXPECT_EQ(after.err, "");
  EXPECT_EQ(before.err, "");
  EXPECT_EQ(read_text(d + "/after.bvh"), read_text(d + "/before.bvh"));
  EXPECT_EQ(read_text(d + "/after.bvh"), read_text(d + "/loud.bvh"));
  const RunResult unknown = run_mdn({"noise", d + "/a.bvh", d + "/x.bvh", "--no-such-flag"});
  EXPECT_EQ(unknown.exit_code, 2) << "an unknown flag is still refused";
}

TEST(GlobalFlags, VersionNamesEachShippedModelWithItsCrc) {
  const RunResult r = run_mdn({"--version"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("mdn 0.", 0), 0u) << r.out;
  const std::string models = std::string(MDN_SOURCE_DIR) + "/models";
  EXPECT_NE(r.out.find("models in " + models), std::string::npos) << r.out;
  for (const char* model : {"mdn-denoiser.pt", "cmu_prior.pt"}) {
    const RunResult crc = run_shell("/usr/bin/python3 -c \"import zlib; print('%08x' % zlib.crc32(open('" + models + "/" + model + "', 'rb').read()))\"");
    ASSERT_EQ(crc.exit_code, 0) << crc.err;
    const std::string hex = crc.out.substr(0, 8);
    const size_t line = r.out.find(model);
    ASSERT_NE(line, std::string::npos) << r.out;
    const std::string row = r.out.substr(line, r.out.find('\n', line) - line);
    EXPECT_NE(row.find("crc32 " + hex), std::string::npos) << row;
    EXPECT_NE(row.find("mdn-"), std::string::npos) << "the sidecar's kind: " << row;
  }
  // Every streaming model is mdn-stream's, at its lookahead and above, not "no method's default".
  if (run_mdn({"methods"}).out.find("mdn-stream") == std::string::npos) return;  // a build without LibTorch
  for (const char* model : {"mdn-stream-L0.pt", "mdn-stream-L2.pt", "mdn-stream-L8.pt"}) {
    const size_t line = r.out.find(model);
    ASSERT_NE(line, std::string::npos) << r.out;
    const std::string row = r.out.substr(line, r.out.find('\n', line) - line);
    EXPECT_NE(row.find("(mdn-stream)"), std::string::npos) << row;
  }
}
