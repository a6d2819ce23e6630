// How commands turn a method name into a Denoiser: model flags (--prior, --model), the default
// method, and the body joints a method works on for a given clip.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "mdn/denoise/registry.hpp"

namespace mdn::cli {

struct ModelFlags {
  std::string prior;
  std::string model;
  int threads = 1;
};

void add_model_flags(CLI::App* cmd, ModelFlags& flags);
MethodContext method_context(const ModelFlags& flags);
/// InputError for an unknown method or bad parameters.
std::unique_ptr<Denoiser> make_method(const std::string& spec, const ModelFlags& flags);
/// The best shipped method (a learned one when its model is present, else the best classical filter).
std::string default_method();
/// The shipped models folder (MDN_MODELS, else the source tree's models/).
std::string models_dir();

std::vector<int> resolve_joints(const Denoiser& d, const Motion& clip, const std::vector<std::string>& names, const std::string& clip_name);
}  // namespace mdn::cli
