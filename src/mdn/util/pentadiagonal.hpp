// A symmetric positive-definite pentadiagonal system, solved by banded LDL^T in O(n): the
// normal equations of every least-squares smoothing with a second-difference penalty.
//
// Contract. `solve_pentadiagonal` solves S z = r in place, S given by its diagonal d (n values)
// and its first and second off-diagonals e (n - 1 values, S[i][i+1]) and f (n - 2, S[i][i+2]).
// S must be positive definite (no pivoting); `work` is scratch space, reusable across calls.
#pragma once

#include <vector>

namespace mdn {

struct PentadiagonalWork {
  std::vector<double> D, l1, l2;
};

void solve_pentadiagonal(const std::vector<double>& d, const std::vector<double>& e, const std::vector<double>& f, std::vector<double>& r,
                         PentadiagonalWork& work);

}  // namespace mdn
