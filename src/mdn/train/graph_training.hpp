// What the two trainers of the skeleton-agnostic network share (train/agnostic_trainer.hpp on
// rotations, train/keypoint_trainer.hpp on keypoints): its shape from the options, a start from a
// trained model's weights, and the run's result.
//
// Contract. `graph_net_config` reads --hidden, --layers, --kernel, --temporal, --base-sigma and
// --window (InputError naming the flag that is wrong), at the datasets' 30 fps; with --init it
// loads that model (`init`, InputError unless its domain is `keypoints`' one) and takes its shape
// instead, the flags that would set it unread. `copy_weights` copies every parameter and buffer
// of `from` into `to`, the same shape. `training_result` is the run's record since `t0`.
#pragma once

#include <chrono>
#include <optional>

#include "mdn/nn/agnostic_model.hpp"
#include "mdn/train/checkpoint.hpp"
#include "mdn/train/denoiser_trainer.hpp"

namespace mdn {

AgnosticNetConfig graph_net_config(const DenoiserTrainOptions& o, bool keypoints, std::optional<AgnosticModel>& init);
void copy_weights(const AgnosticNet& from, AgnosticNet& to);
DenoiserTrainResult training_result(const TrainingRun& run, std::chrono::steady_clock::time_point t0);

}  // namespace mdn
