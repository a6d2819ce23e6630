// The mdn command's subcommands. Each `add_<name>` registers one subcommand on the app, with its
// options and a callback; callbacks throw mdn::InputError for bad input (exit 2) and anything
// else for failures (exit 1).
#pragma once

#include <CLI/CLI.hpp>

namespace mdn::cli {

struct Globals {
  bool quiet = false;
  int threads = 1;
};
Globals& globals();

void add_info(CLI::App& app);
void add_convert(CLI::App& app);
void add_noise(CLI::App& app);
void add_denoise(CLI::App& app);
void add_eval(CLI::App& app);
void add_methods(CLI::App& app);
void add_train_prior(CLI::App& app);
void add_eval_prior(CLI::App& app);
void add_train_denoiser(CLI::App& app);
void add_ensemble(CLI::App& app);
void add_render(CLI::App& app);
void add_plot(CLI::App& app);
void add_report(CLI::App& app);
void add_demo(CLI::App& app);

}  // namespace mdn::cli
