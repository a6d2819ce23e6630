// Training the learned foot-contact detector end to end on a few real clips: the same seed gives
// the same curve; a run stopped after its first epoch and resumed continues exactly as the
// uninterrupted one; the detector it writes
// reads back and detects contacts on a noisy clip; with keypoint windows it trains on them and
// validates on them too; --ensemble joins trained detectors; bad options and folders exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "mdn/feet/contact_net.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/noise/noise_model.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

std::vector<std::string> contact_args(const std::string& data, const std::string& out, int epochs) {
  return {"-q", "train-contacts", "--data", data, "--out", out, "--epochs", std::to_string(epochs), "--windows", "30", "--sigmas", "0.05,0.15",
          "--validation-windows", "20", "--hidden", "8", "--batch", "64", "--seed", "4", "--threads", "1"};
}

}  // namespace

TEST(ContactTraining, AStoppedRunResumesToTheUninterruptedCurveAndItsDetectorDetects) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("contacts_out");
  nlohmann::json h_full;
  ASSERT_NO_FATAL_FAILURE(expect_reproducible_training([&](const std::string& m) { return contact_args(d, m, 3); }, out, 3, &h_full));
  for (const auto& e : h_full) EXPECT_GT(e["validation"][0]["val_agreement"].get<double>(), 0.5);
  auto first = contact_args(d, out + "/stopped.json", 3);
  first.insert(first.end(), {"--stop-after", "1"});
  const RunResult s = run_mdn(first);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  ASSERT_EQ(training_history(out + "/stopped.json").size(), 1u);
  ASSERT_NO_FATAL_FAILURE(expect_resume_continues(contact_args(d, out + "/stopped.json", 3), out + "/stopped.json", 3, h_full, {"loss", "val_objective"}, 0));
  const nlohmann::json j = nlohmann::json::parse(read_text(out + "/stopped.json"));
  EXPECT_EQ(j.at("hidden"), 8);
  EXPECT_GE(j.at("training").at("best_epoch").get<int>(), 1);
  EXPECT_LE(std::abs(j.at("threshold").get<double>()), 1.0);  // chosen on its validation windows
  EXPECT_EQ(j.at("training").at("correlated_sigmas"), nlohmann::json::array({0.05, 0.1}));
  const ContactNet net = read_contact_net(out + "/stopped.json");

  // Its detection on a noisy clip of the test split is its own, not the thresholds'.
  const Motion clean = read_bvh(std::filesystem::path(d) / "08_01.bvh");
  std::vector<int> body;
  for (int j = 1; j < clean.num_joints(); ++j) body.push_back(j);
  NoiseSpec noise;
  noise.sigma = 0.1;
  const Motion noisy = noisy_motion(clean, body, noise, 1);
  const FootRig rig = find_foot_rig(noisy.skeleton());
  ContactOptions o;
  o.net = &net;
  const FootContacts learned = detect_contacts(noisy, rig, o);
  o.learned = false;
  const FootContacts rule = detect_contacts(noisy, rig, o);
  ASSERT_EQ(learned.points(), 4);
  EXPECT_NE(learned.on, rule.on);
}

TEST(ContactTraining, KeypointWindowsAreTrainedAndValidatedOn) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("contacts_keypoints");
  ASSERT_EQ(run_mdn(contact_args(d, out + "/plain.json", 1)).exit_code, 0);
  auto args = contact_args(d, out + "/kp.json", 1);
  args.insert(args.end(), {"--keypoint-scales", "1"});
  const RunResult r = run_mdn(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json plain = nlohmann::json::parse(read_text(out + "/plain.json")), kp = nlohmann::json::parse(read_text(out + "/kp.json"));
  const auto& validation = kp.at("training").at("validation");
  ASSERT_EQ(validation.size(), 3u);  // the objective's two, then the correlated noise's, reported
  EXPECT_EQ(validation[1].at("folder").get<std::string>(), d + " keypoints");
  EXPECT_GT(validation[1].at("val_agreement").get<double>(), 0.5);
  EXPECT_EQ(validation[2].at("folder").get<std::string>(), d + " correlated");
  EXPECT_GT(validation[2].at("val_agreement").get<double>(), 0.5);
  EXPECT_EQ(kp.at("training").at("keypoint_scales"), nlohmann::json::array({1.0}));
  EXPECT_NE(kp.at("in_w"), plain.at("in_w"));  // the same seed: the keypoint windows changed what it learned
  args.back() = "0";
  const RunResult bad = run_mdn(args);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--keypoint-scales"), std::string::npos) << bad.err;
  auto drift = contact_args(d, out + "/bad.json", 1);
  drift.insert(drift.end(), {"--correlated-sigmas", "0.1,-1"});
  const RunResult bad_drift = run_mdn(drift);
  EXPECT_EQ(bad_drift.exit_code, 2);
  EXPECT_NE(bad_drift.err.find("--correlated-sigmas"), std::string::npos) << bad_drift.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/bad.json"));
}

TEST(ContactTraining, BadOptionsExitWithCode2) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("contacts_bad");
  auto zero = contact_args(d, out + "/a.json", 1);
  zero[std::find(zero.begin(), zero.end(), "--hidden") - zero.begin() + 1] = "0";
  const RunResult a = run_mdn(zero);
  EXPECT_EQ(a.exit_code, 2);
  const RunResult b = run_mdn(contact_args(out + "/nowhere", out + "/b.json", 1));
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("nowhere"), std::string::npos) << b.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/a.json"));
  EXPECT_FALSE(std::filesystem::exists(out + "/b.json"));
}

TEST(ContactTraining, AnEnsembleJoinsTrainedDetectorsAndChoosesItsThreshold) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("contacts_ensemble");
  auto second = contact_args(d, out + "/b.json", 1);
  second[std::find(second.begin(), second.end(), "--seed") - second.begin() + 1] = "5";
  ASSERT_EQ(run_mdn(contact_args(d, out + "/a.json", 1)).exit_code, 0);
  ASSERT_EQ(run_mdn(second).exit_code, 0);
  const std::vector<std::string> join = {"-q", "train-contacts", "--data", d, "--validation-windows", "20", "--out", out + "/ab.json", "--ensemble",
                                         out + "/a.json," + out + "/b.json"};
  const RunResult r = run_mdn(join);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json a = nlohmann::json::parse(read_text(out + "/a.json")), b = nlohmann::json::parse(read_text(out + "/b.json"));
  const nlohmann::json ab = nlohmann::json::parse(read_text(out + "/ab.json"));
  ASSERT_EQ(ab.at("members").size(), 2u);
  EXPECT_EQ(ab["members"][0].at("in_w"), a.at("in_w"));
  EXPECT_EQ(ab["members"][1].at("layers"), b.at("layers"));
  EXPECT_LE(std::abs(ab.at("threshold").get<double>()), 1.0);
  const auto& validation = ab.at("training").at("validation");
  ASSERT_EQ(validation.size(), 2u);  // the objective's, then the correlated noise's
  EXPECT_GT(validation[0].at("val_agreement").get<double>(), 0.5);
  EXPECT_EQ(ab.at("training").at("members")[1].at("seed"), 5);
  const ContactNet net = read_contact_net(out + "/ab.json");
  EXPECT_EQ(net.members.size(), 2u);

  // Fewer than two members, a member that is an ensemble, a missing one, the ensemble written over
  // a member: exit 2, nothing written.
  const auto join_into = [&](const std::string& file, const std::string& members) {
    auto args = join;
    args[std::find(args.begin(), args.end(), "--out") - args.begin() + 1] = out + "/" + file;
    args.back() = members;
    return run_mdn(args);
  };
  EXPECT_EQ(join_into("x.json", out + "/a.json").exit_code, 2);
  const RunResult n = join_into("x.json", out + "/ab.json," + out + "/a.json");
  EXPECT_EQ(n.exit_code, 2);
  EXPECT_NE(n.err.find("ab.json"), std::string::npos) << n.err;
  const RunResult m = join_into("b.json", out + "/a.json," + out + "/nowhere.json");  // over an existing file
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.err.find("nowhere.json"), std::string::npos) << m.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(out + "/b.json")), b);
  EXPECT_FALSE(std::filesystem::exists(out + "/x.json"));
  const RunResult o = join_into("a.json", out + "/a.json," + out + "/b.json");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("is one of the members"), std::string::npos) << o.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(out + "/a.json")), a);
}
