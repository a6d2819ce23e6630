// Training the neural denoisers (paper section 5, equation 7, and the project's own) with the
// same progress, checkpoint, resume, seed and sidecar behaviour as the prior's trainer.
//
// Contract. The clips are read through the folder's pose cache (data/pose_cache.hpp: built once,
// rebuilt when a file changes), window by window. Every step draws `batch` windows of `window` frames from the training split (clip
// chosen in proportion to its length, start uniform; with `augment`, played at a random speed,
// reversed and mirrored: the networks otherwise learn the five training subjects), corrupts each with the noise mixture
// (gaussian with sigma uniform in [sigma_min, current sigma_max], correlated jitter, spikes,
// dropped frames, in proportions `mixture`; `gaussian` alone for the paper recipe), and minimises
//   MSE(pose) + w_pos MSE(joint positions, m) + w_acc MSE(second differences of positions)
//   + w_amp mean|amplitude| (lstm-sinusoid's L1 term).
// sigma_max rises linearly from sigma_start to sigma_max over the first `curriculum` fraction of
// the epochs (the paper's progressive noise). After each epoch the model is measured on a fixed
// validation set (100 windows of the validation split, i.i.d. sigma 0.1: the paper protocol on
// validation); the epoch with the lowest validation objective (the loss's first three terms) is
// written to `out`.
// Data-parallel (train/data_parallel.hpp): `batch` is the global batch; each of N ranks draws and
// differentiates its slice (window i of a step drawn from window_rng, whichever rank draws it), the
// gradients are averaged, so every rank takes the step one process takes on the whole batch. Every
// rank validates; rank 0 alone shows progress and writes the model, history and checkpoints; the
// ranks check after each epoch that their parameters agree, and on --resume that they resumed the
// same epoch (the checkpoint folder must be one every rank reads).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "mdn/nn/denoiser_nets.hpp"
#include "mdn/train/data_parallel.hpp"

namespace mdn {

struct DenoiserTrainOptions {
  std::vector<std::string> data;  // folders; arch "graph" takes several (any skeletons), the others one
  std::string prior, out, checkpoints;
  std::string cache;  // the pose cache folder (data/pose_cache.hpp); empty: default_pose_cache_dir()
  int kernel = 5;  // graph: temporal convolution width
  std::string temporal = "fc";  // graph: conv | fc (the shipped mdn-agnostic: fc)
  bool stream = false;  // graph: train for streams of lookahead 0..net.lookahead (nn/agnostic_net.hpp)
  std::string init;     // graph: start from this trained model's weights and shape (fine-tuning)
  std::string keypoints;  // graph: train on keypoint tracks of this layout made from the clips (train/keypoint_trainer.hpp)
  double two_d_share = 0.3;  // keypoints: the fraction of steps whose windows are seen by a camera (2D, pixels)
  double layout_share = 0.5;  // keypoints, with augment: the fraction of steps on a random layout of the skeleton's own joints
  DenoiserNetConfig net;
  int epochs = 60;
  int steps = 200;  // per epoch
  int batch = 64;
  std::string optimizer = "adam";
  double lr = 1e-3, momentum = 0.9, weight_decay = 0.0, decoder_lr = 1e-4;
  std::string schedule = "cosine";
  double w_pos = 5.0, w_acc = 20.0, w_amp = 0.0;
  std::string pos_loss = "mse";  // mse | mpjpe: the joint-position term (see losses() in the .cpp)
  std::string noise = "mixture";  // mixture | gaussian
  std::string sigma_draw = "uniform";  // uniform | log: how sigma is drawn in [sigma_min, current sigma_max]
  double gaussian_share = 0.55;     // mixture: fraction of windows with i.i.d. Gaussian noise; the rest split evenly
  // mixture: the light Gaussian added on top of spikes and dropout windows, sigma in [0, 0.05]:
  // "uniform" U(0, 0.05); "log" log-uniform in [sigma_min, 0.05] (mostly near-clean windows);
  // "none": those windows are exact apart from the outliers or the held frames
  std::string mixture_jitter = "uniform";
  std::vector<std::string> mixture_noises = {"correlated", "spikes", "dropout"};  // mixture: the other models, in equal shares
  double sigma_min = 0.01, sigma_start = 0.05, sigma_max = 0.25, curriculum = 0.2;
  bool augment = true;  // speed, time reversal and left/right mirroring of the training windows
  int patience = 0, stop_after = 0;
  unsigned long long seed = 0;
  int threads = 1;
  bool resume = false, quiet = false;
  std::string command_line;
  DistributedOptions distributed;  // world size 1: one process (train/data_parallel.hpp)
};

struct DenoiserTrainResult {
  int epochs_run = 0, best_epoch = 0;
  double best_objective = 0, seconds = 0;
  nlohmann::json history;
};

/// Applies a named recipe's settings: "paper" = SGD, Nesterov momentum 0.9, lr 0.1, Gaussian
/// noise with the curriculum, w_acc 0, w_amp 0.01 (the L1 of equation 7).
void apply_recipe(const std::string& recipe, DenoiserTrainOptions& o);
DenoiserTrainResult train_denoiser(const DenoiserTrainOptions& options);

}  // namespace mdn
