#include "mdn/nn/denoiser_model.hpp"

#include <filesystem>

#include "mdn/denoise/windowing.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/nn/prior.hpp"

namespace mdn {

std::string DenoiserModel::sidecar_path(const std::string& model_path) {
  return std::filesystem::path(model_path).replace_extension(".json").string();
}

void DenoiserModel::save(const std::string& path) const {
  AtomicOutput out(path);
  torch::serialize::OutputArchive a;
  DenoiserNet n = net;
  n->save(a);
  a.save_to(out.temp_path());
  write_json_file(sidecar_path(path), sidecar);
  out.commit();
}

DenoiserModel DenoiserModel::load(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "no such model file");
  const std::string side = sidecar_path(path);
  if (!std::filesystem::exists(side, ec)) throw InputError(path, "has no sidecar " + side + " (a model is NAME.pt plus NAME.json)");
  DenoiserModel m;
  m.sidecar = read_json_file(side);
  if (m.sidecar.value("kind", "") != "mdn-denoiser") throw InputError(side, "is not an mdn denoiser sidecar (kind is not 'mdn-denoiser')");
  static_cast<PoseSpace&>(m) = PoseSpace::from_json(m.sidecar, side);
  DenoiserNetConfig cfg;
  Vae source{nullptr};
  try {
    cfg = DenoiserNetConfig::from_json(m.sidecar.at("config"));
    if (cfg.input_dim != 3 * static_cast<int>(m.body_joints.size())) throw InputError(side, "input_dim does not match the body joints");
    if (cfg.arch == "lstm-sinusoid" || cfg.arch == "bigru-prior") {
      const auto& pc = m.sidecar.at("prior_config");
      VaeConfig vc;
      vc.input_dim = pc.at("input_dim").get<int>();
      vc.latent = pc.at("latent").get<int>();
      vc.hidden = pc.at("hidden").get<int>();
      vc.blocks = pc.at("blocks").get<int>();
      vc.linear_path = pc.at("linear_path").get<bool>();
      source = Vae(vc);
    }
    m.net = DenoiserNet(cfg, source);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(side, std::string("bad denoiser sidecar: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(side, std::string("bad denoiser sidecar: ") + e.what());
  }
  try {
    torch::serialize::InputArchive a;
    a.load_from(path);
    m.net->load(a);
  } catch (const c10::Error& e) {
    throw InputError(path, "is not a LibTorch model archive matching its sidecar (" + std::string(e.what_without_backtrace()).substr(0, 160) + ")");
  }
  m.net->eval();
  return m;
}

torch::Tensor DenoiserModel::denoise_batch(const torch::Tensor& windows) const {
  torch::NoGradGuard ng;
  DenoiserNet n = net;
  return n->forward(windows).first;
}

PoseMatrix DenoiserModel::denoise(const PoseMatrix& noisy) const {
  const int T = net->config().window;
  return denoise_windowed(noisy, T, T / 3, BatchWindowFunction([&](const std::vector<Track>& ws) {
                            auto batch = torch::empty({static_cast<int64_t>(ws.size()), T, noisy.cols()});
                            for (size_t i = 0; i < ws.size(); ++i) batch[i].copy_(to_tensor(ws[i]));
                            const auto out = denoise_batch(batch);
                            std::vector<Track> res;
                            for (size_t i = 0; i < ws.size(); ++i) res.push_back(to_matrix(out[i]));
                            return res;
                          }));
}

}  // namespace mdn
