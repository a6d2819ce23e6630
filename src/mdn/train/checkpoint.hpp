// Training checkpoints: model + optimiser + RNG state + a JSON record, one file per epoch in a
// folder, written atomically (temporary file, then rename) and sealed by a sidecar holding the
// file's size and CRC-32. Loading takes the newest checkpoint whose seal matches and which
// LibTorch can read; a corrupt or truncated one is reported and the previous one is used.
// The newest `keep` checkpoints are kept.
#pragma once

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace mdn {

struct CheckpointRecord {
  int epoch = 0;            // epochs completed
  nlohmann::json state;     // trainer's own state (history, best, schedule, ...)
};

void save_checkpoint(const std::string& folder, const CheckpointRecord& record, torch::nn::Module& model,
                     torch::optim::Optimizer& optimizer, int keep = 3);

/// Loads the newest good checkpoint into model and optimiser and restores the default CPU
/// generator's state. `warnings` receives one line per checkpoint skipped as corrupt.
std::optional<CheckpointRecord> load_latest_checkpoint(const std::string& folder, torch::nn::Module& model,
                                                       torch::optim::Optimizer& optimizer,
                                                       std::vector<std::string>* warnings = nullptr);

/// What a denoiser trainer carries from epoch to epoch and across a resume: the best validation
/// objective and its epoch, the epochs since it, the history, the training time of earlier runs.
/// The checkpoint's state also holds the trainer's RNG.
struct TrainingRun {
  int start_epoch = 0, best_epoch = 0, since_best = 0, run_epochs = 0;
  double best = 1e300, seconds_before = 0;
  nlohmann::json history = nlohmann::json::array();
  bool writes = true;  // false: end_epoch writes nothing (the ranks of a data-parallel run other than 0)

  /// Loads the newest good checkpoint of `folder` into model, optimiser and `rng` (warnings and
  /// what it did on stderr unless `quiet`); a missing one starts afresh.
  void resume(const std::string& folder, torch::nn::Module& model, torch::optim::Optimizer& optimizer, std::mt19937_64& rng, bool quiet);
  /// Epoch `epoch` (0-based) validated at `objective`: true when it is the best so far.
  bool record(int epoch, double objective);
  /// history.json, then the epoch's checkpoint (its seal last, so a sealed epoch is always in
  /// history.json); counts the epoch. True when the run stops here: `patience` epochs without
  /// improvement (`why` says so) or `stop_after` epochs in this run (0: neither).
  bool end_epoch(const std::string& folder, int epoch, double seconds, const std::mt19937_64& rng, torch::nn::Module& model,
                 torch::optim::Optimizer& optimizer, int patience, int stop_after, std::string* why);
};

/// CRC-32 (IEEE) of a file's bytes; -1 when unreadable.
long long file_crc32(const std::string& path, long long* size = nullptr);

}  // namespace mdn
