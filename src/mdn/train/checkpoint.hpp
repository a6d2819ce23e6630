// Training checkpoints: model + optimiser + RNG state + a JSON record, one file per epoch in a
// folder, written atomically (temporary file, then rename) and sealed by a sidecar holding the
// file's size and CRC-32. Loading takes the newest checkpoint whose seal matches and which
// LibTorch can read; a corrupt or truncated one is reported and the previous one is used.
// The newest `keep` checkpoints are kept.
#pragma once

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <optional>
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

/// CRC-32 (IEEE) of a file's bytes; -1 when unreadable.
long long file_crc32(const std::string& path, long long* size = nullptr);

}  // namespace mdn
