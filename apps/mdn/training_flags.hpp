// The flags every training command shares (how a run is driven, not what it learns): patience,
// --stop-after, seed, threads, device and resume, bound to the fields of the same names in any
// trainer's options; and the data-parallel flags.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "mdn/train/data_parallel.hpp"

namespace mdn::cli {

template <class Options>
void add_training_run_flags(CLI::App* cmd, Options& o, std::string& device) {
  cmd->add_option("--patience", o.patience, "Stop after N epochs without validation improvement (0: never)")->capture_default_str();
  cmd->add_option("--stop-after", o.stop_after, "Stop this run after N epochs (resume later)");
  cmd->add_option("--seed", o.seed, "Random seed")->capture_default_str();
  cmd->add_option("--threads", o.threads, "LibTorch intra-op threads")->capture_default_str();
  cmd->add_option("--device", device, "cpu | cuda")->capture_default_str();
  cmd->add_flag("--resume", o.resume, "Continue from the newest good checkpoint");
}

/// --world-size, --rank, --master, --dist-timeout: a data-parallel run (train/data_parallel.hpp).
inline void add_distributed_flags(CLI::App* cmd, mdn::DistributedOptions& d) {
  cmd->add_option("--world-size", d.world_size, "Data-parallel: how many processes train together (default: WORLD_SIZE, else 1); --batch is the global batch");
  cmd->add_option("--rank", d.rank, "Data-parallel: this process's rank, 0..world size - 1 (default: RANK, else 0); rank 0 writes the model and checkpoints");
  cmd->add_option("--master", d.master, "Data-parallel: host:port where rank 0 serves the rendezvous (default: MASTER_ADDR:MASTER_PORT, else 127.0.0.1:29500)");
  cmd->add_option("--dist-timeout", d.timeout_s, "Data-parallel: seconds to wait for the other ranks, at the start and at each exchange")->capture_default_str();
}

/// std::runtime_error for a device this build cannot train on.
inline void check_training_device(const std::string& device) {
  if (device != "cpu") throw std::runtime_error("--device " + device + ": this build trains on the CPU only");
}

}  // namespace mdn::cli
