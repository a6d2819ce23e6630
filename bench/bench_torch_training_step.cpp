// Where a training step of the neural denoiser spends its time (one thread): the recurrent
// network forward + backward, and the differentiable FK of the loss forward + backward, on a
// batch of 64 windows of 60 frames of the CMU body pose (48 values, 43 joints).
#include <benchmark/benchmark.h>

#include "mdn/nn/denoiser_nets.hpp"
#include "mdn/nn/torch_fk.hpp"
#include "mdn/nn/torch_threads.hpp"

using namespace mdn;

namespace {

Skeleton cmu_like() {
  // A 43-joint chain-and-branches skeleton with the CMU depth structure: 16 body joints, the rest fixed.
  std::vector<Joint> j;
  auto add = [&](const std::string& n, int p, bool rot) {
    Joint x;
    x.name = n;
    x.parent = p;
    x.offset = Vec3(0.01 * (j.size() % 5), 0.1, 0.0);
    if (rot) x.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    j.push_back(x);
    return static_cast<int>(j.size()) - 1;
  };
  const int hip = add("hip", -1, true);
  int c = add("abdomen", hip, true);
  c = add("chest", c, true);
  int n = add("neck", c, true);
  n = add("head", n, true);
  add("eyeL", n, true);
  add("eyeR", n, true);
  for (const char* side : {"r", "l"}) {
    int a = add(std::string(side) + "Collar", c, true);
    a = add(std::string(side) + "Shldr", a, true);
    a = add(std::string(side) + "ForeArm", a, true);
    a = add(std::string(side) + "Hand", a, true);
    for (int f = 0; f < 5; ++f) add(std::string(side) + "F" + std::to_string(f) + "b", add(std::string(side) + "F" + std::to_string(f) + "a", a, true), true);
  }
  for (const char* side : {"r", "l"}) {
    int a = add(std::string(side) + "Buttock", hip, true);
    a = add(std::string(side) + "Thigh", a, true);
    a = add(std::string(side) + "Shin", a, true);
    add(std::string(side) + "Foot", a, true);
  }
  return Skeleton(j, {}, 10.0);
}

struct Setup {
  Setup() {
    set_torch_threads(1);
    sk = cmu_like();
    for (const char* n : {"abdomen", "chest", "neck", "head", "rShldr", "rForeArm", "rHand", "lShldr", "lForeArm", "lHand", "rThigh", "rShin",
                          "rFoot", "lThigh", "lShin", "lFoot"})
      body.push_back(sk.find(n));
    fk = TorchFk(sk, body, std::vector<Quat>(sk.num_joints(), Quat::Identity()));
  }
  Skeleton sk;
  std::vector<int> body;
  TorchFk fk;
};

Setup& setup() {
  static Setup s;
  return s;
}

// Forward + backward of a batch of 64 windows through a network built from `c`.
void run_forward_backward(benchmark::State& state, const DenoiserNetConfig& c) {
  setup();
  DenoiserNet net(c, Vae(nullptr));
  const auto x = 0.3 * torch::randn({64, 60, 48});
  for (auto _ : state) {
    auto [y, aux] = net->forward(x);
    y.pow(2).mean().backward();
  }
  state.SetItemsProcessed(state.iterations() * 64 * 60);
}

void BM_BiGruForwardBackward(benchmark::State& state) {
  DenoiserNetConfig c;
  c.arch = "bigru";
  c.hidden = static_cast<int>(state.range(0));
  run_forward_backward(state, c);
}
BENCHMARK(BM_BiGruForwardBackward)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

void BM_MixerForwardBackward(benchmark::State& state) {
  DenoiserNetConfig c;
  c.arch = "mixer";
  c.hidden = static_cast<int>(state.range(0));
  c.layers = 4;
  c.fc = 128;
  run_forward_backward(state, c);
}
BENCHMARK(BM_MixerForwardBackward)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

void BM_FkForwardBackward(benchmark::State& state) {
  auto& s = setup();
  auto x = (0.3 * torch::randn({64, 60, 48})).set_requires_grad(true);
  for (auto _ : state) {
    auto p = s.fk.positions(x);
    p.pow(2).mean().backward();
  }
  state.SetItemsProcessed(state.iterations() * 64 * 60);
}
BENCHMARK(BM_FkForwardBackward)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
