// mdn train-prior --data DIR --out PATH: train the VAE pose prior (paper section 3).
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "training_flags.hpp"
#include "mdn/train/prior_trainer.hpp"

namespace mdn::cli {

void add_train_prior(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("train-prior", "Train the VAE pose prior on a folder of clips (PROTOCOL.md split)");
  struct Options {
    PriorTrainOptions o;
    std::string device = "cpu";
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--data", opt->o.data, "Folder of .bvh/.npz clips")->required();
  cmd->add_option("--out", opt->o.out, "Model path (NAME.pt; NAME.json is written beside it)")->required();
  cmd->add_option("--checkpoints", opt->o.checkpoints, "Checkpoint folder (default NAME.ckpt)");
  cmd->add_option("--epochs", opt->o.epochs, "Epochs")->capture_default_str();
  cmd->add_option("--batch", opt->o.batch, "Batch size")->capture_default_str();
  cmd->add_option("--latent", opt->o.vae.latent, "Latent size")->capture_default_str();
  cmd->add_option("--hidden", opt->o.vae.hidden, "Hidden width")->capture_default_str();
  cmd->add_option("--blocks", opt->o.vae.blocks, "Residual blocks per side")->capture_default_str();
  cmd->add_option("--linear-path", opt->o.vae.linear_path, "Add the PCA-initialised linear path (true/false)")->capture_default_str();
  cmd->add_option("--optimizer", opt->o.optimizer, "sgd (paper: Nesterov momentum 0.9) | adam")->capture_default_str();
  cmd->add_option("--lr", opt->o.lr, "Learning rate")->capture_default_str();
  cmd->add_option("--momentum", opt->o.momentum, "SGD momentum")->capture_default_str();
  cmd->add_option("--weight-decay", opt->o.weight_decay, "L2 weight decay")->capture_default_str();
  cmd->add_option("--schedule", opt->o.schedule, "cosine | constant | plateau")->capture_default_str();
  cmd->add_option("--w-kl", opt->o.w_kl, "Weight of the KL term")->capture_default_str();
  cmd->add_option("--w-rot", opt->o.w_rot, "Weight of the pose MSE")->capture_default_str();
  cmd->add_option("--w-pos", opt->o.w_pos, "Weight of the joint-position MSE (metres^2)")->capture_default_str();
  cmd->add_option("--w-grad", opt->o.w_grad, "Weight of L_grad (equation 2)")->capture_default_str();
  cmd->add_option("--input-noise", opt->o.input_noise, "Std of noise added to encoder inputs, radians")->capture_default_str();
  cmd->add_option("--position-metric", opt->o.position_metric, "Weight of joint positions in the metric of the linear path's initial fit (0: plain PCA)")->capture_default_str();
  cmd->add_option("--mirror", opt->o.mirror, "Augment with left/right mirrored poses (true/false)")->capture_default_str();
  add_training_run_flags(cmd, opt->o, opt->device);
  add_distributed_flags(cmd, opt->o.distributed);
  cmd->callback([opt, &cli] {
    check_training_device(opt->device);
    opt->o.quiet = cli.quiet;
    opt->o.command_line = cli.command_line;
    const auto r = train_prior(opt->o);
    if (!opt->o.quiet && resolve_distributed(opt->o.distributed).rank == 0)
      fmt::print(stderr, "train-prior: {} epochs in {:.0f} s; best validation objective {:.6f} at epoch {} -> {}\n", r.epochs_run, r.seconds,
                 r.best_val_objective, r.best_epoch, opt->o.out);
  });
}

}  // namespace mdn::cli
