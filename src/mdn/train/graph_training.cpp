#include "mdn/train/graph_training.hpp"

#include "mdn/data/dataset.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

AgnosticNetConfig graph_net_config(const DenoiserTrainOptions& o, bool keypoints, std::optional<AgnosticModel>& init) {
  AgnosticNetConfig cfg;
  cfg.hidden = o.net.hidden;
  cfg.blocks = o.net.layers;
  cfg.kernel = o.kernel;
  cfg.temporal = o.temporal;
  cfg.base_sigma = o.net.base_sigma;
  if (cfg.temporal != "conv" && cfg.temporal != "fc") throw InputError("--temporal", "expected conv or fc, found '" + cfg.temporal + "'");
  cfg.window = o.net.window;
  cfg.fps = DatasetOptions{}.fps;
  if (cfg.kernel < 1 || cfg.kernel % 2 == 0) throw InputError("--kernel", "must be odd and positive");
  if (!o.init.empty()) {
    if (!AgnosticModel::is_agnostic(o.init)) throw InputError(o.init, "--init: not a skeleton-agnostic model (its sidecar says so)");
    init = AgnosticModel::load(o.init);
    if (init->keypoints != keypoints)
      throw InputError(o.init, keypoints ? "--init: not a keypoint model (its sidecar's domain is rotations)" : "--init: a keypoint model, not a rotation one");
    cfg = init->config();  // the network's shape is the model's; the flags that would set it are not read
  }
  return cfg;
}

void copy_weights(const AgnosticNet& from, AgnosticNet& to) {
  torch::NoGradGuard ng;
  auto params = from->named_parameters(), buffers = from->named_buffers();
  for (auto& p : to->named_parameters()) p.value().copy_(params[p.key()]);
  for (auto& b : to->named_buffers()) b.value().copy_(buffers[b.key()]);
}

DenoiserTrainResult training_result(const TrainingRun& run, std::chrono::steady_clock::time_point t0) {
  DenoiserTrainResult r;
  r.epochs_run = run.run_epochs;
  r.best_epoch = run.best_epoch;
  r.best_objective = run.best;
  r.history = run.history;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace mdn
