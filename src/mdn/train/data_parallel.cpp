#include "mdn/train/data_parallel.hpp"

#include <fmt/format.h>
#define USE_C10D_GLOO 1  // what Debian's LibTorch was built with; the header hides the class without it
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#include <torch/torch.h>
#include <glog/logging.h>

#include <csignal>
#include <cstdlib>
#include <stdexcept>

#include "mdn/io/input_error.hpp"

namespace mdn {
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

int parse_int(const std::string& text, const std::string& what) {
  try {
    size_t used = 0;
    const int v = std::stoi(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw InputError(what, "expected a whole number, found '" + text + "'");
}

std::pair<std::string, int> host_port(const std::string& master) {
  const auto colon = master.rfind(':');
  if (colon == std::string::npos || colon == 0) throw InputError("--master", "expected host:port, found '" + master + "'");
  const int port = parse_int(master.substr(colon + 1), "--master");
  if (port < 1 || port > 65535) throw InputError("--master", "port " + std::to_string(port) + " is not in 1..65535");
  return {master.substr(0, colon), port};
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// c10d logs what it also throws (a timed-out socket, a closed peer) through glog, before the
// exception; mdn says it once, in its own one-line error, so glog is quiet while c10d works.
class QuietGlog {
 public:
  QuietGlog() : saved_(FLAGS_minloglevel) { FLAGS_minloglevel = google::GLOG_FATAL; }
  ~QuietGlog() { FLAGS_minloglevel = saved_; }

 private:
  int saved_;
};

}  // namespace

DistributedOptions resolve_distributed(DistributedOptions o) {
  if (o.world_size == 0) o.world_size = env("WORLD_SIZE").empty() ? 1 : parse_int(env("WORLD_SIZE"), "WORLD_SIZE");
  if (o.rank < 0) o.rank = env("RANK").empty() ? 0 : parse_int(env("RANK"), "RANK");
  if (o.master.empty()) {
    const std::string addr = env("MASTER_ADDR"), port = env("MASTER_PORT");
    o.master = (addr.empty() ? "127.0.0.1" : addr) + ":" + (port.empty() ? "29500" : port);
  }
  if (o.world_size < 1) throw InputError("--world-size", "expected at least 1, found " + std::to_string(o.world_size));
  if (o.rank < 0 || o.rank >= o.world_size)
    throw InputError("--rank", fmt::format("expected 0..{} (the world size less one), found {}", o.world_size - 1, o.rank));
  if (o.timeout_s < 1) throw InputError("--dist-timeout", "expected at least 1 second");
  host_port(o.master);
  return o;
}

struct DataParallel::Group {
  c10::intrusive_ptr<c10d::TCPStore> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> pg;
};

DataParallel::DataParallel(const DistributedOptions& o) : rank_(o.rank), size_(o.world_size) {
  if (size_ == 1) return;
  // A peer that dies leaves a closed socket: a write to it must fail (and be reported), not end
  // this process with SIGPIPE and no word (Python, and so PyTorch, ignores SIGPIPE from the start).
  std::signal(SIGPIPE, SIG_IGN);
  const auto [host, port] = host_port(o.master);
  const std::chrono::milliseconds timeout(1000LL * o.timeout_s);
  group_ = std::make_unique<Group>();
  QuietGlog quiet;
  try {
    c10d::TCPStoreOptions so;
    so.port = static_cast<std::uint16_t>(port);
    so.isServer = rank_ == 0;
    so.numWorkers = size_;
    so.timeout = timeout;
    group_->store = c10::make_intrusive<c10d::TCPStore>(host, so);
    auto po = c10d::ProcessGroupGloo::Options::create(timeout);
    const std::string ifname = env("GLOO_SOCKET_IFNAME");
    const bool loopback = host == "localhost" || host.rfind("127.", 0) == 0;
    po->devices.push_back(!ifname.empty() ? c10d::ProcessGroupGloo::createDeviceForInterface(ifname)
                          : loopback      ? c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1")
                                          : c10d::ProcessGroupGloo::createDefaultDevice());
    po->threads = 1;
    group_->pg = c10::make_intrusive<c10d::ProcessGroupGloo>(group_->store, rank_, size_, po);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("rank {} of {}: could not join the others at {} within {} s: {}", rank_, size_, o.master, o.timeout_s,
                                         first_line(e.what())));
  }
}

DataParallel::~DataParallel() = default;

std::pair<int, int> batch_slice(int batch, const DistributedOptions& o) {
  if (batch % o.world_size != 0) throw InputError("--batch", fmt::format("{} windows do not split evenly over {} ranks", batch, o.world_size));
  const int n = batch / o.world_size;
  return {o.rank * n, (o.rank + 1) * n};
}

namespace {

template <class F>
void guarded(int rank, int size, const char* op, F&& f) {
  QuietGlog quiet;
  try {
    f();
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("rank {} of {}: the {} with the other ranks failed (a rank stopped or cannot be reached): {}", rank, size, op,
                                         first_line(e.what())));
  }
}

}  // namespace

void DataParallel::average_gradients(const std::vector<at::Tensor>& parameters) {
  if (size_ == 1) return;
  std::vector<at::Tensor> grads;
  for (const auto& p : parameters) {
    if (!p.requires_grad()) continue;
    if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);  // a rank with nothing to learn this step still takes part
    grads.push_back(p.grad());
  }
  if (grads.empty()) return;
  std::vector<at::Tensor> flat = {torch::cat([&] {
    std::vector<at::Tensor> v;
    for (const auto& g : grads) v.push_back(g.reshape({-1}));
    return v;
  }())};
  guarded(rank_, size_, "gradient all-reduce", [&] { group_->pg->allreduce(flat)->wait(); });
  flat[0].div_(size_);
  int64_t at = 0;
  for (auto& g : grads) {
    g.copy_(flat[0].narrow(0, at, g.numel()).view_as(g));
    at += g.numel();
  }
}

void DataParallel::broadcast(const std::vector<at::Tensor>& tensors) {
  if (size_ == 1 || tensors.empty()) return;
  torch::NoGradGuard ng;
  std::vector<at::Tensor> flat;
  {
    std::vector<at::Tensor> v;
    for (const auto& t : tensors) v.push_back(t.detach().reshape({-1}));
    flat = {torch::cat(v)};
  }
  guarded(rank_, size_, "broadcast", [&] { group_->pg->broadcast(flat)->wait(); });
  int64_t at = 0;
  for (const auto& t : tensors) {
    t.detach().copy_(flat[0].narrow(0, at, t.numel()).view_as(t));
    at += t.numel();
  }
}

void DataParallel::average(std::initializer_list<double*> values) {
  if (size_ == 1 || values.size() == 0) return;
  std::vector<double> v;
  for (const double* x : values) v.push_back(*x);
  std::vector<at::Tensor> t = {torch::tensor(v, torch::kFloat64)};
  guarded(rank_, size_, "all-reduce", [&] { group_->pg->allreduce(t)->wait(); });
  int64_t i = 0;
  for (double* x : values) *x = t[0][i++].item<double>() / size_;
}

void DataParallel::check_same(double value, const std::string& what) {
  if (size_ == 1) return;
  std::vector<at::Tensor> t = {torch::tensor({value, -value}, torch::kFloat64)};
  c10d::AllreduceOptions max;
  max.reduceOp = c10d::ReduceOp::MAX;
  guarded(rank_, size_, "all-reduce", [&] { group_->pg->allreduce(t, max)->wait(); });
  const double hi = t[0][0].item<double>(), lo = -t[0][1].item<double>();
  if (hi != lo) throw std::runtime_error(fmt::format("rank {} of {}: {} differs between the ranks ({} here, from {} to {})", rank_, size_, what, value, lo, hi));
}

void DataParallel::check_start(int start_epoch, torch::nn::Module& model) {
  check_same(start_epoch, "the epoch resumed from (every rank must read the same checkpoint folder)");
  check_same(parameter_checksum(model), "the initial parameters (every rank must read the same data)");
}

void DataParallel::check_parameters(torch::nn::Module& model, int epoch) {
  check_same(parameter_checksum(model), fmt::format("the parameters after epoch {}", epoch + 1));
}

double parameter_checksum(torch::nn::Module& model) {
  torch::NoGradGuard ng;
  double sum = 0;
  int64_t k = 0;
  auto add = [&](const torch::Tensor& t) {
    const auto d = t.detach().to(torch::kFloat64).reshape({-1});
    const auto w = torch::arange(1, d.numel() + 1, torch::kFloat64).mul_(1e-3).add_(static_cast<double>(++k));
    sum += (d * w).sum().item<double>() + d.square().sum().item<double>();
  };
  for (const auto& p : model.parameters()) add(p);
  for (const auto& b : model.buffers()) add(b);
  return sum;
}

}  // namespace mdn
