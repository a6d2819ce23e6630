// mdn eval-prior --model PATH [--model PATH2 ...] --data DIR: reconstruction of each split, next
// to a linear PCA of the same latent size fitted on the training split.
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/nn/prior_eval.hpp"
#include "mdn/nn/torch_threads.hpp"
#include "mdn/train/prior_data.hpp"

namespace mdn::cli {

void add_eval_prior(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("eval-prior", "Measure a pose prior's reconstruction on the train, validation and test splits");
  struct Options {
    std::vector<std::string> models;
    std::string data, json_out;
    int threads = 1;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--model", opt->models, "Prior model(s) (NAME.pt with NAME.json)")->required();
  cmd->add_option("--data", opt->data, "Folder of clips")->required();
  cmd->add_option("--json", opt->json_out, "Also write the figures as JSON");
  cmd->add_option("--threads", opt->threads, "LibTorch threads")->capture_default_str();
  cmd->callback([opt, &cli] {
    set_torch_threads(opt->threads);
    std::vector<Prior> priors;
    for (const auto& m : opt->models) priors.push_back(Prior::load(m));
    const Prior& first = priors.front();
    PriorData d = PriorData::load_with_joints(opt->data, DatasetOptions{}, joint_names(first.skeleton, first.body_joints), cli.quiet);
    for (size_t i = 0; i < priors.size(); ++i) priors[i].match_clip(d.skeleton, opt->data + " (first clip)");
    const Pca pca = Pca::fit(stack_rows(d.train), first.latent_dim());
    auto pos = [&](const PoseMatrix& p) { return prior_positions_mm(first, p); };
    nlohmann::json rows = nlohmann::json::array();
    fmt::print("| model | split | frames | MSE | MPJPE mm | latent step mean | latent step CV |\n|---|---|---|---|---|---|---|\n");
    const std::vector<std::pair<std::string, const std::vector<PoseMatrix>*>> splits = {
        {"train", &d.train}, {"validation", &d.validation}, {"test", &d.test}};
    for (const auto& [name, clips] : splits) {
      if (clips->empty()) continue;
      for (size_t i = 0; i < priors.size(); ++i) {
        const auto f = prior_figures(priors[i], *clips);
        fmt::print("| {} | {} | {} | {:.5f} | {:.1f} | {:.3f} | {:.3f} |\n", opt->models[i], name, f.frames, f.mse, f.mpjpe_mm, f.latent_step_mean, f.latent_step_cv);
        rows.push_back({{"model", opt->models[i]}, {"split", name}, {"frames", f.frames}, {"mse", f.mse}, {"mpjpe_mm", f.mpjpe_mm},
                        {"latent_step_mean", f.latent_step_mean}, {"latent_step_cv", f.latent_step_cv}});
      }
      const auto f = pca_figures(pca, *clips, pos);
      const std::string pname = fmt::format("PCA {} (fit on train)", first.latent_dim());
      fmt::print("| {} | {} | {} | {:.5f} | {:.1f} | {:.3f} | {:.3f} |\n", pname, name, f.frames, f.mse, f.mpjpe_mm, f.latent_step_mean, f.latent_step_cv);
      rows.push_back({{"model", pname}, {"split", name}, {"frames", f.frames}, {"mse", f.mse}, {"mpjpe_mm", f.mpjpe_mm},
                      {"latent_step_mean", f.latent_step_mean}, {"latent_step_cv", f.latent_step_cv}});
    }
    if (!opt->json_out.empty()) write_json_file(opt->json_out, {{"data", opt->data}, {"rows", rows}});
  });
}

}  // namespace mdn::cli
