// The gated bigru's contract (denoiser_nets.hpp): with the gate fully open and no correction the
// estimate is the noisy input itself; fully closed, it is the Gaussian-smoothed base, checked
// against filters/gaussian_filter (the scipy definition); any length, one frame included; the
// configuration round-trips through JSON, and a configuration written before the gate existed
// reads as ungated.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mdn/filters/gaussian_filter.hpp"
#include "mdn/nn/denoiser_nets.hpp"
#include "mdn/nn/prior.hpp"

using namespace mdn;

namespace {

DenoiserNetConfig gated_config() {
  DenoiserNetConfig c;
  c.arch = "bigru";
  c.input_dim = 6;
  c.window = 20;
  c.hidden = 8;
  c.layers = 1;
  c.base_sigma = 1.0;
  c.gate = true;
  return c;
}

void set_parameter(DenoiserNet& net, const std::string& name, double value) {
  torch::NoGradGuard ng;
  auto params = net->named_parameters();
  ASSERT_TRUE(params.contains(name)) << name;
  params[name].fill_(value);
}

Eigen::MatrixXd random_track(int T, int D, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 0.3);
  Eigen::MatrixXd x(T, D);
  for (int t = 0; t < T; ++t)
    for (int d = 0; d < D; ++d) x(t, d) = n(rng);
  return x;
}

}  // namespace

TEST(GatedDenoiser, OpenGatePassesTheNoisyInputThrough) {
  torch::manual_seed(1);
  DenoiserNet net(gated_config(), nullptr);
  set_parameter(net, "gate_out.bias", 40.0);  // sigmoid(40) = 1 in float
  const Eigen::MatrixXd x = random_track(20, 6, 3);
  const Eigen::MatrixXd y = to_matrix(net->forward(to_tensor(x).unsqueeze(0)).first.squeeze(0));
  EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(GatedDenoiser, ClosedGateGivesTheGaussianBase) {
  torch::manual_seed(1);
  DenoiserNet net(gated_config(), nullptr);
  set_parameter(net, "gate_out.bias", -40.0);
  for (int T : {20, 7, 1}) {
    const Eigen::MatrixXd x = random_track(T, 6, 10 + T);
    const Eigen::MatrixXd y = to_matrix(net->forward(to_tensor(x).unsqueeze(0)).first.squeeze(0));
    ASSERT_EQ(y.rows(), T);
    EXPECT_LT((y - gaussian_filter(x, 1.0)).cwiseAbs().maxCoeff(), 1e-5) << "T = " << T;
  }
}

TEST(GatedDenoiser, AFreshNetworkStartsNearTheBase) {
  // Freshly built: gate sigmoid(-3) everywhere and zero correction.
  torch::manual_seed(2);
  DenoiserNet net(gated_config(), nullptr);
  const Eigen::MatrixXd x = random_track(20, 6, 4);
  const Eigen::MatrixXd y = to_matrix(net->forward(to_tensor(x).unsqueeze(0)).first.squeeze(0));
  const Eigen::MatrixXd base = gaussian_filter(x, 1.0);
  const double g = 1.0 / (1.0 + std::exp(3.0));
  EXPECT_LT((y - (base + g * (x - base))).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(GatedDenoiser, ConfigurationRoundTripsAndOldConfigurationsAreUngated) {
  const DenoiserNetConfig c = gated_config();
  const DenoiserNetConfig back = DenoiserNetConfig::from_json(c.to_json());
  EXPECT_TRUE(back.gate);
  EXPECT_DOUBLE_EQ(back.base_sigma, 1.0);
  auto old = c.to_json();
  old.erase("gate");
  EXPECT_FALSE(DenoiserNetConfig::from_json(old).gate);
}

TEST(GatedDenoiser, AGateWithoutABaseIsRefused) {
  DenoiserNetConfig c = gated_config();
  c.base_sigma = 0;
  EXPECT_THROW(DenoiserNet(c, nullptr), std::invalid_argument);
}
