#pragma once
// The L-BFGS search direction (Nocedal and Wright 2006, Algorithm 7.4, the
// two-loop recursion), shared by the best-fit descents (active_set_descent,
// moving_plan_descent; Panozzo Sec. 5.2, Appendix): -H g, H the inverse
// Hessian estimate from the stored pairs (s_k, y_k = change of the gradient
// over step s_k), oldest first, scaled by s^T y / y^T y of the newest.
//
// Inputs:
//   gradient  the gradient g, any Eigen dense field (#E vector, #D by 2)
//   s, y      the stored pairs (only the first min(#s, #y) are used)
// Output: the direction, shaped like g (-g without pairs).

#include <Eigen/Core>
#include <algorithm>
#include <deque>
#include <vector>

namespace voussoir {

template <class Field>
Field lbfgs_direction(const Field& gradient, const std::deque<Field>& s, const std::deque<Field>& y) {
  auto dot = [](const Field& a, const Field& b) { return (a.array() * b.array()).sum(); };
  Field q = gradient;
  const size_t m = std::min(s.size(), y.size());
  std::vector<double> alpha(m), rho(m);
  for (size_t k = m; k-- > 0;) {
    rho[k] = 1 / dot(y[k], s[k]);
    alpha[k] = rho[k] * dot(s[k], q);
    q -= alpha[k] * y[k];
  }
  if (m > 0) q *= dot(s[m - 1], y[m - 1]) / y[m - 1].squaredNorm();
  for (size_t k = 0; k < m; ++k) {
    const double beta = rho[k] * dot(y[k], q);
    q += (alpha[k] - beta) * s[k];
  }
  return -q;
}

}  // namespace voussoir
