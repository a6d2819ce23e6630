// The flags every training command shares (how a run is driven, not what it learns): patience,
// --stop-after, seed, threads, device and resume, bound to the fields of the same names in any
// trainer's options.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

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

/// std::runtime_error for a device this build cannot train on.
inline void check_training_device(const std::string& device) {
  if (device != "cpu") throw std::runtime_error("--device " + device + ": this build trains on the CPU only");
}

}  // namespace mdn::cli
