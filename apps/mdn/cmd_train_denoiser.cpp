// mdn train-denoiser --data DIR --prior PATH --arch NAME --out PATH: train a neural denoiser.
#include <fmt/format.h>

#include "command_line.hpp"
#include "commands.hpp"
#include "mdn/train/denoiser_trainer.hpp"

namespace mdn::cli {

void add_train_denoiser(CLI::App& app) {
  auto* cmd = app.add_subcommand("train-denoiser", "Train a neural denoiser (the paper's lstm-sinusoid, or bigru / bigru-prior)");
  static DenoiserTrainOptions o;
  static std::string recipe, device = "cpu";
  cmd->add_option("--data", o.data, "Folder of clips (PROTOCOL.md split)")->required();
  cmd->add_option("--prior", o.prior, "VAE prior (needed by lstm-sinusoid and bigru-prior; its joint selection is used)");
  cmd->add_option("--arch", o.net.arch, "lstm-sinusoid | bigru | bigru-prior")->capture_default_str();
  cmd->add_option("--out", o.out, "Model path (NAME.pt; NAME.json beside it)")->required();
  cmd->add_option("--checkpoints", o.checkpoints, "Checkpoint folder (default NAME.ckpt)");
  cmd->add_option("--recipe", recipe, "paper: SGD Nesterov 0.9, lr 0.1, Gaussian noise with curriculum, L1 amplitudes");
  cmd->add_option("--window", o.net.window, "Frames per window")->capture_default_str();
  cmd->add_option("--hidden", o.net.hidden, "Recurrent hidden size")->capture_default_str();
  cmd->add_flag("--gate", o.net.gate, "bigru: gated pass-through of the noisy input and a speed input (see denoiser_nets.hpp)");
  cmd->add_option("--base-sigma", o.net.base_sigma, "bigru/mixer: Gaussian sigma (frames) of the base the correction is added to (0: the noisy input)")->capture_default_str();
  cmd->add_option("--layers", o.net.layers, "Recurrent layers")->capture_default_str();
  cmd->add_option("--fc", o.net.fc, "lstm-sinusoid: fully connected width")->capture_default_str();
  cmd->add_option("--harmonics", o.net.sinusoid.harmonics, "lstm-sinusoid: harmonics Nh")->capture_default_str();
  cmd->add_option("--f0", o.net.sinusoid.f0, "lstm-sinusoid: fundamental frequency, Hz (< fps / (2 Nh))")->capture_default_str();
  cmd->add_option("--epochs", o.epochs, "Epochs")->capture_default_str();
  cmd->add_option("--steps", o.steps, "Steps per epoch")->capture_default_str();
  cmd->add_option("--batch", o.batch, "Windows per step")->capture_default_str();
  cmd->add_option("--optimizer", o.optimizer, "adam | sgd (Nesterov)")->capture_default_str();
  cmd->add_option("--lr", o.lr, "Learning rate")->capture_default_str();
  cmd->add_option("--decoder-lr", o.decoder_lr, "bigru-prior: learning rate of the prior decoder (0: frozen)")->capture_default_str();
  cmd->add_option("--momentum", o.momentum, "SGD momentum")->capture_default_str();
  cmd->add_option("--weight-decay", o.weight_decay, "L2 weight decay")->capture_default_str();
  cmd->add_option("--schedule", o.schedule, "cosine | constant")->capture_default_str();
  cmd->add_option("--w-pos", o.w_pos, "Weight of the joint-position MSE (beta1 of equation 7)")->capture_default_str();
  cmd->add_option("--w-acc", o.w_acc, "Weight of the joint-acceleration MSE")->capture_default_str();
  cmd->add_option("--w-amp", o.w_amp, "Weight of the L1 on amplitudes (beta2 of equation 7)")->capture_default_str();
  cmd->add_option("--noise", o.noise, "mixture | gaussian")->capture_default_str();
  cmd->add_option("--gaussian-share", o.gaussian_share, "mixture: fraction of windows with i.i.d. Gaussian noise (the rest: --mixture-noises)")->capture_default_str();
  cmd->add_option("--pos-loss", o.pos_loss, "Joint-position term: mse (squared error, m^2) | mpjpe (mean joint distance, m)")->capture_default_str();
  cmd->add_option("--mixture-noises", o.mixture_noises, "mixture: the other noise models, in equal shares (correlated,spikes,dropout)")->delimiter(',')->capture_default_str();
  cmd->add_option("--mixture-jitter", o.mixture_jitter, "mixture: sigma of the light Gaussian on spikes/dropout windows, uniform in [0, 0.05], log-uniform in [--sigma-min, 0.05], or none")->capture_default_str();
  cmd->add_option("--sigma-draw", o.sigma_draw, "uniform | log: how the Gaussian sigma is drawn between --sigma-min and the current largest")->capture_default_str();
  cmd->add_option("--sigma-min", o.sigma_min, "Smallest Gaussian sigma drawn")->capture_default_str();
  cmd->add_option("--sigma-start", o.sigma_start, "Largest sigma at the start of the curriculum")->capture_default_str();
  cmd->add_option("--sigma-max", o.sigma_max, "Largest sigma after the curriculum")->capture_default_str();
  cmd->add_option("--curriculum", o.curriculum, "Fraction of the epochs over which sigma rises")->capture_default_str();
  cmd->add_option("--augment", o.augment, "Speed, time-reversal and mirror augmentation of training windows (true/false)")->capture_default_str();
  cmd->add_option("--patience", o.patience, "Stop after N epochs without validation improvement (0: never)")->capture_default_str();
  cmd->add_option("--stop-after", o.stop_after, "Stop this run after N epochs (resume later)");
  cmd->add_option("--seed", o.seed, "Random seed")->capture_default_str();
  cmd->add_option("--threads", o.threads, "LibTorch intra-op threads")->capture_default_str();
  cmd->add_option("--device", device, "cpu | cuda")->capture_default_str();
  cmd->add_flag("--resume", o.resume, "Continue from the newest good checkpoint");
  cmd->callback([] {
    if (device != "cpu") throw std::runtime_error("--device " + device + ": this build trains on the CPU only");
    apply_recipe(recipe, o);
    o.quiet = globals().quiet;
    o.command_line = command_line();
    const auto r = train_denoiser(o);
    if (!o.quiet)
      fmt::print(stderr, "train-denoiser: {} epochs in {:.0f} s; best validation objective {:.6f} at epoch {} -> {}\n", r.epochs_run, r.seconds,
                 r.best_objective, r.best_epoch, o.out);
  });
}

}  // namespace mdn::cli
