#include "mdn/util/pentadiagonal.hpp"

namespace mdn {

void solve_pentadiagonal(const std::vector<double>& d, const std::vector<double>& e, const std::vector<double>& f, std::vector<double>& r,
                         PentadiagonalWork& w) {
  const int m = static_cast<int>(d.size());
  w.D.resize(m);
  w.l1.assign(m, 0.0);
  w.l2.assign(m, 0.0);
  auto& D = w.D;
  auto& l1 = w.l1;
  auto& l2 = w.l2;
  for (int i = 0; i < m; ++i) {
    if (i >= 2) l2[i] = f[i - 2] / D[i - 2];
    if (i >= 1) l1[i] = (e[i - 1] - (i >= 2 ? l2[i] * D[i - 2] * l1[i - 1] : 0.0)) / D[i - 1];
    D[i] = d[i] - (i >= 1 ? l1[i] * l1[i] * D[i - 1] : 0.0) - (i >= 2 ? l2[i] * l2[i] * D[i - 2] : 0.0);
  }
  for (int i = 0; i < m; ++i) r[i] -= (i >= 1 ? l1[i] * r[i - 1] : 0.0) + (i >= 2 ? l2[i] * r[i - 2] : 0.0);
  for (int i = 0; i < m; ++i) r[i] /= D[i];
  for (int i = m - 1; i >= 0; --i) r[i] -= (i + 1 < m ? l1[i + 1] * r[i + 1] : 0.0) + (i + 2 < m ? l2[i + 2] * r[i + 2] : 0.0);
}

}  // namespace mdn
