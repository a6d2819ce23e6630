// ACL-style regression of the shipped models: each entry of models/regression.json names a model,
// the command that measures it on the test split (`mdn eval` on the paper protocol of its "data"
// folder, CMU unless it says otherwise, streaming at "streaming" frames of lookahead where it
// says so; `mdn eval --keypoints LAYOUT` at the estimator noise times "noise_scale" for a keypoint
// model; or `mdn eval-prior`), and the largest figures it may show. A retrained or edited model that measures
// worse fails here. Skipped when the shared data is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

using namespace mdn::test;

namespace {

std::string fmt_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

const std::string kModels = std::string(MDN_SOURCE_DIR) + "/models";

nlohmann::json regression_entries() { return nlohmann::json::parse(read_text(kModels + "/regression.json")); }

void check_limits(const std::string& model, const nlohmann::json& figures, const nlohmann::json& limits) {
  for (const auto& [key, limit] : limits.items()) {
    ASSERT_TRUE(figures.contains(key)) << model << ": no figure " << key;
    EXPECT_LE(figures[key].get<double>(), limit.get<double>()) << model << ": " << key << " regressed";
  }
}

}  // namespace

TEST(ShippedModels, RegressionFileNamesEveryShippedModel) {
  // Every model of models/ (the ones methods load by name; models/cross/ holds the cross-dataset
  // study's, measured in docs/results.md) has an entry, by key or by its "model" field.
  const auto entries = regression_entries();
  std::set<std::string> named;
  for (const auto& [key, entry] : entries.items()) {
    named.insert(entry.value("model", key));
    EXPECT_TRUE(file_exists(kModels + "/" + entry.value("model", key))) << key;
  }
  int models = 0;
  for (const auto& e : std::filesystem::directory_iterator(kModels))
    if (e.path().extension() == ".pt") {
      ++models;
      EXPECT_TRUE(named.count(e.path().filename().string())) << e.path() << " has no entry in models/regression.json";
    }
  EXPECT_GE(models, 4);
}

TEST(ShippedModels, TestSplitFiguresStayWithinTheirThresholds) {
  MDN_REQUIRE_DATA(data);
  if (run_mdn({"methods"}).out.find("mdn-denoiser") == std::string::npos) GTEST_SKIP() << "this mdn was built without LibTorch";
  const std::string tmp = temp_dir("regression");
  const auto entries = regression_entries();
  for (const auto& [model, entry] : entries.items()) {
    // An entry's key is its model file unless it names one ("model"): one model, several folders.
    const std::string path = kModels + "/" + entry.value("model", model), json = tmp + "/" + model + ".json";
    RunResult r;
    if (entry.at("measure") == "eval-prior") {
      r = run_mdn({"-q", "eval-prior", "--model", path, "--data", data + "/" + entry.value("data", "cmu"), "--json", json});
    } else if (entry.at("measure") == "eval-keypoints") {  // keypoint tracks of a layout made from the test clips
      r = run_mdn({"-q", "eval", "--data", data + "/" + entry.value("data", "cmu"), "--keypoints", entry.at("layout").get<std::string>(), "--keypoint-scale",
                   fmt_number(entry.value("noise_scale", 1.0)), "--methods", entry.at("method").get<std::string>(), "--model", path, "--json", json});
    } else {
      std::vector<std::string> args = {"-q", "eval", "--data", data + "/" + entry.value("data", "cmu"), "--protocol", "paper", "--methods",
                                       entry.at("method").get<std::string>(), "--model", path, "--json", json};
      if (entry.contains("streaming")) {  // a streaming model, fed one frame at a time at its lookahead
        args.push_back("--streaming");
        args.push_back(std::to_string(entry.at("streaming").get<int>()));
      }
      r = run_mdn(args);
    }
    ASSERT_EQ(r.exit_code, 0) << model << ": " << r.err;
    const auto out = nlohmann::json::parse(read_text(json));
    nlohmann::json figures;
    for (const auto& row : out.at("rows"))
      if (entry.at("measure") == "eval-prior" ? (row.at("split") == "test" && row.at("model") == path) : true) figures = row;
    ASSERT_FALSE(figures.is_null()) << model << ": no test row in " << json;
    check_limits(model, figures, entry.at("max"));
  }
}
