// Training the skeleton-agnostic denoiser (nn/agnostic_net.hpp) on any mix of folders, each with
// its own skeleton: `mdn train-denoiser --arch graph --data A --data B ...`.
//
// Contract. Each folder is split by its own rule (data/dataset.hpp: CMU subjects, Bandai styles,
// or the stated rule for other folders) and brings its body joints (the moving ones), its noise
// space (noise/noise_model.hpp's default: CMU axis-angle, Bandai rotation) and its FK. Every step
// draws one folder (in proportion to the square root of its training frames, so that a small
// dataset is not drowned), `batch` windows from it (data/training_windows.hpp: speed, reversal,
// mirror where valid) and their noise, and, with `augment`, a quarter of the time drops one to
// three leaf joints from the graph (the network must not depend on which leaves a skeleton has;
// dropped joints keep their clean rotations in the FK). The loss is
//   4 (1 - <q, q_clean>^2) / 3 (the squared geodesic angle / 3 for small errors)
//   + w_pos * position term (pos_loss: mean joint distance or squared error, metres)
//   + w_acc * squared error of the positions' second differences.
// After each epoch every folder's fixed validation set (100 windows, sigma 0.1 in its space) is
// measured; the objective is their mean, and the best epoch is written to `out`. Checkpoints,
// resume, --stop-after, patience and the progress line work as for the other denoisers.
#pragma once

#include "mdn/train/denoiser_trainer.hpp"

namespace mdn {

DenoiserTrainResult train_agnostic_denoiser(const DenoiserTrainOptions& options);

}  // namespace mdn
