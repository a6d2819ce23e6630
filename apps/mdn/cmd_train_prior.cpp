// mdn train-prior --data DIR --out PATH: train the VAE pose prior (paper section 3).
#include <fmt/format.h>

#include "command_line.hpp"
#include "commands.hpp"
#include "mdn/train/prior_trainer.hpp"

namespace mdn::cli {

void add_train_prior(CLI::App& app) {
  auto* cmd = app.add_subcommand("train-prior", "Train the VAE pose prior on a folder of clips (PROTOCOL.md split)");
  static PriorTrainOptions o;
  static std::string device = "cpu";
  cmd->add_option("--data", o.data, "Folder of .bvh/.npz clips")->required();
  cmd->add_option("--out", o.out, "Model path (NAME.pt; NAME.json is written beside it)")->required();
  cmd->add_option("--checkpoints", o.checkpoints, "Checkpoint folder (default NAME.ckpt)");
  cmd->add_option("--epochs", o.epochs, "Epochs")->capture_default_str();
  cmd->add_option("--batch", o.batch, "Batch size")->capture_default_str();
  cmd->add_option("--latent", o.vae.latent, "Latent size")->capture_default_str();
  cmd->add_option("--hidden", o.vae.hidden, "Hidden width")->capture_default_str();
  cmd->add_option("--blocks", o.vae.blocks, "Residual blocks per side")->capture_default_str();
  cmd->add_option("--linear-path", o.vae.linear_path, "Add the PCA-initialised linear path (true/false)")->capture_default_str();
  cmd->add_option("--optimizer", o.optimizer, "sgd (paper: Nesterov momentum 0.9) | adam")->capture_default_str();
  cmd->add_option("--lr", o.lr, "Learning rate")->capture_default_str();
  cmd->add_option("--momentum", o.momentum, "SGD momentum")->capture_default_str();
  cmd->add_option("--weight-decay", o.weight_decay, "L2 weight decay")->capture_default_str();
  cmd->add_option("--schedule", o.schedule, "cosine | constant | plateau")->capture_default_str();
  cmd->add_option("--w-kl", o.w_kl, "Weight of the KL term")->capture_default_str();
  cmd->add_option("--w-rot", o.w_rot, "Weight of the pose MSE")->capture_default_str();
  cmd->add_option("--w-pos", o.w_pos, "Weight of the joint-position MSE (metres^2)")->capture_default_str();
  cmd->add_option("--w-grad", o.w_grad, "Weight of L_grad (equation 2)")->capture_default_str();
  cmd->add_option("--input-noise", o.input_noise, "Std of noise added to encoder inputs, radians")->capture_default_str();
  cmd->add_option("--position-metric", o.position_metric, "Weight of joint positions in the metric of the linear path's initial fit (0: plain PCA)")->capture_default_str();
  cmd->add_option("--mirror", o.mirror, "Augment with left/right mirrored poses (true/false)")->capture_default_str();
  cmd->add_option("--patience", o.patience, "Stop after N epochs without validation improvement (0: never)")->capture_default_str();
  cmd->add_option("--stop-after", o.stop_after, "Stop this run after N epochs (resume later)");
  cmd->add_option("--seed", o.seed, "Random seed")->capture_default_str();
  cmd->add_option("--threads", o.threads, "LibTorch intra-op threads")->capture_default_str();
  cmd->add_option("--device", device, "cpu | cuda")->capture_default_str();
  cmd->add_flag("--resume", o.resume, "Continue from the newest good checkpoint");
  cmd->callback([] {
    if (device != "cpu") throw std::runtime_error("--device " + device + ": this build trains on the CPU only");
    o.quiet = globals().quiet;
    o.command_line = command_line();
    const auto r = train_prior(o);
    if (!o.quiet)
      fmt::print(stderr, "train-prior: {} epochs in {:.0f} s; best validation objective {:.6f} at epoch {} -> {}\n", r.epochs_run, r.seconds,
                 r.best_val_objective, r.best_epoch, o.out);
  });
}

}  // namespace mdn::cli
