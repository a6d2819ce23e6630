// The data-parallel layer (train/data_parallel.hpp) across real processes: two ranks, forked, each
// differentiate their half of a batch; after the all-reduce and one SGD step both hold the same
// parameters, bit for bit, and those of one process stepping on the whole batch (to float
// rounding). A value that differs between ranks is caught, and a rank that dies makes the other
// throw, within the timeout, a one-line error naming its rank.
#include "mdn/train/data_parallel.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <torch/torch.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>

#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

// Runs body(rank) in `ranks` child processes; returns their exit codes.
std::vector<int> run_ranks(int ranks, const std::function<int(int)>& body) {
  std::vector<pid_t> pids;
  for (int r = 0; r < ranks; ++r) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      int code = 99;
      try {
        code = body(r);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "rank %d: %s\n", r, e.what());
      }
      std::fflush(nullptr);
      ::_exit(code);
    }
    pids.push_back(pid);
  }
  std::vector<int> codes;
  for (pid_t p : pids) {
    int status = 0;
    ::waitpid(p, &status, 0);
    codes.push_back(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
  return codes;
}

// One SGD step of a small MLP on windows [first, end) of a fixed batch of 8; returns the parameters.
std::vector<torch::Tensor> one_step(DataParallel& dp, int first, int end) {
  torch::manual_seed(11);
  torch::nn::Sequential net(torch::nn::Linear(5, 7), torch::nn::Tanh(), torch::nn::Linear(7, 3));
  torch::manual_seed(12);
  const auto x = torch::randn({8, 5}), y = torch::randn({8, 3});
  torch::optim::SGD opt(net->parameters(), torch::optim::SGDOptions(0.5).momentum(0.9));
  const auto loss = (net->forward(x.slice(0, first, end)) - y.slice(0, first, end)).pow(2).mean();
  opt.zero_grad();
  loss.backward();
  dp.average_gradients(net->parameters());
  opt.step();
  std::vector<torch::Tensor> p;
  for (const auto& t : net->parameters()) p.push_back(t.detach().clone());
  return p;
}

DistributedOptions two_ranks(int rank, int port, int timeout_s = 30) {
  DistributedOptions o;
  o.world_size = 2;
  o.rank = rank;
  o.master = "127.0.0.1:" + std::to_string(port);
  o.timeout_s = timeout_s;
  return o;
}

}  // namespace

TEST(DataParallel, TwoRanksTakeTheStepOneProcessTakesOnTheWholeBatch) {
  const std::string d = temp_dir("data_parallel");
  const int port = free_tcp_port();
  const auto codes = run_ranks(2, [&](int rank) {
    DataParallel dp(two_ranks(rank, port));
    const auto [first, end] = batch_slice(8, two_ranks(rank, port));
    auto p = one_step(dp, first, end);
    torch::save(p, d + "/rank" + std::to_string(rank) + ".pt");
    return 0;
  });
  ASSERT_EQ(codes, (std::vector<int>{0, 0}));
  std::vector<torch::Tensor> r0, r1;
  torch::load(r0, d + "/rank0.pt");
  torch::load(r1, d + "/rank1.pt");
  DataParallel alone(DistributedOptions{1, 0, "127.0.0.1:1", 30});
  const auto single = one_step(alone, 0, 8), half = one_step(alone, 0, 4);
  ASSERT_EQ(r0.size(), single.size());
  for (size_t i = 0; i < r0.size(); ++i) {
    EXPECT_TRUE(torch::equal(r0[i], r1[i])) << "parameter " << i << " differs between the ranks";
    EXPECT_LT((r0[i] - single[i]).abs().max().item<double>(), 1e-6) << "parameter " << i << " is not the one-process step";
    EXPECT_GT((single[i] - half[i]).abs().max().item<double>(), 1e-4) << "the halves alone would pass too: a weak test";
  }
}

TEST(DataParallel, AValueThatDiffersBetweenRanksIsCaughtAndADeadRankStopsTheOther) {
  const std::string d = temp_dir("data_parallel_dead");
  int port = free_tcp_port();
  auto codes = run_ranks(2, [&](int rank) {
    DataParallel dp(two_ranks(rank, port));
    dp.check_same(42.0, "the answer");
    try {
      dp.check_same(rank, "the rank");
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).find("the rank differs between the ranks") != std::string::npos ? 0 : 2;
    }
    return 1;
  });
  EXPECT_EQ(codes, (std::vector<int>{0, 0}));
  port = free_tcp_port();
  const auto t0 = std::chrono::steady_clock::now();
  codes = run_ranks(2, [&](int rank) {
    DataParallel dp(two_ranks(rank, port, 20));
    if (rank == 1) ::_exit(0);  // dies without a word
    torch::nn::Linear lin(3, 2);
    lin->forward(torch::ones({1, 3})).sum().backward();
    try {
      dp.average_gradients(lin->parameters());
    } catch (const std::runtime_error& e) {
      std::ofstream(d + "/message.txt") << e.what();
      return 0;
    }
    return 1;
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(codes, (std::vector<int>{0, 0}));
  EXPECT_LT(seconds, 25.0);
  const std::string msg = read_text(d + "/message.txt");
  EXPECT_NE(msg.find("rank 0 of 2"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(DataParallel, FlagsAndTorchrunVariablesAreChecked) {
  ::setenv("WORLD_SIZE", "4", 1);
  ::setenv("RANK", "3", 1);
  ::setenv("MASTER_ADDR", "10.0.0.7", 1);
  ::setenv("MASTER_PORT", "29400", 1);
  DistributedOptions o = resolve_distributed({});
  EXPECT_EQ(o.world_size, 4);
  EXPECT_EQ(o.rank, 3);
  EXPECT_EQ(o.master, "10.0.0.7:29400");
  DistributedOptions flags;
  flags.world_size = 2;
  flags.rank = 1;
  flags.master = "127.0.0.1:1234";
  o = resolve_distributed(flags);
  EXPECT_EQ(o.world_size, 2);
  EXPECT_EQ(o.master, "127.0.0.1:1234");
  for (const char* v : {"WORLD_SIZE", "RANK", "MASTER_ADDR", "MASTER_PORT"}) ::unsetenv(v);
  EXPECT_EQ(resolve_distributed({}).world_size, 1);
  EXPECT_THROW(resolve_distributed(DistributedOptions{2, 2, "", 30}), std::exception);
  EXPECT_THROW(resolve_distributed(DistributedOptions{2, 0, "nohost", 30}), std::exception);
  EXPECT_THROW(resolve_distributed(DistributedOptions{2, 0, "h:99999", 30}), std::exception);
  EXPECT_EQ(batch_slice(3, DistributedOptions{1, 0, "127.0.0.1:1", 30}), std::make_pair(0, 3));
  EXPECT_EQ(batch_slice(12, DistributedOptions{3, 2, "127.0.0.1:1", 30}), std::make_pair(8, 12));
  EXPECT_THROW(batch_slice(64, DistributedOptions{3, 0, "127.0.0.1:1", 30}), std::exception);
}
