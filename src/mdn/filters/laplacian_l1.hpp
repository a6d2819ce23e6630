// The paper's section 4.2 objective, per channel: f(x) = ||x - y||^2 + lambda ||D x||_1, D the
// second difference (x[t+1] - 2 x[t] + x[t-1], frames 1..T-2). Two solvers of the same objective:
//  - `laplacian_l1_adam`: the paper's procedure verbatim: Adam (beta 0.9/0.999, eps 1e-8) from
//    x = y, learning rate 0.05, 10000 iterations, the rate divided by 5 at half and by 2 at three
//    quarters of the iterations; the subgradient of |.| is sign(.) (0 at 0, as autograd does).
//  - `laplacian_l1_exact`: the convex problem solved exactly: a primal-dual interior-point method
//    on its dual (a box-constrained QP, Kim, Koh, Boyd and Gorinevsky 2009), pentadiagonal
//    solves, then an active-set polish that solves the KKT system of the identified face exactly.
#pragma once

#include "mdn/filters/track.hpp"

namespace mdn {

struct LaplacianL1Result {
  Track x;
  double objective = 0;  // summed over channels
};

double laplacian_l1_objective(const Track& x, const Track& y, double lambda);
LaplacianL1Result laplacian_l1_adam(const Track& y, double lambda = 0.1, int iterations = 10000, double lr = 0.05);
LaplacianL1Result laplacian_l1_exact(const Track& y, double lambda = 0.1);

}  // namespace mdn
