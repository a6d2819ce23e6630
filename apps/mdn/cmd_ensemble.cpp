// mdn ensemble --model A.pt --model B.pt [...] --out E.pt: one model file that averages the
// estimates of trained denoisers (nn/denoiser_model.hpp). Members must share the pose space and
// the window length; the new sidecar keeps every member's own sidecar and this command line.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/nn/denoiser_model.hpp"

namespace mdn::cli {

void add_ensemble(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("ensemble", "Combine trained denoisers into one model that averages their estimates");
  struct Options {
    std::vector<std::string> models;
    std::string out;
    bool force = false;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--model", opt->models, "Trained denoiser models (NAME.pt with NAME.json), two or more")->required();
  cmd->add_option("--out", opt->out, "The ensemble model to write (NAME.pt; its sidecar NAME.json is written beside it)")->required();
  cmd->add_flag("--force", opt->force, "Allow OUT to be one of the members");
  cmd->callback([opt, &cli] {
    for (const auto& m : opt->models)
      if (std::filesystem::path(m).extension() == ".json")
        throw InputError(m, "not a denoiser model (NAME.pt); contact detectors are joined by mdn train-contacts --ensemble A.json,B.json --data DIR");
    if (std::filesystem::path(opt->out).extension() != ".pt") throw InputError(opt->out, "a model file must end in .pt");
    std::vector<std::string> inputs;
    for (const auto& m : opt->models) {
      inputs.push_back(m);
      inputs.push_back(DenoiserModel::sidecar_path(m));
    }
    ensure_writable_output(opt->out, inputs, opt->force);
    ensure_writable_output(DenoiserModel::sidecar_path(opt->out), inputs, opt->force);
    DenoiserModel e = DenoiserModel::ensemble(opt->models);
    e.sidecar["command"] = cli.command_line;
    e.save(opt->out);
    if (!cli.quiet) fmt::print(stderr, "ensemble: {} networks from {} models -> {}\n", e.members.size(), opt->models.size(), opt->out);
  });
}

}  // namespace mdn::cli
