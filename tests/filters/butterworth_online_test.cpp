// The one-way Butterworth stream against numpy: the transposed direct form II recursion written
// out in numpy, from the steady state of the first value (numpy solves for it), with the same
// coefficients; a gap holds the last value; the offline run is the stream.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>

#include "mdn/denoise/registry.hpp"
#include "mdn/filters/butterworth.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

TEST(ButterworthOnline, AgreesWithNumpyAndPassesConstants) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("bw_online");
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0, 0.1);
  Track x(80, 2);
  for (int t = 0; t < 80; ++t) x(t, 0) = std::sin(0.2 * t) + n(rng), x(t, 1) = 3.0;
  for (int t = 20; t < 23; ++t) x(t, 0) = std::numeric_limits<double>::quiet_NaN();
  const IirCoefficients c = butterworth_lowpass(2, 3.0, 30.0);
  {
    std::ofstream f(d + "/in.txt");
    f << std::setprecision(17);
    for (double v : c.b) f << v << " ";
    f << "\n";
    for (double v : c.a) f << v << " ";
    f << "\n";
    for (int t = 0; t < 80; ++t) f << x(t, 0) << "\n";
  }
  write_text(d + "/ref.py", R"PY(
import sys, numpy as np
rows = open(sys.argv[1]).read().split("\n")
b = np.array(rows[0].split(), float); a = np.array(rows[1].split(), float); x = np.array([float(v) for v in rows[2:] if v])
n = len(a) - 1
M = np.eye(n) + np.column_stack([a[1:], np.zeros((n, n - 1))]) - np.eye(n, k=1)
zi = np.linalg.solve(M, b[1:] - a[1:] * b[0])
last = x[0]; z = zi * x[0]; y = []
for v in x:
    if np.isnan(v): v = last
    last = v
    yt = b[0] * v + z[0]
    z = np.append(z[1:], 0.0) + b[1:] * v - a[1:] * yt
    y.append(yt)
np.savetxt(sys.argv[2], y, fmt="%.17g")
)PY");
  const RunResult r = run_shell("/usr/bin/python3 " + d + "/ref.py " + d + "/in.txt " + d + "/ref.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  MethodRegistry reg;
  register_classical_methods(reg);
  TrackInfo info;
  info.kind = TrackKind::Coordinates;
  info.fps = 30;
  const Track y = reg.make("butterworth-online:cutoff=3:order=2")->denoise(x, info);
  std::ifstream in(d + "/ref.txt");
  for (int t = 0; t < 80; ++t) {
    std::string s;
    in >> s;
    EXPECT_NEAR(y(t, 0), std::stod(s), 1e-12) << t;
    EXPECT_NEAR(y(t, 1), 3.0, 1e-12) << "a constant passes unchanged from the first frame";
  }
  info.fps = 5;
  EXPECT_THROW(reg.make("butterworth-online:cutoff=3")->denoise(x, info), std::exception) << "a cutoff above Nyquist is refused";
}
