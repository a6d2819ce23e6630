#include "mdn/nn/denoiser_model.hpp"

#include <filesystem>

#include "mdn/data/mirror.hpp"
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
  m.tta = m.sidecar.value("inference", nlohmann::json::object()).value("tta", m.sidecar.at("training").value("augment", false));
  return m;
}

torch::Tensor DenoiserModel::denoise_batch(const torch::Tensor& windows) const {
  torch::NoGradGuard ng;
  DenoiserNet n = net;
  return n->forward(windows).first;
}

PoseMatrix DenoiserModel::denoise(const PoseMatrix& noisy) const {
  const int T = net->config().window;
  const Mirror mirror = find_mirror(skeleton, body_joints);
  const bool augment = tta && mirror.valid;
  return denoise_windowed(noisy, T, T / 3, BatchWindowFunction([&](const std::vector<Track>& ws) {
                            const int64_t n = static_cast<int64_t>(ws.size()), k = augment ? 4 : 1;
                            auto batch = torch::empty({n * k, T, noisy.cols()});
                            for (int64_t i = 0; i < n; ++i) {
                              batch[i].copy_(to_tensor(ws[i]));
                              if (augment) {
                                const Track m = mirror_pose(ws[i], mirror);
                                batch[n + i].copy_(to_tensor(ws[i].colwise().reverse().eval()));
                                batch[2 * n + i].copy_(to_tensor(m));
                                batch[3 * n + i].copy_(to_tensor(m.colwise().reverse().eval()));
                              }
                            }
                            const auto out = denoise_batch(batch);
                            std::vector<Track> res;
                            for (int64_t i = 0; i < n; ++i) {
                              Track y = to_matrix(out[i]);
                              if (augment) {
                                y += to_matrix(out[n + i]).colwise().reverse().eval();
                                y += mirror_pose(to_matrix(out[2 * n + i]), mirror);  // the mirror is its own inverse
                                y += mirror_pose(to_matrix(out[3 * n + i]).colwise().reverse().eval(), mirror);
                                y /= 4.0;
                              }
                              res.push_back(y);
                            }
                            return res;
                          }));
}

}  // namespace mdn
