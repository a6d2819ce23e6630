// mdn ensemble --model A.pt --model B.pt [...] --out E.pt: one model file that averages the
// estimates of trained denoisers (nn/denoiser_model.hpp). Members must share the pose space and
// the window length; the new sidecar keeps every member's own sidecar and this command line.
#include <fmt/format.h>

#include <filesystem>

#include "command_line.hpp"
#include "commands.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/nn/denoiser_model.hpp"

namespace mdn::cli {

void add_ensemble(CLI::App& app) {
  auto* cmd = app.add_subcommand("ensemble", "Combine trained denoisers into one model that averages their estimates");
  static std::vector<std::string> models;
  static std::string out;
  static bool force = false;
  cmd->add_option("--model", models, "Trained denoiser models (NAME.pt with NAME.json), two or more")->required();
  cmd->add_option("--out", out, "The ensemble model to write (NAME.pt; its sidecar NAME.json is written beside it)")->required();
  cmd->add_flag("--force", force, "Allow OUT to be one of the members");
  cmd->callback([] {
    if (std::filesystem::path(out).extension() != ".pt") throw InputError(out, "a model file must end in .pt");
    std::vector<std::string> inputs;
    for (const auto& m : models) {
      inputs.push_back(m);
      inputs.push_back(DenoiserModel::sidecar_path(m));
    }
    ensure_writable_output(out, inputs, force);
    ensure_writable_output(DenoiserModel::sidecar_path(out), inputs, force);
    DenoiserModel e = DenoiserModel::ensemble(models);
    e.sidecar["command"] = command_line();
    e.save(out);
    if (!globals().quiet) fmt::print(stderr, "ensemble: {} networks from {} models -> {}\n", e.members.size(), models.size(), out);
  });
}

}  // namespace mdn::cli
