// Inference speed on one thread. (1) The paper's lstm-sinusoid at the shipped sizes and at the
// paper's sizes (hidden 512, 3 layers, 84 harmonics), run by our LibTorch code and, in the same
// run, by the PyTorch reference script bench/torch_reference_lstm_sinusoid.py (same layers, same
// sizes, random weights; counter `pytorch_fps`, 0 when /usr/bin/python3 with torch is absent).
// (2) The shipped default model (models/mdn-denoiser.pt) on a whole 1800-frame track through
// the windowed, cross-faded, test-time-augmented path users run; frames per second as items/s.
// (3) The skeleton-agnostic model on a 22-joint skeleton and the keypoint model
// (models/mdn-keypoints.pt) on a 17-point h36m-17 track, the same way (issue 16: 20,000 frames/s).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/nn/agnostic_model.hpp"
#include "mdn/nn/denoiser_model.hpp"
#include "mdn/nn/malloc_policy.hpp"
#include "mdn/nn/torch_threads.hpp"

using namespace mdn;

namespace {

// One intra-op thread and freed memory kept for reuse: what the standard registry sets for every learned method.
void as_the_registry_runs_models() {
  set_torch_threads(1);
  keep_freed_memory_for_reuse();
}

struct Sizes {
  int hidden, layers, fc, harmonics;
  double f0;
};
const Sizes kSizes[] = {{128, 3, 256, 16, 0.25}, {512, 3, 512, 84, 0.17}};

double pytorch_fps(const Sizes& s, int batch) {
  const std::string script = std::string(MDN_SOURCE_DIR) + "/bench/torch_reference_lstm_sinusoid.py";
  const std::string cmd = "/usr/bin/python3 " + script + " --hidden " + std::to_string(s.hidden) + " --layers " + std::to_string(s.layers) +
                          " --fc " + std::to_string(s.fc) + " --harmonics " + std::to_string(s.harmonics) + " --f0 " + std::to_string(s.f0) +
                          " --batch " + std::to_string(batch) + " --reps 3 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return 0;
  char buf[512] = {0};
  std::string out;
  while (fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  const auto k = out.find("\"frames_per_second\": ");
  return k == std::string::npos ? 0.0 : std::stod(out.substr(k + 21));
}

void BM_LstmSinusoidInference(benchmark::State& state) {
  as_the_registry_runs_models();
  const Sizes& s = kSizes[state.range(0)];
  const int batch = 64;
  DenoiserNetConfig c;
  c.arch = "lstm-sinusoid";
  c.hidden = s.hidden;
  c.layers = s.layers;
  c.fc = s.fc;
  c.sinusoid.harmonics = s.harmonics;
  c.sinusoid.f0 = s.f0;
  VaeConfig vc;
  vc.input_dim = 48;
  vc.latent = 28;
  vc.hidden = 512;
  vc.blocks = 3;
  vc.linear_path = true;
  DenoiserNet net(c, Vae(vc));
  net->eval();
  torch::NoGradGuard ng;
  const auto x = 0.3 * torch::randn({batch, 60, 48});
  net->forward(x);
  for (auto _ : state) benchmark::DoNotOptimize(net->forward(x).first);
  state.SetItemsProcessed(state.iterations() * batch * 60);
  state.counters["pytorch_fps"] = pytorch_fps(s, batch);
  state.SetLabel(s.hidden == 128 ? "shipped sizes" : "paper sizes");
}
BENCHMARK(BM_LstmSinusoidInference)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DefaultModelWholeTrack(benchmark::State& state) {
  as_the_registry_runs_models();
  const std::string path = std::string(MDN_SOURCE_DIR) + "/models/mdn-denoiser.pt";
  if (!std::ifstream(path)) {
    state.SkipWithError("models/mdn-denoiser.pt is absent");
    return;
  }
  auto model = DenoiserModel::load(path);
  model.tta = state.range(0) != 0;
  const int T = 1800;
  const int D = static_cast<int>(model.config().input_dim);
  PoseMatrix y(T, D);
  for (int t = 0; t < T; ++t)
    for (int d = 0; d < D; ++d) y(t, d) = 0.4 * std::sin(0.05 * t * (1 + d % 5) + d) + 0.05 * std::cos(1.3 * t + d);
  for (auto _ : state) benchmark::DoNotOptimize(model.denoise(y));
  state.SetItemsProcessed(state.iterations() * T);
  state.SetLabel(model.tta ? "with test-time augmentation" : "single pass");
}
BENCHMARK(BM_DefaultModelWholeTrack)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// The skeleton-agnostic model on Bandai's 22-joint skeleton (20 body joints below a static root
// and the hips), an 1800-frame track, as the model ships (its own test-time augmentation setting).
Skeleton bandai_shaped_skeleton() {
  std::vector<Joint> j;
  const std::vector<Channel> rot = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  auto add = [&](const std::string& name, int parent, Vec3 offset) {
    j.push_back({name, parent, offset, rot});
    return static_cast<int>(j.size()) - 1;
  };
  const int root = add("joint_Root", -1, Vec3::Zero()), hips = add("Hips", root, Vec3(0, 94, 0));
  int spine = add("Spine", hips, Vec3(0, 15, 0));
  spine = add("Chest", spine, Vec3(0, 9, 0));
  const int neck = add("Neck", spine, Vec3(0, 16, 0));
  add("Head", neck, Vec3(0, 6, 0));
  for (const char* side : {"_L", "_R"}) {
    const double s = side[1] == 'L' ? 1 : -1;
    int a = add(std::string("Shoulder") + side, spine, Vec3(s * 4, 14, 0));
    a = add(std::string("UpperArm") + side, a, Vec3(s * 12, 0, 0));
    a = add(std::string("LowerArm") + side, a, Vec3(s * 27, 0, 0));
    add(std::string("Hand") + side, a, Vec3(s * 24, 0, 0));
    int l = add(std::string("UpperLeg") + side, hips, Vec3(s * 9, -5, 0));
    l = add(std::string("LowerLeg") + side, l, Vec3(0, -42, 0));
    l = add(std::string("Foot") + side, l, Vec3(0, -41, 0));
    add(std::string("Toes") + side, l, Vec3(0, -6, 12));
  }
  return Skeleton(j, {});
}

void BM_AgnosticModelWholeTrack(benchmark::State& state) {
  as_the_registry_runs_models();
  const std::string path = std::string(MDN_SOURCE_DIR) + "/models/mdn-agnostic.pt";
  if (!std::ifstream(path)) {
    state.SkipWithError("models/mdn-agnostic.pt is absent");
    return;
  }
  const auto model = AgnosticModel::load(path);
  const Skeleton sk = bandai_shaped_skeleton();
  std::vector<int> body;
  for (int k = 2; k < sk.num_joints(); ++k) body.push_back(k);
  const int T = 1800, D = 3 * static_cast<int>(body.size());
  PoseMatrix y(T, D);
  for (int t = 0; t < T; ++t)
    for (int d = 0; d < D; ++d) y(t, d) = 0.5 * (d % 3 == 0) + 0.4 * std::sin(0.05 * t * (1 + d % 5) + d) + 0.05 * std::cos(1.3 * t + d);
  for (auto _ : state) benchmark::DoNotOptimize(model.denoise(y, sk, body));
  state.SetItemsProcessed(state.iterations() * T);
  state.SetLabel(std::to_string(sk.num_joints()) + " joints, " + (model.tta ? "with" : "without") + " test-time augmentation");
}
BENCHMARK(BM_AgnosticModelWholeTrack)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_KeypointModelWholeTrack(benchmark::State& state) {
  as_the_registry_runs_models();
  const std::string path = std::string(MDN_SOURCE_DIR) + "/models/mdn-keypoints.pt";
  if (!std::ifstream(path)) {
    state.SkipWithError("models/mdn-keypoints.pt is absent");
    return;
  }
  const auto model = AgnosticModel::load(path);
  const auto layout = named_layout("h36m-17", 3);
  const int T = 1800, C = 3 * layout->num_points();
  Track y(T, C);
  for (int t = 0; t < T; ++t)
    for (int d = 0; d < C; ++d) y(t, d) = 400 * std::sin(0.7 * d) + 80 * std::sin(0.05 * t * (1 + d % 5) + d) + 5 * std::cos(1.3 * t + d);
  for (auto _ : state) benchmark::DoNotOptimize(model.denoise_keypoints(y, *layout));
  state.SetItemsProcessed(state.iterations() * T);
  state.SetLabel(std::to_string(layout->num_points()) + " points (h36m-17, 3D), " + (model.tta ? "with" : "without") + " test-time augmentation");
}
BENCHMARK(BM_KeypointModelWholeTrack)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
