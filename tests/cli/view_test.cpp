// `mdn view`: a page for any clips, its path printed; broken or missing clips are refused with
// exit 2 and a one-line message naming the file, and no page is left behind. (The page itself is
// opened in a browser by viewer/test/browser_test.mjs.)
#include <gtest/gtest.h>

#include "mdn/viz/viewer_page.hpp"
#include "support/test_support.hpp"

using namespace mdn::test;

namespace {
const std::string kBvh = kThreeFrameBvh;
}  // namespace

TEST(View, WritesAPageForAnyClipsAndPrintsItsPath) {
  if (!mdn::viewer_available()) GTEST_SKIP() << "the viewer's script was not built (" << mdn::viewer_script_path() << ")";
  const std::string d = temp_dir("view");
  write_text(d + "/a.bvh", kBvh);
  write_text(d + "/b.bvh", kBvh);
  const RunResult r = run_mdn({"view", d + "/a.bvh", d + "/b.bvh", "--labels", "first,second", "--out", d + "/page.html"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(d + "/page.html"), std::string::npos) << r.out;
  const std::string html = read_text(d + "/page.html");
  EXPECT_NE(html.find("id=\"mdn-viewer-data\""), std::string::npos);
  EXPECT_NE(html.find("\"label\":\"second\""), std::string::npos);
  EXPECT_EQ(html.find("<script src="), std::string::npos);  // nothing loaded from elsewhere
}

TEST(View, RefusesBrokenOrMissingClipsAndLeavesNoPage) {
  const std::string d = temp_dir("view_bad");
  write_text(d + "/good.bvh", kBvh);
  write_text(d + "/cut.bvh", kBvh.substr(0, kBvh.size() / 2));
  for (const std::vector<std::string>& args : {std::vector<std::string>{"view", d + "/good.bvh", d + "/cut.bvh", "--out", d + "/p.html"},
                                               std::vector<std::string>{"view", d + "/good.bvh", d + "/nope.bvh", "--out", d + "/p.html"},
                                               std::vector<std::string>{"view", d + "/good.bvh", "--labels", "a,b", "--out", d + "/p.html"}}) {
    const RunResult r = run_mdn(args);
    EXPECT_EQ(r.exit_code, 2) << args[2] << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(file_exists(d + "/p.html"));
  }
  const RunResult cut = run_mdn({"view", d + "/cut.bvh", "--out", d + "/p.html"});
  EXPECT_NE(cut.err.find(d + "/cut.bvh"), std::string::npos) << cut.err;
}
