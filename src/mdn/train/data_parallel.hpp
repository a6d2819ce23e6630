// Data-parallel training over LibTorch's c10d: N processes (ranks), on one machine or several, each
// computing the gradient of its slice of every step's global batch; the gradients are averaged by
// an all-reduce (ProcessGroupGloo over a TCPStore rendezvous) so that every rank takes the same
// step, the one a single process takes on the whole batch.
//
// Contract. `resolve_distributed` fills what the flags leave unset from the variables torchrun
// sets (WORLD_SIZE, RANK, MASTER_ADDR, MASTER_PORT) and checks the result (InputError naming the
// flag). With world size 1 a DataParallel is inert: no store, no process group, every call a
// no-op, so a one-process run is the same code. Otherwise rank 0 serves the store at
// `master` (host:port) and every rank joins within `timeout_s`; each operation (all-reduce,
// broadcast) waits at most `timeout_s` for the others. A rank that dies or cannot be reached makes
// the others throw a std::runtime_error that says so in one line: they stop, they do not hang
// (a process with several ranks ignores SIGPIPE, so a write to a dead peer is an error, not death).
// `average_gradients` replaces each parameter's gradient by its mean over the
// ranks (a trainable parameter without a gradient counts as zeros); `broadcast` copies rank 0's
// tensors to every rank; `check_same` throws when a value differs between ranks, naming `what`;
// `check_start` and `check_parameters` use it on the epoch resumed from and on a checksum of the
// model's parameters and buffers.
#pragma once

#include <ATen/core/Tensor.h>

#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace torch::nn {
class Module;
}

namespace mdn {

struct DistributedOptions {
  int world_size = 0;  // 0: from WORLD_SIZE, else 1
  int rank = -1;       // -1: from RANK, else 0
  std::string master;  // host:port; empty: MASTER_ADDR:MASTER_PORT, else 127.0.0.1:29500
  int timeout_s = 300;
};

DistributedOptions resolve_distributed(DistributedOptions given);
/// Rank `o.rank`'s share [begin, end) of a global batch; InputError naming --batch unless the
/// world size divides it (checked before the ranks meet, so a bad batch fails at once).
std::pair<int, int> batch_slice(int batch, const DistributedOptions& o);

class DataParallel {
 public:
  explicit DataParallel(const DistributedOptions& resolved);
  ~DataParallel();
  DataParallel(const DataParallel&) = delete;
  DataParallel& operator=(const DataParallel&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  void average_gradients(const std::vector<at::Tensor>& parameters);
  void broadcast(const std::vector<at::Tensor>& tensors);
  /// Replaces each value by its mean over the ranks (loss figures for the log).
  void average(std::initializer_list<double*> values);
  void check_same(double value, const std::string& what);
  /// Every rank resumes from the same epoch and starts from the same parameters.
  void check_start(int start_epoch, torch::nn::Module& model);
  /// The parameters after `epoch` (0-based) are the same on every rank.
  void check_parameters(torch::nn::Module& model, int epoch);

 private:
  struct Group;
  int rank_ = 0, size_ = 1;
  std::unique_ptr<Group> group_;
};

/// A sum over the module's parameters and buffers that any change of a value changes (almost
/// surely): what the ranks compare to know that they agree.
double parameter_checksum(torch::nn::Module& model);

}  // namespace mdn
