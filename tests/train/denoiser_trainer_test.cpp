// Training a neural denoiser end to end on a few real clips (the gated bigru on the noise
// mixture): the same seed on one thread gives the same curve; a run stopped after its first
// epoch and resumed continues exactly as the uninterrupted one; the saved model loads, denoises,
// and its sidecar records the command, the gate and the noise draw (spikes and dropped frames,
// without jitter); bad options exit 2. The skeleton-agnostic graph denoiser trains on two
// skeletons in one run (CMU and Bandai folders, each split by its own rule) and serves a third;
// fine-tuned from a model (--init) for streams, it streams another skeleton as `mdn stream` and
// gives the same bytes offline. Trained on keypoint tracks made from the same clips
// (--keypoints), the graph network denoises a 2D track of another layout, and refuses rotations.
#include <gtest/gtest.h>

#include <filesystem>

#include "mdn/io/bvh.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/nn/agnostic_model.hpp"
#include "mdn/nn/denoiser_model.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> train_args(const std::string& data, const std::string& out, int epochs) {
  return {"-q",           "train-denoiser", "--data",   data,          "--out",        out,     "--epochs", std::to_string(epochs),
          "--steps",      "6",              "--batch",  "4",           "--window",     "30",    "--hidden", "16",
          "--layers",     "1",              "--gate",   "--base-sigma", "1",           "--noise", "mixture",
          "--mixture-noises", "spikes,dropout", "--mixture-jitter", "none", "--sigma-draw", "log",     "--sigma-min",  "0.002", "--seed",  "3",
          "--threads",    "1"};
}

}  // namespace

TEST(DenoiserTraining, AStoppedRunResumesToTheUninterruptedCurve) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("denoiser_out");
  nlohmann::json h_full;
  ASSERT_NO_FATAL_FAILURE(expect_reproducible_training([&](const std::string& m) { return train_args(d, m, 3); }, out, 3, &h_full));

  auto first = train_args(d, out + "/stopped.pt", 3);
  first.insert(first.end(), {"--stop-after", "1"});
  const RunResult s = run_mdn(first);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  ASSERT_EQ(training_history(out + "/stopped.pt").size(), 1u);
  ASSERT_NO_FATAL_FAILURE(expect_resume_continues(train_args(d, out + "/stopped.pt", 3), out + "/stopped.pt", 3, h_full, {"loss", "val_mse"}));

  const DenoiserModel m = DenoiserModel::load(out + "/stopped.pt");
  EXPECT_TRUE(m.sidecar.at("config").at("gate").get<bool>());
  EXPECT_EQ(m.sidecar.at("training").at("mixture_jitter"), "none");
  EXPECT_EQ(m.sidecar.at("training").at("mixture_noises"), nlohmann::json({"spikes", "dropout"}));
  EXPECT_NE(m.sidecar.at("command").get<std::string>().find("--gate"), std::string::npos);
  // The trained model denoises a whole clip of the test split through the command line.
  const std::string clip = (fs::path(d) / "08_01.bvh").string(), clean = out + "/clean.bvh";
  const RunResult den = run_mdn({"-q", "denoise", clip, clean, "--method", "neural", "--model", out + "/stopped.pt"});
  ASSERT_EQ(den.exit_code, 0) << den.err;
  EXPECT_TRUE(file_exists(clean));
}

TEST(DenoiserTraining, BadOptionsExitWithCode2) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("denoiser_bad");
  auto jitter = train_args(d, out + "/a.pt", 1);
  jitter[std::find(jitter.begin(), jitter.end(), "--mixture-jitter") - jitter.begin() + 1] = "wide";
  const RunResult a = run_mdn(jitter);
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_NE(a.err.find("--mixture-jitter"), std::string::npos) << a.err;
  auto kinds = train_args(d, out + "/c.pt", 1);
  kinds[std::find(kinds.begin(), kinds.end(), "--mixture-noises") - kinds.begin() + 1] = "spikes,gaussian";
  const RunResult c = run_mdn(kinds);
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.err.find("--mixture-noises"), std::string::npos) << c.err;
  EXPECT_FALSE(file_exists(out + "/c.pt"));
  auto gate = train_args(d, out + "/b.pt", 1);
  gate[std::find(gate.begin(), gate.end(), "--base-sigma") - gate.begin() + 1] = "0";
  const RunResult b = run_mdn(gate);
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_NE(b.err.find("gate"), std::string::npos) << b.err;
  EXPECT_FALSE(file_exists(out + "/a.pt"));
  EXPECT_FALSE(file_exists(out + "/b.pt"));
  // Data-parallel options that cannot work fail at once, before the ranks would wait for each other.
  for (const auto& [extra, says] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--world-size", "3", "--rank", "0"}, "--batch"}, {{"--world-size", "2", "--rank", "2"}, "--rank"},
           {{"--world-size", "2", "--master", "nohost"}, "--master"}}) {
    auto a = train_args(d, out + "/ddp.pt", 1);
    a.insert(a.end(), extra.begin(), extra.end());
    const RunResult r = run_mdn(a);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  }
  EXPECT_FALSE(file_exists(out + "/ddp.pt"));
}

TEST(DenoiserTraining, TheGraphDenoiserTrainsOnTwoSkeletonsAndServesAnUnseenOne) {
  MDN_REQUIRE_DATA(data);
  // CMU clips and Bandai clips (train styles active and normal, validation happy, test angry) in
  // one run; the model then denoises a Mixamo-style file of another skeleton, joint names and rate.
  const std::string cmu = small_cmu_data(data), bandai = temp_dir("bandaidata"), out = temp_dir("graph_out");
  for (const char* c : {"dataset-1_walk_active_001.bvh", "dataset-1_walk_normal_001.bvh", "dataset-1_walk_happy_001.bvh",
                        "dataset-1_walk_angry_001.bvh"})
    fs::create_symlink(fs::absolute(fs::path(data) / "bandai" / c), fs::path(bandai) / c);
  const RunResult t = run_mdn({"-q", "train-denoiser", "--arch", "graph", "--data", cmu, "--data", bandai, "--out", out + "/g.pt",
                               "--epochs", "1", "--steps", "3", "--batch", "4", "--hidden", "8", "--layers", "1", "--base-sigma", "1",
                               "--threads", "1"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto side = nlohmann::json::parse(read_text(out + "/g.json"));
  EXPECT_TRUE(side.at("agnostic").get<bool>());
  EXPECT_EQ(side.at("config").at("temporal"), "fc");
  EXPECT_EQ(side.at("config").at("base_sigma"), 1.0);
  ASSERT_EQ(side.at("data").size(), 2u);
  EXPECT_EQ(side.at("data")[0].at("noise_space"), "axis-angle");
  EXPECT_EQ(side.at("data")[1].at("noise_space"), "rotation");
  EXPECT_EQ(side.at("data")[1].at("train_clips").size(), 2u) << "active and normal train, happy validates, angry tests";
  ASSERT_EQ(side.at("metrics").size(), 2u);
  for (const auto& m : side.at("metrics")) EXPECT_GT(m.at("val_mpjpe_mm").get<double>(), 0) << m;

  const std::string clip = data + "/other/animated_drawings/fair1_dab.bvh", clean = out + "/clean.bvh";
  const RunResult den = run_mdn({"denoise", clip, clean, "--method", "neural", "--model", out + "/g.pt"});
  ASSERT_EQ(den.exit_code, 0) << den.err;
  EXPECT_EQ(read_bvh(clean).num_frames(), read_bvh(clip).num_frames());
}

TEST(DenoiserTraining, TheKeypointDenoiserTrainsOnMocapAndServesAnother2DLayout) {
  MDN_REQUIRE_DATA(data);
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string cmu = small_cmu_data(data), bandai = temp_dir("kp_bandaidata"), out = temp_dir("kp_graph_out");
  for (const char* c : {"dataset-1_walk_active_001.bvh", "dataset-1_walk_happy_001.bvh", "dataset-1_walk_angry_001.bvh"})
    fs::create_symlink(fs::absolute(fs::path(data) / "bandai" / c), fs::path(bandai) / c);
  const RunResult t = run_mdn({"-q", "train-denoiser", "--arch", "graph", "--keypoints", "h36m-17", "--data", cmu, "--data", bandai,
                               "--out", out + "/k.pt", "--epochs", "1", "--steps", "3", "--batch", "4", "--hidden", "8", "--layers", "1",
                               "--two-d-share", "0.5", "--threads", "1"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto side = nlohmann::json::parse(read_text(out + "/k.json"));
  EXPECT_EQ(side.at("domain"), "keypoints");
  EXPECT_EQ(side.at("trained_layout"), "h36m-17");
  ASSERT_EQ(side.at("metrics").size(), 2u);
  for (const auto& m : side.at("metrics")) {
    EXPECT_GT(m.at("val_mpjpe_mm").get<double>(), 0) << m;
    EXPECT_NEAR(m.at("val_noisy_mpjpe_mm").get<double>(), 60, 15) << "the validation noise: the estimator preset at 1.5x";
  }
  // A COCO-17 2D track (pixels, 25 frames, one point missing for a while): same shape, the
  // missing point missing again, the rest finite and near the input.
  numpy("t = np.arange(25)[:, None, None]; k = np.arange(17)[None, :, None]; c = np.arange(2)[None, None, :]\n"
        "x = 300 + 120 * np.sin(1.3 * k + 2 * c) + 10 * np.sin(0.2 * t + k) + np.random.default_rng(1).normal(0, 2, (25, 17, 2))\n"
        "x[5:9, 3] = np.nan\nnp.save('" + out + "/coco2d.npy', x)");
  const RunResult den = run_mdn({"denoise", out + "/coco2d.npy", out + "/coco2d_out.npy", "--layout", "coco-17", "--dims", "2", "--method", "neural",
                                 "--model", out + "/k.pt"});
  ASSERT_EQ(den.exit_code, 0) << den.err;
  EXPECT_EQ(numpy("a = np.load('" + out + "/coco2d.npy'); b = np.load('" + out + "/coco2d_out.npy')\n"
                  "print(b.shape, np.isnan(b[5:9, 3]).all(), np.isfinite(np.delete(b.reshape(25 * 17, 2), [5 * 17 + 3, 6 * 17 + 3, 7 * 17 + 3, 8 * 17 + 3], 0)).all(), "
                  "np.nanmax(np.abs(a - b)) < 100)"),
            "(25, 17, 2) True True True\n");
  const std::string bvh = data + "/other/animated_drawings/fair1_dab.bvh";
  const RunResult rot = run_mdn({"denoise", bvh, out + "/no.bvh", "--method", "neural", "--model", out + "/k.pt"});
  EXPECT_EQ(rot.exit_code, 2);
  EXPECT_NE(rot.err.find(bvh), std::string::npos) << rot.err;
  EXPECT_NE(rot.err.find("keypoint"), std::string::npos) << rot.err;
  EXPECT_FALSE(fs::exists(out + "/no.bvh"));
}

namespace {

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

torch::OrderedDict<std::string, torch::Tensor> model_parameters(const std::string& path) {
  if (AgnosticModel::is_agnostic(path)) return AgnosticModel::load(path).net->named_parameters();
  return DenoiserModel::load(path).members.at(0)->named_parameters();
}

double largest_parameter_difference(const std::string& a, const std::string& b) {
  const auto pa = model_parameters(a), pb = model_parameters(b);
  EXPECT_EQ(pa.size(), pb.size());
  double d = 0;
  for (const auto& p : pa) d = std::max(d, (p.value() - pb[p.key()]).abs().max().item<double>());
  return d;
}

}  // namespace

TEST(DenoiserTraining, AGraphModelFineTunesForStreamsAndStreamsAnySkeleton) {
  MDN_REQUIRE_DATA(data);
  const std::string bandai = temp_dir("bandai_stream_data"), out = temp_dir("graph_stream_out");
  for (const char* c : {"dataset-1_walk_active_001.bvh", "dataset-1_walk_normal_001.bvh", "dataset-1_walk_happy_001.bvh"})
    fs::create_symlink(fs::absolute(fs::path(data) / "bandai" / c), fs::path(bandai) / c);
  const std::vector<std::string> common = {"-q", "train-denoiser", "--arch", "graph", "--data", bandai, "--epochs", "1", "--steps", "2",
                                           "--batch", "2", "--threads", "1"};
  const RunResult offline = run_mdn(with(common, {"--out", out + "/g.pt", "--hidden", "8", "--layers", "1", "--base-sigma", "1"}));
  ASSERT_EQ(offline.exit_code, 0) << offline.err;
  // --init takes the model's shape (the --hidden given is not read) and weights: at lr 0 nothing moves.
  const RunResult still = run_mdn(with(common, {"--out", out + "/still.pt", "--init", out + "/g.pt", "--stream", "--lookahead", "2", "--hidden", "16", "--lr", "0"}));
  ASSERT_EQ(still.exit_code, 0) << still.err;
  EXPECT_EQ(largest_parameter_difference(out + "/g.pt", out + "/still.pt"), 0.0);
  const RunResult tuned = run_mdn(with(common, {"--out", out + "/s.pt", "--init", out + "/g.pt", "--stream", "--lookahead", "2"}));
  ASSERT_EQ(tuned.exit_code, 0) << tuned.err;
  EXPECT_GT(largest_parameter_difference(out + "/g.pt", out + "/s.pt"), 0.0);
  const auto side = nlohmann::json::parse(read_text(out + "/s.json"));
  EXPECT_EQ(side.at("config").at("hidden"), 8);
  EXPECT_EQ(side.at("config").at("stream_lookahead"), 2);
  EXPECT_EQ(side.at("training").at("init"), out + "/g.pt");
  EXPECT_FALSE(side.at("inference").at("tta").get<bool>()) << "time reversal cannot stream";

  // Another skeleton than it was tuned on (a Mixamo-style rig, 30 fps), streamed and offline alike.
  const std::string clip = data + "/other/animated_drawings/fair1_dab.bvh";
  const RunResult streamed = run_shell(mdn_command({"-q", "stream", "--method", "mdn-agnostic-stream:lookahead=1", "--model", out + "/s.pt"}) + " < '" +
                                       clip + "'");
  ASSERT_EQ(streamed.exit_code, 0) << streamed.err;
  const RunResult den = run_mdn({"-q", "denoise", clip, out + "/offline.bvh", "--method", "mdn-agnostic-stream:lookahead=1", "--model", out + "/s.pt"});
  ASSERT_EQ(den.exit_code, 0) << den.err;
  EXPECT_EQ(streamed.out, read_text(out + "/offline.bvh"));
  EXPECT_EQ(read_bvh(out + "/offline.bvh").num_frames(), read_bvh(clip).num_frames());
  const RunResult refused = run_mdn({"-q", "denoise", clip, out + "/no.bvh", "--method", "mdn-agnostic-stream", "--model", out + "/g.pt"});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("g.pt: was not trained for streams"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out + "/no.bvh"));
  const RunResult bad = run_mdn(with(common, {"--out", out + "/b.pt", "--arch", "bigru", "--stream"}));
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
}

// Data-parallel training (issue 20): two ranks, one thread each, train what one process trains on
// the same global batch (to float rounding: the all-reduce sums in another order), rank 0 alone
// writes, the bigru and the graph denoiser alike.
TEST(DenoiserTraining, TwoRanksTrainWhatOneProcessTrainsOnTheSameGlobalBatch) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("denoiser_ddp");
  const std::vector<std::vector<std::string>> recipes = {
      train_args(d, "", 2),
      {"-q", "train-denoiser", "--arch", "graph", "--data", d, "--epochs", "2", "--steps", "3", "--batch", "4", "--hidden", "8", "--layers", "1",
       "--base-sigma", "1", "--seed", "5", "--threads", "1"}};
  for (size_t k = 0; k < recipes.size(); ++k) {
    auto args = recipes[k];
    auto out_at = std::find(args.begin(), args.end(), "--out");
    if (out_at != args.end()) args.erase(out_at, out_at + 2);
    const std::string tag = out + "/r" + std::to_string(k);
    const RunResult one = run_mdn(with(args, {"--out", tag + "_one.pt"}));
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const std::string master = "127.0.0.1:" + std::to_string(free_tcp_port());
    const RunResult two = run_two_ranks([&](int r) {
      return with(args, {"--out", tag + (r ? "_rank1.pt" : "_two.pt"), "--world-size", "2", "--rank", std::to_string(r), "--master", master});
    });
    ASSERT_EQ(two.exit_code, 0) << two.err;
    EXPECT_FALSE(fs::exists(tag + "_rank1.pt") || fs::exists(tag + "_rank1.ckpt")) << "rank 1 wrote";
    EXPECT_LT(largest_parameter_difference(tag + "_one.pt", tag + "_two.pt"), 1e-5) << recipes[k][3];
    const auto h1 = training_history(tag + "_one.pt"), h2 = training_history(tag + "_two.pt");
    ASSERT_EQ(h1.size(), h2.size());
    for (size_t e = 0; e < h1.size(); ++e) EXPECT_NEAR(h2[e]["loss"].get<double>(), h1[e]["loss"].get<double>(), 1e-5 * std::abs(h1[e]["loss"].get<double>()));
  }
}

TEST(DenoiserTraining, AKilledRankStopsTheOtherWithAMessageAndBothResume) {
  MDN_REQUIRE_DATA(data);
  const std::string d = small_cmu_data(data), out = temp_dir("denoiser_ddp_kill");
  auto args = train_args(d, out + "/m.pt", 3);
  args[std::find(args.begin(), args.end(), "--steps") - args.begin() + 1] = "150";
  const std::string master = "127.0.0.1:" + std::to_string(free_tcp_port());
  const auto rank = [&](int r) { return with(args, {"--world-size", "2", "--rank", std::to_string(r), "--master", master, "--dist-timeout", "60"}); };
  const std::string seal = out + "/m.ckpt/epoch_000001.seal";
  const RunResult killed = run_shell("(" + mdn_command(rank(1)) + " & one=$!; " + mdn_command(rank(0)) + " & zero=$!; until [ -e '" + seal +
                                     "' ] || ! kill -0 $zero 2>/dev/null; do sleep 0.01; done; kill -9 $one; start=$(date +%s); wait $zero; code=$?; "
                                     "echo \"rank0 exit $code after $(( $(date +%s) - start )) s\"; exit 0)");
  ASSERT_NE(killed.out.find("rank0 exit 1 "), std::string::npos) << killed.out << killed.err;
  const int after = std::stoi(killed.out.substr(killed.out.find(" after ") + 7));
  EXPECT_LE(after, 20) << "rank 0 took " << after << " s to notice";
  EXPECT_NE(killed.err.find("mdn: error: rank 0 of 2: "), std::string::npos) << killed.err;
  EXPECT_EQ(std::count(killed.err.begin(), killed.err.end(), '\n'), 1) << "one line, not c10d's log as well: " << killed.err;
  ASSERT_GE(training_history(out + "/m.pt").size(), 1u);
  ASSERT_LT(training_history(out + "/m.pt").size(), 3u) << "the run ended before the kill; the test needs a longer epoch";
  const RunResult resumed = run_two_ranks([&](int r) { return with(rank(r), {"--resume"}); });
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(training_history(out + "/m.pt").size(), 3u);
}
