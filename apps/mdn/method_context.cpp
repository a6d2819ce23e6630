#include "method_context.hpp"

#include "mdn/util/install_paths.hpp"
#ifdef MDN_WITH_TORCH
#include "mdn/nn/torch_threads.hpp"
#endif

namespace mdn::cli {

void add_model_flags(CLI::App* cmd, ModelFlags& f) {
  cmd->add_option("--prior", f.prior, "VAE prior for latent methods (default: the shipped one)");
  cmd->add_option("--model", f.model, "Trained denoiser model for neural methods (default: the shipped one)");
  cmd->add_option("--threads", f.threads, "LibTorch threads")->capture_default_str();
}

std::string models_dir() { return default_models_dir(); }

MethodContext method_context(const ModelFlags& f) {
  MethodContext c;
  c.prior = f.prior;
  c.model = f.model;
  c.threads = f.threads;
  return c;
}

std::unique_ptr<const Method> make_method(const Cli& cli, const std::string& spec, const ModelFlags& flags) {
#ifdef MDN_WITH_TORCH
  if (flags.threads != 1) set_torch_threads(flags.threads);  // --threads (main sets one thread)
#endif
  return cli.registry.make(spec, method_context(flags));
}

}  // namespace mdn::cli
