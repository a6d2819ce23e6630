// Training the prior end to end on a few real clips: the same seed on one thread gives the same
// curve, a run killed after its first checkpoint resumes to exactly the uninterrupted curve,
// SIGKILL at random moments never leaves an unusable checkpoint, and bad inputs exit 2.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "mdn/io/skeleton_json.hpp"
#include "mdn/nn/prior.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> train_args(const std::string& data, const std::string& out, int epochs) {
  return {"-q", "train-prior", "--data", data, "--out", out, "--epochs", std::to_string(epochs), "--batch", "128", "--hidden", "256",
          "--optimizer", "adam", "--seed", "5", "--threads", "1"};
}

}  // namespace

TEST(PriorTraining, ResumeAfterAKillReproducesTheUninterruptedRun) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("prior_out");
  nlohmann::json h_full;
  ASSERT_NO_FATAL_FAILURE(expect_reproducible_training([&](const std::string& m) { return train_args(d, m, 3); }, out, 3, &h_full));
  // Killed right after the first checkpoint appears, then resumed.
  std::string cmd = "'" MDN_BINARY "'";
  for (const auto& a : train_args(d, out + "/killed.pt", 3)) cmd += " '" + a + "'";
  const std::string seal = out + "/killed.ckpt/epoch_000001.seal";
  const RunResult k = run_shell("(" + cmd + " & pid=$!; for i in $(seq 1 6000); do [ -f '" + seal +
                                "' ] && break; sleep 0.01; done; kill -9 $pid; wait $pid; exit 0)");
  ASSERT_TRUE(file_exists(seal)) << k.err;
  ASSERT_EQ(training_history(out + "/killed.pt").size(), 1u) << "the kill came after the second epoch; the test needs a slower run";
  ASSERT_NO_FATAL_FAILURE(expect_resume_continues(train_args(d, out + "/killed.pt", 3), out + "/killed.pt", 3, h_full, {"loss", "val_mse"}));
  // The saved model loads and its sidecar records the command and the data.
  const Prior p = Prior::load(out + "/killed.pt");
  EXPECT_NE(p.sidecar.at("command").get<std::string>().find("train-prior"), std::string::npos);
  EXPECT_EQ(p.sidecar.at("data").at("train_clips").size(), 6u);
  EXPECT_GT(p.alpha, 0.0);
}

TEST(PriorTraining, RandomKillsNeverLeaveAnUnusableCheckpoint) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("prior_kill");
  std::string cmd = "'" MDN_BINARY "'";
  for (const auto& a : train_args(d, out + "/p.pt", 4)) cmd += " '" + a + "'";
  cmd += " --resume";
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    const double delay = 4.0 + std::uniform_real_distribution<double>(0, 6)(rng);
    run_shell("(" + cmd + " & pid=$!; sleep " + std::to_string(delay) + "; kill -9 $pid; wait $pid; exit 0)");
  }
  const RunResult r = run_mdn({"train-prior", "--data", d, "--out", out + "/p.pt", "--epochs", "4", "--batch", "128", "--hidden", "32",
                               "--optimizer", "adam", "--seed", "5", "--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("unusable checkpoint"), std::string::npos) << r.err;
  EXPECT_EQ(training_history(out + "/p.pt").size(), 4u);
  // A checkpoint truncated by hand is detected and the previous one used.
  const auto ckpt = fs::path(out) / "p.ckpt";
  std::vector<fs::path> pts;
  for (auto& e : fs::directory_iterator(ckpt))
    if (e.path().extension() == ".pt") pts.push_back(e.path());
  std::sort(pts.begin(), pts.end());
  ASSERT_GE(pts.size(), 2u);
  fs::resize_file(pts.back(), fs::file_size(pts.back()) / 2);
  const RunResult r2 = run_mdn({"train-prior", "--data", d, "--out", out + "/p.pt", "--epochs", "5", "--batch", "128", "--hidden", "32",
                                "--optimizer", "adam", "--seed", "5", "--resume"});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_NE(r2.err.find("unusable checkpoint"), std::string::npos) << r2.err;
  EXPECT_NE(r2.err.find("resuming after epoch 3"), std::string::npos) << r2.err;
}

TEST(PriorTraining, BadInputsExitWithCode2) {
  const std::string d = temp_dir("prior_bad");
  write_text(d + "/notamodel.pt", "hello");
  write_text(d + "/notamodel.json", "{\"kind\": \"mdn-prior\"}");
  RunResult r = run_mdn({"eval-prior", "--model", d + "/notamodel.pt", "--data", d});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("notamodel.json"), std::string::npos) << r.err;
  write_text(d + "/nosidecar.pt", "x");
  r = run_mdn({"eval-prior", "--model", d + "/nosidecar.pt", "--data", d});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("has no sidecar"), std::string::npos) << r.err;
  fs::create_directories(d + "/empty");
  r = run_mdn({"train-prior", "--data", d + "/empty", "--out", d + "/x.pt"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds no .bvh or .npz clips"), std::string::npos) << r.err;
  // A shipped prior with a clip of another skeleton: the joint that differs is named.
  const std::string shipped = std::string(MDN_SOURCE_DIR) + "/models/cmu_prior.pt";
  if (file_exists(shipped)) {
    write_text(d + "/other.bvh",
               "HIERARCHY\nROOT hip\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
               "JOINT abdomen\n{\nOFFSET 0 20 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 5 0\n}\n}\n}\n"
               "MOTION\nFrames: 2\nFrame Time: 0.0333333\n0 0 0 0 0 0 1 2 3\n0 0 0 0 0 0 1 2 3\n");
    r = run_mdn({"denoise", d + "/other.bvh", d + "/o.bvh", "--method", "latent-interp-linear"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("has no joint 'chest'"), std::string::npos) << r.err;
    EXPECT_FALSE(file_exists(d + "/o.bvh"));
  }
}

// Data-parallel (issue 20): two ranks train the prior one process trains on the same global batch,
// the last, uneven batch of each epoch included (each rank's loss weighted by its share), with the
// noise one process draws for each sample.
TEST(PriorTraining, TwoRanksTrainThePriorOneProcessTrains) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("prior_ddp");
  auto args = train_args(d, out + "/one.pt", 2);
  args.insert(args.end(), {"--input-noise", "0.01"});
  // SGD: its step is linear in the gradient, so the all-reduce's rounding stays rounding. (Adam
  // divides by the gradient's running magnitude: on a near-zero gradient a rounding difference of
  // its sign moves a weight by up to 2 lr, which would hide a real difference in the noise.)
  args[std::find(args.begin(), args.end(), "--optimizer") - args.begin() + 1] = "sgd";
  args[std::find(args.begin(), args.end(), "--batch") - args.begin() + 1] = "127";  // odd: every step splits 63 / 64
  const RunResult one = run_mdn(args);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const std::string master = "127.0.0.1:" + std::to_string(free_tcp_port());
  const RunResult two = run_two_ranks([&](int r) {
    std::vector<std::string> a = args;
    a[std::find(a.begin(), a.end(), "--out") - a.begin() + 1] = out + (r ? "/rank1.pt" : "/two.pt");
    a.insert(a.end(), {"--world-size", "2", "--rank", std::to_string(r), "--master", master});
    return a;
  });
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_FALSE(fs::exists(out + "/rank1.pt") || fs::exists(out + "/rank1.ckpt")) << "rank 1 wrote";
  const Prior a = Prior::load(out + "/one.pt"), b = Prior::load(out + "/two.pt");
  const auto pa = a.vae->named_parameters(), pb = b.vae->named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  double largest = 0;
  for (const auto& p : pa) largest = std::max(largest, (p.value() - pb[p.key()]).abs().max().item<double>());
  EXPECT_LT(largest, 3e-8);  // measured 9.3e-10; weighting the uneven halves equally instead gives 2.7e-7
  const auto h1 = training_history(out + "/one.pt"), h2 = training_history(out + "/two.pt");
  ASSERT_EQ(h1.size(), 2u);
  ASSERT_EQ(h2.size(), 2u);
  for (size_t e = 0; e < 2; ++e) EXPECT_NEAR(h2[e]["val_mse"].get<double>(), h1[e]["val_mse"].get<double>(), 1e-6 + 1e-4 * h1[e]["val_mse"].get<double>());
}
