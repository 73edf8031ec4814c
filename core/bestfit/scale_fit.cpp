#include "core/bestfit/scale_fit.h"

#include <sstream>

namespace voussoir {

ScaleFitResult scale_fit(FitObjective& objective, const Eigen::VectorXd& force_densities,
                         const Eigen::VectorXd& loads, const Eigen::VectorXd& targets) {
  ScaleFitResult result;
  const std::vector<bool>& supported = objective.supported();
  const int n = static_cast<int>(targets.size());
  // a: supports at their heights, no load.
  if (!objective.set_force_densities(force_densities, Eigen::VectorXd::Zero(n), targets)) {
    result.message = "the equilibrium matrix is not positive definite";
    return result;
  }
  const Eigen::VectorXd unloaded = objective.heights();
  // b: loads only (K^{-1} p_U), reusing the factorisation.
  const Eigen::VectorXd loaded = objective.solve(loads);
  double numerator = 0, denominator = 0;
  for (int v = 0; v < n; ++v)
    if (!supported[v]) {
      numerator += loaded(v) * (targets(v) - unloaded(v));
      denominator += loaded(v) * loaded(v);
    }
  if (!(denominator > 0)) {
    result.message = "the loads produce no displacement (no load on any unsupported vertex)";
    return result;
  }
  result.scale = numerator / denominator;
  if (!(result.scale > 0)) {
    std::ostringstream message;
    message << "the best scale r = " << result.scale
            << " is not positive: the target lies below the unloaded surface spanned between its supports, so no "
               "compression-only surface of this form diagram approaches it";
    result.message = message.str();
    return result;
  }
  result.heights = unloaded + result.scale * loaded;
  for (int v = 0; v < n; ++v)
    if (supported[v]) result.heights(v) = targets(v);
  result.energy = 0;
  for (int v = 0; v < n; ++v)
    if (!supported[v]) result.energy += (result.heights(v) - targets(v)) * (result.heights(v) - targets(v));
  result.success = true;
  return result;
}

}  // namespace voussoir
