#include "mdn/nn/agnostic_model.hpp"

#include <filesystem>

#include "mdn/denoise/windowing.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/nn/denoiser_model.hpp"
#include "mdn/nn/keypoint_windows.hpp"
#include "mdn/nn/prior.hpp"

namespace mdn {

bool AgnosticModel::is_agnostic(const std::string& path) {
  std::error_code ec;
  const std::string side = DenoiserModel::sidecar_path(path);
  if (!std::filesystem::exists(side, ec)) return false;
  try {
    return read_json_file(side).value("agnostic", false);
  } catch (const std::exception&) {
    return false;
  }
}

void AgnosticModel::save(const std::string& path) const {
  AtomicOutput out(path);
  torch::serialize::OutputArchive a;
  AgnosticNet n = net;
  n->save(a);
  a.save_to(out.temp_path());
  write_json_file(DenoiserModel::sidecar_path(path), sidecar);
  out.commit();
}

AgnosticModel AgnosticModel::load(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "no such model file");
  const std::string side = DenoiserModel::sidecar_path(path);
  if (!std::filesystem::exists(side, ec)) throw InputError(path, "has no sidecar " + side + " (a model is NAME.pt plus NAME.json)");
  AgnosticModel m;
  m.sidecar = read_json_file(side);
  if (m.sidecar.value("kind", "") != "mdn-denoiser" || !m.sidecar.value("agnostic", false))
    throw InputError(side, "is not a skeleton-agnostic mdn denoiser sidecar");
  try {
    m.net = AgnosticNet(AgnosticNetConfig::from_json(m.sidecar.at("config")));
    m.tta = m.sidecar.value("inference", nlohmann::json::object()).value("tta", false);
    m.keypoints = m.sidecar.value("domain", "rotations") == "keypoints";
    m.overlap = m.sidecar.value("inference", nlohmann::json::object()).value("overlap", -1);
    if (m.overlap >= m.config().window) throw std::invalid_argument("the inference overlap must be below the window");
  } catch (const std::exception& e) {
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

PoseMatrix AgnosticModel::denoise(const PoseMatrix& noisy, const Skeleton& skeleton, const std::vector<int>& joints) const {
  const int T = config().window, K = static_cast<int>(joints.size());
  const JointGraph graph = JointGraph::of(skeleton, joints);
  AgnosticNet n = net;
  return denoise_windowed(noisy, T, window_overlap(), BatchWindowFunction([&](const std::vector<Track>& ws) {
                            torch::NoGradGuard ng;
                            const int64_t W = static_cast<int64_t>(ws.size());
                            std::vector<PoseMatrix> batch(ws.begin(), ws.end());
                            if (tta)
                              for (const auto& w : ws) batch.push_back(w.colwise().reverse());
                            auto q = n->denoise(batch, graph);  // [W k, T, K, 4]
                            if (tta) {
                              auto back = q.narrow(0, W, W).flip(1);
                              const auto fwd = q.narrow(0, 0, W);
                              back = back * torch::where((back * fwd).sum(-1, true) < 0, -torch::ones({1}), torch::ones({1}));
                              q = fwd + back;
                              q = q / q.norm(2, {-1}, true).clamp_min(1e-9);
                            }
                            const auto qd = q.to(torch::kDouble).contiguous();
                            auto acc = qd.accessor<double, 4>();
                            std::vector<Track> res;
                            for (int64_t i = 0; i < W; ++i) {
                              Track y(T, 3 * K);
                              for (int t = 0; t < T; ++t)
                                for (int j = 0; j < K; ++j) {
                                  const Quat est(acc[i][t][j][0], acc[i][t][j][1], acc[i][t][j][2], acc[i][t][j][3]);
                                  const Vec3 near = ws[i].block<1, 3>(t, 3 * j).transpose();
                                  y.block<1, 3>(t, 3 * j) = axis_angle_near(est.normalized(), near).transpose();
                                }
                              res.push_back(std::move(y));
                            }
                            return res;
                          }));
}

Track AgnosticModel::denoise_keypoints(const Track& noisy, const KeypointLayout& layout) const {
  const int T = config().window, D = layout.dims();
  const JointGraph graph = JointGraph::of(layout);
  AgnosticNet n = net;
  // Batches of a few windows: their activations stay in cache (a whole clip's do not).
  constexpr size_t kBatch = 8;
  return denoise_windowed(noisy, T, window_overlap(), BatchWindowFunction([&](const std::vector<Track>& ws) {
                            torch::NoGradGuard ng;
                            std::vector<Track> out;
                            for (size_t first = 0; first < ws.size(); first += kBatch) {
                              const size_t W = std::min(kBatch, ws.size() - first);
                              std::vector<Track> batch(ws.begin() + first, ws.begin() + first + W);
                              if (tta)
                                for (size_t i = 0; i < W; ++i) batch.push_back(ws[first + i].colwise().reverse());
                              const KeypointFrames c = canonical_keypoints(batch, D, graph);
                              std::vector<Track> est = keypoints_from_canonical(c, n->forward(c.windows, graph));
                              for (size_t i = 0; i < W; ++i) out.push_back(tta ? Track(0.5 * (est[i] + est[W + i].colwise().reverse())) : std::move(est[i]));
                            }
                            return out;
                          }));
}

}  // namespace mdn
