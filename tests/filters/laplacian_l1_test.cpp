#include "mdn/filters/laplacian_l1.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/test_support.hpp"

using namespace mdn;

namespace {
Track noisy_track(int n, int c, unsigned seed) { return mdn::test::noisy_sines(n, c, seed); }
}  // namespace

TEST(LaplacianL1, ExactSolverSatisfiesTheOptimalityConditions) {
  // At the optimum, 2 (x - y) + lambda D^T s = 0 for some s with s_i = sign((Dx)_i) where
  // (Dx)_i != 0 and |s_i| <= 1 elsewhere. Recover s from the first equation and check it.
  const Track y = noisy_track(60, 3, 1);
  const double lambda = 0.1;
  const Track x = laplacian_l1_exact(y, lambda).x;
  for (int c = 0; c < 3; ++c) {
    // D^T s = -2 (x - y) / lambda; D^T is (n x n-2) with full column rank: solve by forward substitution.
    const int n = 60;
    std::vector<double> r(n), s(n - 2, 0.0);
    for (int i = 0; i < n; ++i) r[i] = -2 * (x(i, c) - y(i, c)) / lambda;
    s[0] = r[0];
    s[1] = r[1] + 2 * s[0];
    for (int i = 2; i < n - 2; ++i) s[i] = r[i] + 2 * s[i - 1] - s[i - 2];
    for (int i = 0; i < n - 2; ++i) {
      const double d = x(i, c) - 2 * x(i + 1, c) + x(i + 2, c);
      EXPECT_LE(std::abs(s[i]), 1 + 1e-6) << i;
      if (std::abs(d) > 1e-8) {
        EXPECT_NEAR(s[i], d > 0 ? 1.0 : -1.0, 1e-5) << i;
      }
    }
  }
}

TEST(LaplacianL1, ExactObjectiveIsNoHigherThanThePapersAdamProcedure) {
  for (unsigned seed = 0; seed < 3; ++seed) {
    const Track y = noisy_track(60, 4, seed + 10);
    const auto exact = laplacian_l1_exact(y, 0.1);
    const auto adam = laplacian_l1_adam(y, 0.1, 10000, 0.05);
    EXPECT_LE(exact.objective, adam.objective + 1e-12) << seed;
    EXPECT_LE(exact.objective, laplacian_l1_objective(y, y, 0.1));
  }
}

TEST(LaplacianL1, LinesAreFixedPointsAndLargeLambdaGivesTheLeastSquaresLine) {
  Track line(20, 1);
  for (int i = 0; i < 20; ++i) line(i, 0) = 0.5 * i - 1;
  EXPECT_LT((laplacian_l1_exact(line, 1.0).x - line).cwiseAbs().maxCoeff(), 1e-9);
  const Track y = noisy_track(30, 1, 3);
  const Track x = laplacian_l1_exact(y, 1e4).x;
  // Least-squares line through y.
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (int i = 0; i < 30; ++i) {
    st += i;
    sy += y(i, 0);
    stt += i * i;
    sty += i * y(i, 0);
  }
  const double b = (30 * sty - st * sy) / (30 * stt - st * st), a = (sy - b * st) / 30;
  for (int i = 0; i < 30; ++i) EXPECT_NEAR(x(i, 0), a + b * i, 1e-7);
}
