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
  return "gaussian";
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

Motion denoise_at_rate(Denoiser& d, const Motion& clip, const std::vector<int>& joints, double fps, const DenoiseMotionOptions& o) {
  if (fps <= 0 || std::abs(clip.fps() - fps) < 1e-6 * fps) return denoise_motion(d, clip, joints, o);
  // Denoise a resampled copy, then bring the change back to the clip's own frames by resampling
  // the denoised body pose at the original rate.
  Motion low = resample(clip, fps);
  Motion den = denoise_motion(d, low, joints, o);
  Motion back = resample(den, clip.fps());
  Motion out = clip;
  const int n = std::min(out.num_frames(), back.num_frames());
  for (int f = 0; f < out.num_frames(); ++f) {
    const int g = std::min(f, n - 1);
    for (int j : joints) out.rotation(f, j) = back.rotation(g, j);
    if (!o.keep_root) {
      out.rotation(f, 0) = back.rotation(g, 0);
      out.translation(f, 0) = back.translation(g, 0);
    }
  }
  return out;
}

Motion fill_nonfinite(const Motion& m, const std::string& name) {
  Motion out = m;
  const int F = m.num_frames(), J = m.num_joints();
  for (int j = 0; j < J; ++j) {
    auto bad = [&](int f) { return !m.rotation(f, j).coeffs().allFinite() || !m.translation(f, j).allFinite(); };
    int last_good = -1;
    for (int f = 0; f <= F; ++f) {
      if (f < F && bad(f)) continue;
      // frames (last_good, f) are missing
      for (int g = last_good + 1; g < f; ++g) {
        if (last_good < 0 && f >= F) throw InputError(name, "joint '" + m.skeleton().joint(j).name + "' has no finite frame to fill from");
        if (last_good < 0) {
          out.rotation(g, j) = m.rotation(f, j);
          out.translation(g, j) = m.translation(f, j);
        } else if (f >= F) {
          out.rotation(g, j) = m.rotation(last_good, j);
          out.translation(g, j) = m.translation(last_good, j);
        } else {
          const double w = static_cast<double>(g - last_good) / (f - last_good);
          out.rotation(g, j) = slerp(m.rotation(last_good, j), m.rotation(f, j), w);
          out.translation(g, j) = (1 - w) * m.translation(last_good, j) + w * m.translation(f, j);
        }
      }
      last_good = f;
    }
  }
  return out;
}

}  // namespace mdn::cli
