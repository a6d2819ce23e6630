// The Kalman filter and its fixed-lag smoother against numpy, by their definition: the estimate
// of frame t is the Rauch-Tung-Striebel smoother over the frames up to t + lookahead, which numpy
// computes for every t (the filter forward, then a backward pass from frame t + lookahead to t). Gaps
// (NaN) and a channel that starts late are included; the method's offline run is the stream's.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>

#include "mdn/denoise/registry.hpp"
#include "mdn/filters/kalman.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Two channels, 90 frames at 30 fps: a noisy sine with a gap, and one that starts at frame 7.
std::vector<std::vector<double>> signal() {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 0.1);
  std::vector<std::vector<double>> x(90, std::vector<double>(2));
  for (int t = 0; t < 90; ++t) {
    x[t][0] = std::sin(0.15 * t) + n(rng);
    x[t][1] = t < 7 ? kNaN : 2.0 * std::cos(0.07 * t) + n(rng);
  }
  for (int t = 40; t < 44; ++t) x[t][0] = kNaN;
  return x;
}

const char* kReference = R"PY(
import sys, numpy as np
x = np.loadtxt(sys.argv[1]); model, q, lag, fps = sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
dt = 1 / fps
if model == "cv":
    F = np.array([[1, dt], [0, 1]]); Q = q * np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]])
else:
    F = np.array([[1, dt, dt**2 / 2], [0, 1, dt], [0, 0, 1]])
    Q = q * np.array([[dt**5 / 20, dt**4 / 8, dt**3 / 6], [dt**4 / 8, dt**3 / 3, dt**2 / 2], [dt**3 / 6, dt**2 / 2, dt]])
n = F.shape[0]
def forward(z):  # the filter's predicted and filtered states from the first value on
    first = next((i for i, v in enumerate(z) if not np.isnan(v)), None)
    xf, Pf, xp, Pp = {}, {}, {}, {}
    if first is None: return first, xf, Pf, xp, Pp
    for i in range(first, len(z)):
        if i == first:
            xp[i] = np.zeros(n); xp[i][0] = z[i]; Pp[i] = np.eye(n) * 1e6; Pp[i][0, 0] = 1
        else:
            xp[i] = F @ xf[i - 1]; Pp[i] = F @ Pf[i - 1] @ F.T + Q
        if np.isnan(z[i]):
            xf[i], Pf[i] = xp[i], Pp[i]
        else:
            K = Pp[i][:, 0] / (Pp[i][0, 0] + 1)
            xf[i] = xp[i] + K * (z[i] - xp[i][0]); Pf[i] = Pp[i] - np.outer(K, Pp[i][0, :])
    return first, xf, Pf, xp, Pp
T = x.shape[0]
est = np.full(x.shape, np.nan)
for c in range(x.shape[1]):
    first, xf, Pf, xp, Pp = forward(x[:, c])
    for t in range(T):
        if first is None or t < first: continue
        last = min(t + lag, T - 1)  # the RTS smoother over the frames up to t + lag, back to t
        xs = xf[last]
        for j in range(last - 1, t - 1, -1):
            C = Pf[j] @ F.T @ np.linalg.inv(Pp[j + 1])
            xs = xf[j] + C @ (xs - xp[j + 1])
        est[t, c] = xs[0]
np.savetxt(sys.argv[6], est, fmt="%.17g")
)PY";

void check_against_numpy(const std::string& model, double q, int lookahead) {
  const std::string d = temp_dir("kalman_np");
  const auto x = signal();
  {
    std::ofstream f(d + "/x.txt");
    f << std::setprecision(17);
    for (const auto& row : x) f << row[0] << " " << row[1] << "\n";
  }
  write_text(d + "/ref.py", kReference);
  std::ostringstream cmd;
  cmd << "/usr/bin/python3 " << d << "/ref.py " << d << "/x.txt " << model << " " << q << " " << lookahead << " 30 " << d << "/ref.txt";
  const RunResult r = run_shell(cmd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(d + "/ref.txt");
  std::vector<std::vector<double>> ref(x.size(), std::vector<double>(2));
  for (auto& row : ref)
    for (auto& v : row) {
      std::string s;
      in >> s;
      v = std::stod(s);
    }

  const MethodRegistry reg = [] {
    MethodRegistry r;
    register_classical_methods(r);
    return r;
  }();
  const auto method = reg.make("kalman:model=" + model + ":q=" + std::to_string(q) + ":lookahead=" + std::to_string(lookahead));
  EXPECT_EQ(method->requirements().lookahead, lookahead);
  TrackInfo info;
  info.kind = TrackKind::Coordinates;
  auto stream = method->open_stream(info, 2);
  std::vector<std::vector<double>> got;
  double y[2];
  for (size_t t = 0; t < x.size(); ++t) {
    if (stream->push(x[t].data(), y)) got.push_back({y[0], y[1]});
    EXPECT_EQ(got.size(), t + 1 >= static_cast<size_t>(lookahead) ? t + 1 - lookahead : 0u) << "frame t is out once t + lookahead is in";
  }
  while (stream->flush(y)) got.push_back({y[0], y[1]});
  ASSERT_EQ(got.size(), x.size());
  Track offline(x.size(), 2);
  for (size_t t = 0; t < x.size(); ++t) offline(t, 0) = x[t][0], offline(t, 1) = x[t][1];
  const Track off = method->denoise(offline, info);
  double worst = 0;
  for (size_t t = 0; t < x.size(); ++t)
    for (int c = 0; c < 2; ++c) {
      ASSERT_EQ(std::isnan(got[t][c]), std::isnan(ref[t][c])) << "frame " << t << " channel " << c;
      if (std::isnan(ref[t][c])) continue;
      worst = std::max(worst, std::abs(got[t][c] - ref[t][c]));
      EXPECT_EQ(got[t][c], off(t, c)) << "the offline run is the stream";
    }
  EXPECT_LT(worst, 1e-9) << model << " q=" << q << " lookahead=" << lookahead;
}

}  // namespace

TEST(Kalman, CausalFilterAgreesWithNumpy) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  check_against_numpy("cv", 3000, 0);
  check_against_numpy("ca", 1e6, 0);
}

TEST(Kalman, FixedLagSmootherAgreesWithNumpyOverTheFramesUpToTPlusLookahead) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  check_against_numpy("cv", 1000, 2);
  check_against_numpy("ca", 1e5, 8);
}

TEST(Kalman, ConstantsAndRampsPassThroughTheConstantVelocityModel) {
  KalmanLagState k(1, 30, KalmanModel::ConstantVelocity, 100, 3);
  double y = 0;
  int out = 0;
  for (int t = 0; t < 200; ++t) {
    const double x = 5 + 0.25 * t;
    if (k.push(&x, &y)) {
      if (out > 20) {
        EXPECT_NEAR(y, 5 + 0.25 * out, 1e-6) << "frame " << out;
      }
      ++out;
    }
  }
  EXPECT_THROW(KalmanLagState(1, 30, KalmanModel::ConstantVelocity, -1, 0), std::invalid_argument);
}
