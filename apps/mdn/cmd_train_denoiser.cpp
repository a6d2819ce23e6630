// mdn train-denoiser --data DIR --prior PATH --arch NAME --out PATH: train a neural denoiser.
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "training_flags.hpp"
#include "mdn/train/denoiser_trainer.hpp"

namespace mdn::cli {

void add_train_denoiser(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("train-denoiser", "Train a neural denoiser (the paper's lstm-sinusoid, or bigru / bigru-prior)");
  struct Options {
    DenoiserTrainOptions o;
    std::string recipe, device = "cpu";
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--data", opt->o.data, "Folder(s) of clips (each split by PROTOCOL.md's rule or the stated one); --arch graph takes several, of any skeletons")->required();
  cmd->add_option("--prior", opt->o.prior, "VAE prior (needed by lstm-sinusoid and bigru-prior; its joint selection is used)");
  cmd->add_option("--arch", opt->o.net.arch, "lstm-sinusoid | bigru | bigru-prior | mixer | gru-stream (streaming, see --lookahead) | graph (skeleton-agnostic: any skeleton, several folders)")->capture_default_str();
  cmd->add_flag("--skip", opt->o.net.skip, "gru-stream: add a linear path from the frames each step reads to its corrections");
  cmd->add_option("--lookahead", opt->o.net.lookahead, "gru-stream: frames the stream reads past the one it estimates (0: causal); graph with --stream: the largest such lookahead it serves")->check(CLI::Range(0, 256))->capture_default_str();
  cmd->add_flag("--stream", opt->o.stream, "graph: train for streams, every lookahead 0..--lookahead (the estimate from the window that ends that many frames later)");
  cmd->add_option("--init", opt->o.init, "graph: start from this trained model's weights (its shape too: fine-tuning on your data, or for streams)");
  cmd->add_option("--keypoints", opt->o.keypoints, "graph: a keypoint denoiser, trained on tracks of this layout (h36m-17, coco-17) made from the clips; it serves any layout, 2D or 3D");
  cmd->add_option("--two-d-share", opt->o.two_d_share, "graph with --keypoints: the fraction of steps seen by a camera (2D, pixels)")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--layout-share", opt->o.layout_share, "graph with --keypoints: the fraction of steps on a random layout of the skeleton's own joints (so that it learns no one layout)")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--kernel", opt->o.kernel, "graph: width of the temporal convolutions (odd)")->capture_default_str();
  cmd->add_option("--temporal", opt->o.temporal, "graph: temporal layer, conv (dilated depthwise convolution) or fc (a T x T mixing of the window)")->capture_default_str();
  cmd->add_option("--out", opt->o.out, "Model path (NAME.pt; NAME.json beside it)")->required();
  cmd->add_option("--checkpoints", opt->o.checkpoints, "Checkpoint folder (default NAME.ckpt)");
  cmd->add_option("--cache", opt->o.cache, "Folder of the packed pose caches the clips are read through (default: $MDN_CACHE, else $XDG_CACHE_HOME/mdn, else ~/.cache/mdn)");
  cmd->add_option("--recipe", opt->recipe, "paper: SGD Nesterov 0.9, lr 0.1, Gaussian noise with curriculum, L1 amplitudes");
  cmd->add_option("--window", opt->o.net.window, "Frames per window")->capture_default_str();
  cmd->add_option("--hidden", opt->o.net.hidden, "Recurrent hidden size")->capture_default_str();
  cmd->add_flag("--gate", opt->o.net.gate, "bigru: gated pass-through of the noisy input and a speed input (see denoiser_nets.hpp)");
  cmd->add_option("--base-sigma", opt->o.net.base_sigma, "bigru/mixer/graph: Gaussian sigma (frames) of the base the correction is added to (0: the noisy input)")->capture_default_str();
  cmd->add_option("--layers", opt->o.net.layers, "Recurrent layers")->capture_default_str();
  cmd->add_option("--fc", opt->o.net.fc, "lstm-sinusoid: fully connected width")->capture_default_str();
  cmd->add_option("--harmonics", opt->o.net.sinusoid.harmonics, "lstm-sinusoid: harmonics Nh")->capture_default_str();
  cmd->add_option("--f0", opt->o.net.sinusoid.f0, "lstm-sinusoid: fundamental frequency, Hz (< fps / (2 Nh))")->capture_default_str();
  cmd->add_option("--epochs", opt->o.epochs, "Epochs")->capture_default_str();
  cmd->add_option("--steps", opt->o.steps, "Steps per epoch")->capture_default_str();
  cmd->add_option("--batch", opt->o.batch, "Windows per step")->capture_default_str();
  cmd->add_option("--optimizer", opt->o.optimizer, "adam | sgd (Nesterov)")->capture_default_str();
  cmd->add_option("--lr", opt->o.lr, "Learning rate")->capture_default_str();
  cmd->add_option("--decoder-lr", opt->o.decoder_lr, "bigru-prior: learning rate of the prior decoder (0: frozen)")->capture_default_str();
  cmd->add_option("--momentum", opt->o.momentum, "SGD momentum")->capture_default_str();
  cmd->add_option("--weight-decay", opt->o.weight_decay, "L2 weight decay")->capture_default_str();
  cmd->add_option("--schedule", opt->o.schedule, "cosine | constant")->capture_default_str();
  cmd->add_option("--w-pos", opt->o.w_pos, "Weight of the joint-position MSE (beta1 of equation 7)")->capture_default_str();
  cmd->add_option("--w-acc", opt->o.w_acc, "Weight of the joint-acceleration MSE")->capture_default_str();
  cmd->add_option("--w-amp", opt->o.w_amp, "Weight of the L1 on amplitudes (beta2 of equation 7)")->capture_default_str();
  cmd->add_option("--noise", opt->o.noise, "mixture | gaussian")->capture_default_str();
  cmd->add_option("--gaussian-share", opt->o.gaussian_share, "mixture: fraction of windows with i.i.d. Gaussian noise (the rest: --mixture-noises)")->capture_default_str();
  cmd->add_option("--pos-loss", opt->o.pos_loss, "Joint-position term: mse (squared error, m^2) | mpjpe (mean joint distance, m)")->capture_default_str();
  cmd->add_option("--mixture-noises", opt->o.mixture_noises, "mixture: the other noise models, in equal shares (correlated,spikes,dropout)")->delimiter(',')->capture_default_str();
  cmd->add_option("--mixture-jitter", opt->o.mixture_jitter, "mixture: sigma of the light Gaussian on spikes/dropout windows, uniform in [0, 0.05], log-uniform in [--sigma-min, 0.05], or none")->capture_default_str();
  cmd->add_option("--sigma-draw", opt->o.sigma_draw, "uniform | log: how the Gaussian sigma is drawn between --sigma-min and the current largest")->capture_default_str();
  cmd->add_option("--sigma-min", opt->o.sigma_min, "Smallest Gaussian sigma drawn")->capture_default_str();
  cmd->add_option("--sigma-start", opt->o.sigma_start, "Largest sigma at the start of the curriculum")->capture_default_str();
  cmd->add_option("--sigma-max", opt->o.sigma_max, "Largest sigma after the curriculum")->capture_default_str();
  cmd->add_option("--curriculum", opt->o.curriculum, "Fraction of the epochs over which sigma rises")->capture_default_str();
  cmd->add_option("--augment", opt->o.augment, "Speed, time-reversal and mirror augmentation of training windows (true/false)")->capture_default_str();
  add_training_run_flags(cmd, opt->o, opt->device);
  add_distributed_flags(cmd, opt->o.distributed);
  cmd->callback([opt, &cli] {
    check_training_device(opt->device);
    apply_recipe(opt->recipe, opt->o);
    opt->o.quiet = cli.quiet;
    opt->o.command_line = cli.command_line;
    const auto r = train_denoiser(opt->o);
    if (!opt->o.quiet && resolve_distributed(opt->o.distributed).rank == 0)
      fmt::print(stderr, "train-denoiser: {} epochs in {:.0f} s; best validation objective {:.6f} at epoch {} -> {}\n", r.epochs_run, r.seconds,
                 r.best_objective, r.best_epoch, opt->o.out);
  });
}

}  // namespace mdn::cli
