#include "mdn/filters/laplacian_l1.hpp"

#include <cmath>
#include <vector>

#include "mdn/util/pentadiagonal.hpp"

namespace mdn {

namespace {

// (D x)[i] = x[i] - 2 x[i+1] + x[i+2], i in [0, n-2).
void apply_d(const double* x, int n, double* out) {
  for (int i = 0; i + 2 < n; ++i) out[i] = x[i] - 2 * x[i + 1] + x[i + 2];
}
// out = D^T v (length n).
void apply_dt(const double* v, int n, double* out) {
  for (int i = 0; i < n; ++i) out[i] = 0;
  for (int i = 0; i + 2 < n; ++i) {
    out[i] += v[i];
    out[i + 1] -= 2 * v[i];
    out[i + 2] += v[i];
  }
}

// D D^T applied to z (length m = n - 2): pentadiagonal with 6, -4, 1.
void apply_ddt(const std::vector<double>& z, std::vector<double>& out) {
  const int m = static_cast<int>(z.size());
  out.assign(m, 0.0);
  for (int i = 0; i < m; ++i) {
    double s = 6 * z[i];
    if (i >= 1) s -= 4 * z[i - 1];
    if (i + 1 < m) s -= 4 * z[i + 1];
    if (i >= 2) s += z[i - 2];
    if (i + 2 < m) s += z[i + 2];
    out[i] = s;
  }
}

double channel_objective(const double* x, const double* y, int n, double lambda) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += (x[i] - y[i]) * (x[i] - y[i]);
  for (int i = 0; i + 2 < n; ++i) s += lambda * std::abs(x[i] - 2 * x[i + 1] + x[i + 2]);
  return s;
}

// min 1/2 ||y - x||^2 + c ||D x||_1 via its dual: min 1/2 z^T D D^T z - (D y)^T z, |z| <= c,
// x = y - D^T z (Kim, Koh, Boyd, Gorinevsky, "l1 trend filtering", SIAM Review 2009).
void trend_filter_channel(const double* y, int n, double c, double* x) {
  const int m = n - 2;
  if (m <= 0) {
    for (int i = 0; i < n; ++i) x[i] = y[i];
    return;
  }
  std::vector<double> Dy(m), z(m, 0.0), mu1(m, 1.0), mu2(m, 1.0), f1(m), f2(m), DDTz(m), DTz(n), w(m);
  apply_d(y, n, Dy.data());
  for (int i = 0; i < m; ++i) {
    f1[i] = z[i] - c;
    f2[i] = -z[i] - c;
  }
  // The interior-point phase stops at a relative duality gap of 1e-5; the polish below then
  // solves the identified face exactly.
  const double ALPHA = 0.01, BETA = 0.5, MU = 2, TOL = 1e-5;
  PentadiagonalWork work;
  std::vector<double> dz(m);
  double t = 1e-10, step = 1e300;
  std::vector<double> dd(m), de(m > 1 ? m - 1 : 1, -4.0), df(m > 2 ? m - 2 : 1, 1.0), r(m), dmu1(m), dmu2(m);
  std::vector<double> nz(m), nmu1(m), nmu2(m), nf1(m), nf2(m), tmp(m);
  auto residual_norm = [&](const std::vector<double>& zz, const std::vector<double>& m1, const std::vector<double>& m2,
                           const std::vector<double>& g1, const std::vector<double>& g2, double tt) {
    apply_ddt(zz, tmp);
    double s = 0;
    for (int i = 0; i < m; ++i) {
      const double rd = tmp[i] - Dy[i] + m1[i] - m2[i];
      const double c1 = -m1[i] * g1[i] - 1 / tt, c2 = -m2[i] * g2[i] - 1 / tt;
      s += rd * rd + c1 * c1 + c2 * c2;
    }
    return std::sqrt(s);
  };
  for (int it = 0; it < 100; ++it) {
    apply_dt(z.data(), n, DTz.data());
    apply_ddt(z, DDTz);
    double dtz2 = 0, dyz = 0, l1 = 0, musum = 0;
    for (int i = 0; i < n; ++i) dtz2 += DTz[i] * DTz[i];
    for (int i = 0; i < m; ++i) {
      dyz += Dy[i] * z[i];
      l1 += std::abs(Dy[i] - DDTz[i]);
      musum += mu1[i] + mu2[i];
    }
    const double pobj = 0.5 * dtz2 + c * l1;
    const double dobj = -0.5 * dtz2 + dyz;
    const double gap = pobj - dobj;
    if (gap <= TOL * std::max(1.0, std::abs(pobj))) break;
    if (step >= 0.2) t = std::max(2 * m * MU / gap, 1.2 * t);
    for (int i = 0; i < m; ++i) {
      dd[i] = 6.0 - mu1[i] / f1[i] - mu2[i] / f2[i];
      r[i] = -DDTz[i] + Dy[i] + (1 / t) / f1[i] - (1 / t) / f2[i];
    }
    dz = r;
    solve_pentadiagonal(dd, de, df, dz, work);
    for (int i = 0; i < m; ++i) {
      dmu1[i] = -(mu1[i] + ((1 / t) + dz[i] * mu1[i]) / f1[i]);
      dmu2[i] = -(mu2[i] + ((1 / t) - dz[i] * mu2[i]) / f2[i]);
    }
    const double res = residual_norm(z, mu1, mu2, f1, f2, t);
    step = 1.0;
    for (int i = 0; i < m; ++i) {
      if (dmu1[i] < 0) step = std::min(step, -0.99 * mu1[i] / dmu1[i]);
      if (dmu2[i] < 0) step = std::min(step, -0.99 * mu2[i] / dmu2[i]);
    }
    for (int ls = 0; ls < 40; ++ls) {
      bool feasible = true;
      for (int i = 0; i < m; ++i) {
        nz[i] = z[i] + step * dz[i];
        nmu1[i] = mu1[i] + step * dmu1[i];
        nmu2[i] = mu2[i] + step * dmu2[i];
        nf1[i] = nz[i] - c;
        nf2[i] = -nz[i] - c;
        if (nf1[i] >= 0 || nf2[i] >= 0) feasible = false;
      }
      if (feasible && residual_norm(nz, nmu1, nmu2, nf1, nf2, t) <= (1 - ALPHA * step) * res) break;
      step *= BETA;
    }
    z = nz;
    mu1 = nmu1;
    mu2 = nmu2;
    f1 = nf1;
    f2 = nf2;
  }
  apply_dt(z.data(), n, DTz.data());
  for (int i = 0; i < n; ++i) x[i] = y[i] - DTz[i];

  // Polish: at the optimum, (D x)_i = 0 where |z_i| < c, and z_i = c sign((D x)_i) elsewhere
  // (x = y - D^T z). Take the bound set the interior point suggests, solve the free coordinates
  // exactly, and repair the set from the KKT conditions (free ones past a bound join it, bound
  // ones whose (D x)_i has the wrong sign leave it) until it is consistent; keep the result when
  // it is no worse.
  std::vector<int> bound(m);  // 0 free, +1 / -1 at +c / -c
  for (int i = 0; i < m; ++i) bound[i] = std::abs(z[i]) > c * (1 - 1e-4) ? (z[i] > 0 ? 1 : -1) : 0;
  std::vector<double> zp(m), full, Dx(m), xp(n), dtp(n);
  auto ddt_entry = [](int a, int b) {
    const int d = std::abs(a - b);
    return d == 0 ? 6.0 : d == 1 ? -4.0 : d == 2 ? 1.0 : 0.0;
  };
  bool consistent = false;
  for (int round = 0; round < 30 && !consistent; ++round) {
    std::vector<int> free_idx;
    for (int i = 0; i < m; ++i) {
      zp[i] = bound[i] * c;
      if (!bound[i]) free_idx.push_back(i);
    }
    if (!free_idx.empty()) {
      apply_ddt(zp, full);
      const int k = static_cast<int>(free_idx.size());
      std::vector<double> d2(k, 6.0), e2(std::max(1, k - 1), 0.0), f2b(std::max(1, k - 2), 0.0), rhs(k);
      for (int i = 0; i < k; ++i) {
        rhs[i] = Dy[free_idx[i]] - full[free_idx[i]];
        if (i + 1 < k) e2[i] = ddt_entry(free_idx[i], free_idx[i + 1]);
        if (i + 2 < k) f2b[i] = ddt_entry(free_idx[i], free_idx[i + 2]);
      }
      solve_pentadiagonal(d2, e2, f2b, rhs, work);
      for (int i = 0; i < k; ++i) zp[free_idx[i]] = rhs[i];
    }
    apply_dt(zp.data(), n, dtp.data());
    for (int i = 0; i < n; ++i) xp[i] = y[i] - dtp[i];
    apply_d(xp.data(), n, Dx.data());
    consistent = true;
    const double tol = 1e-12 * (1 + c);
    for (int i = 0; i < m; ++i) {
      if (!bound[i] && std::abs(zp[i]) > c) {
        bound[i] = zp[i] > 0 ? 1 : -1;
        consistent = false;
      } else if (bound[i] && bound[i] * Dx[i] < -tol) {
        bound[i] = 0;
        consistent = false;
      }
    }
  }
  if (consistent && channel_objective(xp.data(), y, n, 2 * c) <= channel_objective(x, y, n, 2 * c))
    for (int i = 0; i < n; ++i) x[i] = xp[i];
}

}  // namespace

double laplacian_l1_objective(const Track& x, const Track& y, double lambda) {
  double s = 0;
  std::vector<double> xc(x.rows()), yc(x.rows());
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    for (Eigen::Index t = 0; t < x.rows(); ++t) {
      xc[t] = x(t, c);
      yc[t] = y(t, c);
    }
    s += channel_objective(xc.data(), yc.data(), static_cast<int>(x.rows()), lambda);
  }
  return s;
}

LaplacianL1Result laplacian_l1_adam(const Track& y, double lambda, int iterations, double lr0) {
  const int n = static_cast<int>(y.rows()), C = static_cast<int>(y.cols());
  Track x = y, m = Track::Zero(n, C), v = Track::Zero(n, C), g(n, C);
  const double b1 = 0.9, b2 = 0.999, eps = 1e-8;
  std::vector<double> s(std::max(0, n - 2));
  for (int it = 1; it <= iterations; ++it) {
    double lr = lr0;
    if (it > iterations / 2) lr /= 5;
    if (it > 3 * iterations / 4) lr /= 2;
    g = 2 * (x - y);
    for (int c = 0; c < C; ++c)
      for (int i = 0; i + 2 < n; ++i) {
        const double d = x(i, c) - 2 * x(i + 1, c) + x(i + 2, c);
        const double sg = lambda * ((d > 0) - (d < 0));
        g(i, c) += sg;
        g(i + 1, c) -= 2 * sg;
        g(i + 2, c) += sg;
      }
    m = b1 * m + (1 - b1) * g;
    v = b2 * v + (1 - b2) * g.cwiseProduct(g);
    const double c1 = 1 - std::pow(b1, it), c2 = 1 - std::pow(b2, it);
    x.array() -= lr * (m.array() / c1) / ((v.array() / c2).sqrt() + eps);
  }
  return {x, laplacian_l1_objective(x, y, lambda)};
}

LaplacianL1Result laplacian_l1_exact(const Track& y, double lambda) {
  const int n = static_cast<int>(y.rows());
  Track x(n, y.cols());
  std::vector<double> yc(n), xc(n);
  for (Eigen::Index c = 0; c < y.cols(); ++c) {
    for (int t = 0; t < n; ++t) yc[t] = y(t, c);
    // ||x - y||^2 + lambda |Dx|_1 = 2 (1/2 ||x - y||^2 + (lambda / 2) |Dx|_1)
    trend_filter_channel(yc.data(), n, 0.5 * lambda, xc.data());
    for (int t = 0; t < n; ++t) x(t, c) = xc[t];
  }
  return {x, laplacian_l1_objective(x, y, lambda)};
}

}  // namespace mdn
