// The mdn command's subcommands. Each `add_<name>` registers one subcommand on the app, with its
// options (held by the subcommand's callback, not in statics) and a callback; callbacks throw
// mdn::InputError for bad input (exit 2) and anything else for failures (exit 1). `Cli` is what
// every subcommand shares: the global flags, the command line, and the one method registry.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "mdn/denoise/registry.hpp"

namespace mdn::cli {

struct Cli {
  bool quiet = false;
  std::string command_line;  // this process's, quoted, for model sidecars
  MethodRegistry registry;
};

/// `mdn --version`: the version and each model of the models folder or needed by a method (kind, format, size, CRC-32, users).
std::string version_text(const MethodRegistry& registry);
/// The exact command line, quoted where a shell would need it.
std::string quoted_command_line(int argc, char** argv);

void add_info(CLI::App& app, Cli& cli);
void add_convert(CLI::App& app, Cli& cli);
void add_noise(CLI::App& app, Cli& cli);
void add_denoise(CLI::App& app, Cli& cli);
void add_eval(CLI::App& app, Cli& cli);
void add_methods(CLI::App& app, Cli& cli);
void add_train_prior(CLI::App& app, Cli& cli);
void add_eval_prior(CLI::App& app, Cli& cli);
void add_train_denoiser(CLI::App& app, Cli& cli);
void add_train_contacts(CLI::App& app, Cli& cli);
void add_ensemble(CLI::App& app, Cli& cli);
void add_render(CLI::App& app, Cli& cli);
void add_plot(CLI::App& app, Cli& cli);
void add_report(CLI::App& app, Cli& cli);
void add_demo(CLI::App& app, Cli& cli);
void add_view(CLI::App& app, Cli& cli);
void add_stream(CLI::App& app, Cli& cli);

}  // namespace mdn::cli
