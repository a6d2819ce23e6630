// mdn train-contacts --data DIR... --out PATH: train the learned foot-contact detector.
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "training_flags.hpp"
#include "mdn/train/contact_trainer.hpp"

namespace mdn::cli {

void add_train_contacts(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("train-contacts", "Train the learned foot-contact detector that --keep-contacts and the foot metrics use on noisy clips (docs/feet.md)");
  struct Options {
    ContactTrainOptions o;
    std::string device = "cpu";
    std::vector<std::string> ensemble;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--data", opt->o.data, "Folder(s) of clips, one skeleton with legs each (split by PROTOCOL.md's rule or the stated one)")->required();
  cmd->add_option("--out", opt->o.out, "Detector file to write (JSON, e.g. models/contact-detector.json)")->required();
  cmd->add_option("--checkpoints", opt->o.checkpoints, "Checkpoint folder (default NAME.ckpt)");
  cmd->add_option("--epochs", opt->o.epochs, "Epochs")->capture_default_str();
  cmd->add_option("--hidden", opt->o.hidden, "Channels of the network")->capture_default_str();
  cmd->add_option("--windows", opt->o.windows, "Windows of 60 frames drawn per folder and noise level each epoch")->capture_default_str();
  cmd->add_option("--sigmas", opt->o.sigmas, "Noise levels (the protocol's Gaussian sigma) of the training windows")->delimiter(',')->capture_default_str();
  cmd->add_option("--correlated-sigmas", opt->o.correlated_sigmas,
                  "Levels of the protocol's correlated noise (a drift, 0.1 s) also trained on")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--keypoint-scales", opt->o.keypoint_scales,
                  "Also train on the clips as h36m-17 keypoints with the estimator noise at these scales (e.g. 0.5,1,1.5; default none)")
      ->delimiter(',');
  cmd->add_option("--batch", opt->o.batch, "Foot points per step")->capture_default_str();
  cmd->add_option("--lr", opt->o.lr, "Peak learning rate (cosine schedule)")->capture_default_str();
  cmd->add_option("--validation-windows", opt->o.validation_windows, "Validation windows per folder")->capture_default_str();
  cmd->add_option("--validation-sigma", opt->o.validation_sigma, "Noise level of the validation windows")->capture_default_str();
  cmd->add_option("--ensemble", opt->ensemble,
                  "Instead of training, join these trained detectors into one (the mean of their logits) and choose its threshold on "
                  "--data's validation windows")
      ->delimiter(',');
  add_training_run_flags(cmd, opt->o, opt->device);
  cmd->callback([opt, &cli] {
    check_training_device(opt->device);
    opt->o.quiet = cli.quiet;
    opt->o.command_line = cli.command_line;
    if (!opt->ensemble.empty()) {
      const auto e = ensemble_contact_detectors(opt->o, opt->ensemble);
      if (!opt->o.quiet)
        fmt::print(stderr, "train-contacts: {} detectors joined in {:.0f} s; validation agreement{} -> {}\n", opt->ensemble.size(), e.seconds, e.line,
                   opt->o.out);
      return;
    }
    const auto r = train_contact_detector(opt->o);
    if (!opt->o.quiet)
      fmt::print(stderr, "train-contacts: {} epochs in {:.0f} s; best validation agreement {:.2f}% at epoch {} -> {}\n", r.epochs_run, r.seconds,
                 100 * r.best_agreement, r.best_epoch, opt->o.out);
  });
}

}  // namespace mdn::cli
