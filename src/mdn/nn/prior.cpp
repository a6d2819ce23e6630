#include "mdn/nn/prior.hpp"

#include <filesystem>

#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/skeleton_json.hpp"

namespace mdn {

torch::Tensor to_tensor(const Eigen::MatrixXd& m) {
  auto t = torch::empty({m.rows(), m.cols()}, torch::kFloat32);
  auto a = t.accessor<float, 2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) a[r][c] = static_cast<float>(m(r, c));
  return t;
}

Eigen::MatrixXd to_matrix(const torch::Tensor& tin) {
  auto t = tin.detach().to(torch::kCPU, torch::kFloat64).contiguous();
  if (t.dim() == 1) t = t.unsqueeze(0);
  t = t.reshape({-1, t.size(-1)});
  Eigen::MatrixXd m(t.size(0), t.size(1));
  auto a = t.accessor<double, 2>();
  for (int64_t r = 0; r < t.size(0); ++r)
    for (int64_t c = 0; c < t.size(1); ++c) m(r, c) = a[r][c];
  return m;
}

std::string Prior::sidecar_path(const std::string& model_path) {
  return std::filesystem::path(model_path).replace_extension(".json").string();
}

void Prior::describe_into_sidecar() {
  const auto& c = vae->config();
  sidecar["kind"] = "mdn-prior";
  sidecar["format_version"] = 1;
  write_json(sidecar);
  sidecar["config"] = c.to_json();
  sidecar["alpha"] = alpha;
}

void Prior::save(const std::string& model_path) const {
  AtomicOutput out(model_path);
  torch::serialize::OutputArchive a;
  Vae v = vae;
  v->save(a);
  a.save_to(out.temp_path());
  write_json_file(sidecar_path(model_path), sidecar);
  out.commit();
}

Prior Prior::load(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "no such model file");
  const std::string side = sidecar_path(path);
  if (!std::filesystem::exists(side, ec)) throw InputError(path, "has no sidecar " + side + " (a prior is NAME.pt plus NAME.json)");
  Prior p;
  p.sidecar = read_json_file(side);
  try {
    if (p.sidecar.value("kind", "") != "mdn-prior") throw InputError(side, "is not an mdn prior sidecar (kind is not 'mdn-prior')");
    static_cast<PoseSpace&>(p) = PoseSpace::from_json(p.sidecar, side);
    p.alpha = p.sidecar.value("alpha", 0.0);
    const VaeConfig vc = VaeConfig::from_json(p.sidecar.at("config"));
    if (vc.input_dim != 3 * static_cast<int>(p.body_joints.size())) throw InputError(side, "input_dim does not match the body joints");
    p.vae = Vae(vc);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(side, std::string("bad prior sidecar: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(side, std::string("bad prior sidecar: ") + e.what());
  }
  try {
    torch::serialize::InputArchive a;
    a.load_from(path);
    p.vae->load(a);
  } catch (const c10::Error& e) {
    throw InputError(path, "is not a LibTorch model archive matching its sidecar (" + std::string(e.what_without_backtrace()).substr(0, 160) + ")");
  }
  p.vae->eval();
  p.fk = TorchFk(p.skeleton, p.body_joints, p.fixed_rotations);
  return p;
}

Eigen::MatrixXd Prior::encode_mean(const PoseMatrix& pose) const {
  torch::NoGradGuard ng;
  Vae v = vae;
  return to_matrix(v->encode(to_tensor(pose)).first);
}

PoseMatrix Prior::decode(const Eigen::MatrixXd& z) const {
  torch::NoGradGuard ng;
  Vae v = vae;
  return to_matrix(v->decode(to_tensor(z)));
}

}  // namespace mdn
