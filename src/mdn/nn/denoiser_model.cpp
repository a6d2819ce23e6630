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

namespace {

// One member's network, unloaded, from the sidecar object that holds its "config" (and its
// "prior_config" where the architecture carries the prior's decoder).
DenoiserNet build_net(const nlohmann::json& spec, int input_dim, const std::string& side) {
  try {
    const DenoiserNetConfig cfg = DenoiserNetConfig::from_json(spec.at("config"));
    if (cfg.input_dim != input_dim) throw InputError(side, "input_dim does not match the body joints");
    Vae source{nullptr};
    if (cfg.uses_prior_decoder()) source = Vae(VaeConfig::from_json(spec.at("prior_config")));
    return DenoiserNet(cfg, source);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(side, std::string("bad denoiser sidecar: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(side, std::string("bad denoiser sidecar: ") + e.what());
  }
}

std::string member_key(size_t i) { return "member" + std::to_string(i); }

// A model's sidecar less what describes the file as a whole (kind, format, pose space `space`,
// inference settings): what one member's network brings to an ensemble.
nlohmann::json member_sidecar(const nlohmann::json& sidecar, const nlohmann::json& space) {
  nlohmann::json member = nlohmann::json::object();
  for (const auto& [k, v] : sidecar.items())
    if (!space.contains(k) && k != "kind" && k != "format_version" && k != "inference") member[k] = v;
  return member;
}

}  // namespace

const DenoiserNetConfig& DenoiserModel::config() const {
  if (members.empty()) throw std::logic_error("DenoiserModel: no network");
  return members.front()->config();
}

void DenoiserModel::save(const std::string& path) const {
  if (members.empty()) throw std::logic_error("DenoiserModel::save: no network");
  AtomicOutput out(path);
  torch::serialize::OutputArchive a;
  if (members.size() == 1) {
    DenoiserNet n = members.front();
    n->save(a);
  } else {
    for (size_t i = 0; i < members.size(); ++i) {
      torch::serialize::OutputArchive sub;
      DenoiserNet n = members[i];
      n->save(sub);
      a.write(member_key(i), sub);
    }
  }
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
  const int input_dim = 3 * static_cast<int>(m.body_joints.size());
  const bool ensemble = m.sidecar.contains("members");
  if (ensemble) {
    const auto& list = m.sidecar.at("members");
    if (!list.is_array() || list.empty()) throw InputError(side, "\"members\" must be a non-empty list");
    for (const auto& spec : list) m.members.push_back(build_net(spec, input_dim, side));
    for (const auto& n : m.members)
      if (n->config().window != m.config().window) throw InputError(side, "members have different window lengths");
  } else {
    m.members.push_back(build_net(m.sidecar, input_dim, side));
  }
  try {
    torch::serialize::InputArchive a;
    a.load_from(path);
    if (!ensemble) {
      m.members.front()->load(a);
    } else {
      for (size_t i = 0; i < m.members.size(); ++i) {
        torch::serialize::InputArchive sub;
        if (!a.try_read(member_key(i), sub)) throw InputError(path, "has no network " + member_key(i) + " for its sidecar's member " + std::to_string(i + 1));
        m.members[i]->load(sub);
      }
    }
  } catch (const c10::Error& e) {
    throw InputError(path, "is not a LibTorch model archive matching its sidecar (" + std::string(e.what_without_backtrace()).substr(0, 160) + ")");
  }
  for (auto& n : m.members) n->eval();
  try {
    const auto inference = m.sidecar.value("inference", nlohmann::json::object());
    m.tta = inference.contains("tta") ? inference.at("tta").get<bool>() : m.sidecar.at("training").value("augment", false);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(side, std::string("bad denoiser sidecar: ") + e.what());
  }
  return m;
}

DenoiserModel DenoiserModel::ensemble(const std::vector<std::string>& paths) {
  if (paths.size() < 2) throw InputError("--model", "an ensemble needs at least two models");
  DenoiserModel e;
  nlohmann::json space, list = nlohmann::json::array();
  for (size_t i = 0; i < paths.size(); ++i) {
    DenoiserModel m = load(paths[i]);
    nlohmann::json s;
    m.write_json(s);
    if (i == 0) {
      static_cast<PoseSpace&>(e) = m;
      space = s;
      e.tta = m.tta;
    } else if (s != space) {
      throw InputError(paths[i], "has another pose space (skeleton, body joints or frame rate) than " + paths[0]);
    } else if (m.config().window != e.config().window) {
      throw InputError(paths[i], "has windows of " + std::to_string(m.config().window) + " frames, " + paths[0] + " of " +
                                     std::to_string(e.config().window));
    } else if ((m.config().arch == "gru-stream") != (e.config().arch == "gru-stream") || m.config().lookahead != e.config().lookahead) {
      throw InputError(paths[i], "streams differently from " + paths[0] + " (a streaming model joins only streaming models of its lookahead)");
    } else if (m.tta != e.tta) {
      throw InputError(paths[i], "differs from " + paths[0] + " in test-time augmentation");
    }
    if (m.sidecar.contains("members")) {
      for (const auto& sub : m.sidecar.at("members")) list.push_back(sub);
    } else {
      nlohmann::json member = member_sidecar(m.sidecar, s);
      member["source"] = paths[i];
      list.push_back(member);
    }
    e.members.insert(e.members.end(), m.members.begin(), m.members.end());
  }
  e.sidecar = {{"kind", "mdn-denoiser"}, {"format_version", 1}};
  e.write_json(e.sidecar);
  e.sidecar["members"] = list;
  e.sidecar["inference"] = {{"tta", e.tta}};
  return e;
}

torch::Tensor DenoiserModel::denoise_batch(const torch::Tensor& windows) const {
  torch::NoGradGuard ng;
  torch::Tensor sum;
  for (const auto& member : members) {
    DenoiserNet n = member;
    const auto y = n->forward(windows).first;
    sum = sum.defined() ? sum + y : y;
  }
  return members.size() == 1 ? sum : sum / static_cast<double>(members.size());
}

PoseMatrix DenoiserModel::denoise(const PoseMatrix& noisy) const {
  if (config().arch == "gru-stream") return to_matrix(denoise_batch(to_tensor(noisy).unsqueeze(0))[0]);  // one causal pass, no windows
  const int T = config().window;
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
