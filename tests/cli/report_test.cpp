// `mdn report` shows the same numbers as `mdn eval --clean` for the same files, and writes every
// part of the page.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "mdn/viz/viewer_page.hpp"
#include "support/test_support.hpp"

using namespace mdn::test;

TEST(Report, NumbersEqualEvalCleanAndEveryPartIsWritten) {
  MDN_REQUIRE_DATA(data);
  const std::string d = temp_dir("report"), clean = data + "/cmu/02/02_01.bvh";
  ASSERT_EQ(run_mdn({"noise", clean, d + "/noisy.bvh", "--sigma", "0.1", "--seed", "3"}).exit_code, 0);
  ASSERT_EQ(run_mdn({"denoise", d + "/noisy.bvh", d + "/gauss.bvh", "--method", "gaussian:sigma=2"}).exit_code, 0);
  ASSERT_EQ(run_mdn({"denoise", d + "/noisy.bvh", d + "/lap.bvh", "--method", "laplacian"}).exit_code, 0);
  const RunResult rep = run_mdn({"report", "--clean", clean, "--noisy", d + "/noisy.bvh", "--denoised", d + "/gauss.bvh", d + "/lap.bvh",
                                 "--labels", "gauss,lap", "--out", d + "/rep"});
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  const RunResult ev = run_mdn({"-q", "eval", "--clean", clean, "--noisy", d + "/noisy.bvh", "--denoised", d + "/gauss.bvh", d + "/lap.bvh",
                                "--labels", "gauss,lap", "--json", d + "/eval.json"});
  ASSERT_EQ(ev.exit_code, 0) << ev.err;
  const auto a = nlohmann::json::parse(read_text(d + "/rep/metrics.json"))["rows"];
  const auto b = nlohmann::json::parse(read_text(d + "/eval.json"))["rows"];
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a[i]["method"], b[i]["method"]);
    for (const char* k : {"mse", "grad", "lap", "mpjpe_mm", "accel", "mpjpe_p95_mm", "mpjpe_max_mm", "foot_skate_mm", "foot_skating_ratio", "penetration",
                          "penetration_mm"})
      EXPECT_NEAR(a[i][k].get<double>(), b[i][k].get<double>(), 1e-12 * (1 + std::abs(b[i][k].get<double>()))) << i << " " << k;
  }
  // The denoised rows are better than the noisy one: the numbers are not placeholders.
  EXPECT_LT(a[1]["mpjpe_mm"].get<double>(), a[0]["mpjpe_mm"].get<double>());
  EXPECT_LT(a[1]["foot_skate_mm"].get<double>(), a[0]["foot_skate_mm"].get<double>());
  for (const char* f : {"report.html", "report.md", "metrics.json", "render.gif", "filmstrip.png", "curves.png", "mpjpe_per_joint.png",
                        "speed_acceleration.png", "feet.png"})
    EXPECT_TRUE(file_exists(d + "/rep/" + f)) << f;
  const std::string html = read_text(d + "/rep/report.html");
  EXPECT_NE(html.find("data:image/gif;base64,"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  // Each column's best method is marked, and the recommended one is the lowest in MPJPE.
  EXPECT_NE(html.find("<td class=\"best\">"), std::string::npos);
  const std::string lowest = a[1]["mpjpe_mm"].get<double>() <= a[2]["mpjpe_mm"].get<double>() ? "gauss" : "lap";
  EXPECT_NE(html.find("Recommended: " + lowest + ": the lowest MPJPE mm of the 2 methods"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(read_text(d + "/rep/metrics.json"))["recommended"], lowest);
  // The 3D viewer is on the page where its script was built (viewer/test/browser_test.mjs opens it).
  if (mdn::viewer_available()) {
    EXPECT_NE(html.find("id=\"mdn-viewer-data\""), std::string::npos);
  } else {
    EXPECT_NE(html.find("3D viewer left out"), std::string::npos);
  }
}

TEST(Demo, WritesTheReportWithItsNotesAndPrintsTheSummary) {
  const std::string d = temp_dir("demo");
  const RunResult r = run_mdn({"demo", "--out", d + "/demo", "--seconds", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("best"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("vs noisy"), std::string::npos) << r.out;
  const std::string html = read_text(d + "/demo/report.html");
  EXPECT_NE(html.find("Noise: the paper's"), std::string::npos);
  // Where the sample came from is said on the page: a real clip, or a synthesised one.
  EXPECT_TRUE(html.find("Sample: ") != std::string::npos || html.find("synthesised") != std::string::npos);
  const auto m = nlohmann::json::parse(read_text(d + "/demo/metrics.json"));
  EXPECT_GE(m["rows"].size(), 2u);  // noisy and at least the best classical filter (and the learned methods of a LibTorch build)
}
