// Savitzky-Golay with a lookahead (filters/causal_savgol.hpp) against numpy's polyfit, by its
// definition: frame t from the polynomial through the window that ends at t + lookahead (the
// frames that exist; missing values left out), and against the centred filter in the interior.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>

#include "mdn/denoise/registry.hpp"
#include "mdn/filters/causal_savgol.hpp"
#include "mdn/filters/savitzky_golay.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

Track noisy_sine(int frames, int channels, int seed) { return noisy_sines(frames, channels, seed, 0.13); }

Track run_stream(const std::string& spec, const Track& x) {
  MethodRegistry reg;
  register_classical_methods(reg);
  TrackInfo info;
  info.kind = TrackKind::Coordinates;
  return reg.make(spec)->denoise(x, info);
}

}  // namespace

TEST(CausalSavgol, AgreesWithNumpyPolyfitOverTheWindowEndingAtTPlusLookahead) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("csg_np");
  Track x = noisy_sine(70, 2, 9);
  for (int t = 30; t < 33; ++t) x(t, 1) = std::numeric_limits<double>::quiet_NaN();
  {
    std::ofstream f(d + "/x.txt");
    f << std::setprecision(17);
    for (int t = 0; t < x.rows(); ++t) f << x(t, 0) << " " << x(t, 1) << "\n";
  }
  write_text(d + "/ref.py", R"PY(
import sys, numpy as np
x = np.loadtxt(sys.argv[1]); W, p, L = int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
T = len(x); est = np.full(x.shape, np.nan)
for t in range(T):
    e = min(t + L, T - 1); b = max(0, e - W + 1)
    for c in range(x.shape[1]):
        u = np.arange(b, e + 1) - t; z = x[b:e + 1, c]; ok = ~np.isnan(z)
        if ok.sum() == 0: continue
        deg = min(p, ok.sum() - 1)
        est[t, c] = np.polyval(np.polyfit(u[ok], z[ok], deg), 0.0)
np.savetxt(sys.argv[5], est, fmt="%.17g")
)PY");
  for (const auto& [w, o, l] : std::vector<std::tuple<int, int, int>>{{9, 2, 0}, {13, 3, 2}, {7, 1, 6}}) {
    std::ostringstream cmd;
    cmd << "/usr/bin/python3 " << d << "/ref.py " << d << "/x.txt " << w << " " << o << " " << l << " " << d << "/ref.txt";
    const RunResult r = run_shell(cmd.str());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(d + "/ref.txt");
    const Track got = run_stream("savgol-online:window=" + std::to_string(w) + ":order=" + std::to_string(o) + ":lookahead=" + std::to_string(l), x);
    for (int t = 0; t < x.rows(); ++t)
      for (int c = 0; c < 2; ++c) {
        std::string s;
        in >> s;
        EXPECT_NEAR(got(t, c), std::stod(s), 1e-9) << "window " << w << " order " << o << " lookahead " << l << " frame " << t << " channel " << c;
      }
  }
}

TEST(CausalSavgol, CentredLookaheadIsTheCentredFilterInTheInterior) {
  const Track x = noisy_sine(80, 3, 4);
  const Track centred = savitzky_golay(x, 11, 3);
  const Track online = run_stream("savgol-online:window=11:order=3:lookahead=5", x);
  for (int t = 5; t + 5 < x.rows(); ++t)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(online(t, c), centred(t, c), 1e-9) << t;
}

TEST(CausalSavgol, StreamHandsOutEachFrameOnceItsLookaheadIsIn) {
  CausalSavgolState s(1, 5, 1, 3);
  double y = 0;
  int out = 0;
  for (int t = 0; t < 10; ++t) {
    const double v = 2.0 * t + 1;  // a line passes unchanged
    if (s.push(&v, &y)) {
      EXPECT_NEAR(y, 2.0 * out + 1, 1e-9);
      ++out;
    }
    EXPECT_EQ(out, std::max(0, t + 1 - 3));
  }
  while (s.flush(&y)) EXPECT_NEAR(y, 2.0 * out++ + 1, 1e-9);
  EXPECT_EQ(out, 10);
  EXPECT_THROW(CausalSavgolState(1, 5, 1, 5), std::invalid_argument);
}
