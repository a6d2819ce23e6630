#include "support/torch_models.hpp"

#include "mdn/nn/denoiser_model.hpp"
#include "support/test_support.hpp"

namespace mdn::test {

void save_model(const std::string& path, int seed, int window, std::vector<int> body) {
  torch::manual_seed(seed);
  DenoiserNetConfig c;
  c.arch = "bigru";
  c.input_dim = 3 * static_cast<int>(body.size());
  c.window = window;
  c.hidden = 6;
  c.layers = 1;
  c.base_sigma = 1.0;
  DenoiserModel m;
  m.skeleton = chain_skeleton();
  m.body_joints = body;
  m.fixed_rotations.assign(m.skeleton.num_joints(), Quat::Identity());
  DenoiserNet net(c, nullptr);
  {
    torch::NoGradGuard ng;  // a fresh bigru's read-out is zero (it starts as its Gaussian base): make the members differ
    for (auto& p : net->parameters()) p.add_(0.3 * torch::randn_like(p));
  }
  net->eval();
  m.members = {net};
  m.sidecar = {{"kind", "mdn-denoiser"}, {"format_version", 1}, {"config", c.to_json()}, {"training", {{"augment", false}}},
               {"command", "seed " + std::to_string(seed)}};
  m.write_json(m.sidecar);
  m.save(path);
}

}  // namespace mdn::test
