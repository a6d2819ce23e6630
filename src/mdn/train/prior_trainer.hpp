// Training the VAE pose prior (paper section 3, equation 1) with checkpoints and resume.
//
// Contract. Loss = w_kl KL + w_rot MSE(pose) + w_pos MSE(joint positions, metres, through the
// differentiable FK) + w_grad L_grad, where L_grad (equation 2) draws for every sample a random
// unit direction d in latent space and penalises (|f(g(x)) - f(mu - alpha d)| -
// |f(g(x)) - f(mu + alpha d)|)^2, alpha being the mean latent distance between successive frames
// of the training clips, recomputed from the current encoder at the start of every epoch.
// Validation (posterior-mean reconstruction of the validation split) runs after every epoch; the
// epoch with the lowest validation objective (w_rot MSE + w_pos position MSE) is written to `out`. A checkpoint is written after every epoch;
// `resume` continues from the newest good one and, on one thread with the same seed, reproduces
// the uninterrupted run exactly. Each epoch's permutation and each step's noise (input noise, the
// reparameterisation, L_grad's directions) come from generators of (seed, epoch, step).
// Data-parallel (train/data_parallel.hpp): `batch` is the global batch; rank r of N takes samples
// [nb r / N, nb (r+1) / N) of each step's nb, with the noise one process draws for them, and its
// loss weighted by its share, so the averaged gradient is the whole batch's. Rank 0 alone writes;
// the ranks check after each epoch that their parameters agree.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "mdn/nn/vae.hpp"
#include "mdn/train/data_parallel.hpp"

namespace mdn {

struct PriorTrainOptions {
  std::string data;
  std::string out;
  std::string checkpoints;  // default: out without extension + ".ckpt"
  int epochs = 200;
  int batch = 4096;
  std::string optimizer = "sgd";   // sgd (paper: Nesterov, momentum 0.9) | adam
  double lr = 1e-3;
  double momentum = 0.9;
  double weight_decay = 0.0;
  std::string schedule = "cosine";  // cosine | constant | plateau
  double w_kl = 1e-5, w_rot = 1.0, w_pos = 1.3, w_grad = 0.1;
  double input_noise = 0.0;         // std of Gaussian noise added to encoder inputs (radians)
  bool mirror = false;              // left/right mirrored copies of the training poses
  double position_metric = 0.5;     // weight of joint positions in the linear path's initial metric (0: PCA)
  int patience = 0;                 // stop after this many epochs without improvement (0: never)
  int stop_after = 0;               // stop this run after N epochs (tests of resume); 0: run to the end
  VaeConfig vae;
  unsigned long long seed = 0;
  int threads = 1;
  bool resume = false;
  bool quiet = false;
  std::string command_line;
  DistributedOptions distributed;  // world size 1: one process (train/data_parallel.hpp)
};

struct PriorTrainResult {
  int epochs_run = 0;
  int best_epoch = 0;
  double best_val_objective = 0.0;
  double seconds = 0.0;
  nlohmann::json history;  // one object per epoch
};

PriorTrainResult train_prior(const PriorTrainOptions& options);

}  // namespace mdn
