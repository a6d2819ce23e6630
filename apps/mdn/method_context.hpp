// How commands turn a method name into a configured method: the model flags (--prior, --model,
// --threads) and the shipped models folder.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "commands.hpp"

namespace mdn::cli {

struct ModelFlags {
  std::string prior;
  std::string model;
  int threads = 1;
};

void add_model_flags(CLI::App* cmd, ModelFlags& flags);
MethodContext method_context(const ModelFlags& flags);
/// InputError for an unknown method or bad parameters.
std::unique_ptr<const Method> make_method(const Cli& cli, const std::string& spec, const ModelFlags& flags);
/// The shipped models folder (MDN_MODELS, else the source tree's models/).
std::string models_dir();

}  // namespace mdn::cli
