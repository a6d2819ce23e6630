#include "method_context.hpp"

#include <filesystem>

#include "mdn/data/pose_vector.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn::cli {

void add_model_flags(CLI::App* cmd, ModelFlags& f) {
  cmd->add_option("--prior", f.prior, "VAE prior for latent methods (default: the shipped one)");
  cmd->add_option("--model", f.model, "Trained denoiser model for neural methods (default: the shipped one)");
  cmd->add_option("--threads", f.threads, "LibTorch threads")->capture_default_str();
}

std::string models_dir() {
  if (const char* env = std::getenv("MDN_MODELS")) return env;
  return std::string(MDN_SOURCE_DIR) + "/models";
}

MethodContext method_context(const ModelFlags& f) {
  MethodContext c;
  c.prior = f.prior;
  c.model = f.model;
  c.models_dir = models_dir();
  c.threads = f.threads;
  return c;
}

std::unique_ptr<Denoiser> make_method(const std::string& spec, const ModelFlags& flags) {
  try {
    return method_registry().make(MethodSpec::parse(spec), method_context(flags));
  } catch (const std::invalid_argument& e) {
    throw InputError("--method", e.what());
  }
}

std::string default_method() {
  for (const std::string m : {"mdn-denoiser"}) {
    const MethodInfo* info = method_registry().find(m);
    if (info && std::filesystem::exists(models_dir() + "/" + m + ".pt")) return m;
  }
  return "laplacian";
}

std::vector<int> resolve_joints(const Denoiser& d, const Motion& clip, const std::vector<std::string>& names, const std::string& clip_name) {
  std::vector<std::string> want = names.empty() ? d.required_joints() : names;
  if (want.empty()) {
    auto j = default_body_joints(clip);
    if (j.empty()) throw InputError(clip_name, "no joint with three rotation channels moves in this clip: nothing to denoise");
    return j;
  }
  std::string missing;
  auto j = joints_by_name(clip.skeleton(), want, &missing);
  if (j.empty()) throw InputError(clip_name, "skeleton does not match the model: it has no joint '" + missing + "'");
  for (int k : j)
    if (!clip.skeleton().has_full_rotation(k))
      throw InputError(clip_name, "joint '" + clip.skeleton().joint(k).name + "' has no three rotation channels");
  return j;
}

}  // namespace mdn::cli
