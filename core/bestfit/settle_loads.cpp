#include "core/bestfit/settle_loads.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/self_weight_equilibrium.h"

namespace voussoir {

SettleLoadsResult settle_loads(FitObjective& objective, const std::vector<std::vector<int>>& faces,
                               const Eigen::VectorXd& densities, const std::vector<bool>& supported,
                               const std::function<Eigen::VectorXd(const Eigen::MatrixX2d&)>& support_heights,
                               Eigen::MatrixX2d& plan, Eigen::VectorXd& heights, const SettleLoadsOptions& options) {
  SettleLoadsResult result;
  const Eigen::Index n = plan.rows();
  Eigen::MatrixX3d surface(n, 3);
  auto lifted = [&](const Eigen::VectorXd& z) -> const Eigen::MatrixX3d& {
    surface.leftCols<2>() = plan;
    surface.col(2) = z;
    return surface;
  };
  auto loads_of = [&](const Eigen::VectorXd& z) {
    return area_loads(lifted(z), faces, options.density, options.area_kind, options.area_measure);
  };
  auto fail = [&](const std::string& message) {
    result.message = message;
    return result;
  };
  Eigen::VectorXd loads = loads_of(heights);
  double change = 0;
  int round = 0;
  for (; round < options.plain_rounds; ++round) {
    if (!report_progress(options.progress, double(round) / options.plain_rounds, "last pass")) {
      result.cancelled = true;
      return fail(cancelled_message());
    }
    const Eigen::VectorXd new_loads = loads_of(heights);
    change = (new_loads - loads).cwiseAbs().maxCoeff() / std::max(new_loads.cwiseAbs().maxCoeff(), 1e-300);
    loads = new_loads;
    if (round > 0 && change <= options.plain_tolerance) break;
    if (!std::isfinite(change) || change > 1e6) break;
    if (round >= options.newton_after_rounds && change > options.newton_threshold) break;
    // The plan solve depends on w and the supports' plan positions alone: once is enough.
    if (options.correct_plan && round == 0) {
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      for (int axis = 0; axis < 2; ++axis) {
        if (!objective.set_force_densities(densities, zero, plan.col(axis)))
          return fail("the plan correction's system is singular");
        plan.col(axis) = objective.heights();
      }
    }
    const Eigen::VectorXd support_z = support_heights(plan);
    for (Eigen::Index v = 0; v < n; ++v)
      if (supported[v]) heights(v) = support_z(v);
    if (!objective.set_force_densities(densities, loads, heights)) return fail("the final solve is singular");
    heights = objective.heights();
  }
  result.plain_rounds = round;
  result.plain_change = change;
  if (change <= options.tolerance) {
    result.settled = true;
    result.loads = loads;
    return result;
  }
  if (!options.newton || options.area_measure != AreaMeasure::Surface || !std::isfinite(change) || change > 1e6) {
    std::ostringstream message;
    message << "the loads do not settle on the surface they produce (relative change ";
    if (std::isfinite(change))
      message << change;
    else
      message << "not finite: the heights diverged";
    message << " after " << round << " rounds): with these supports the surface grows too steep for its own weight";
    return fail(message.str());
  }

  // Newton-Krylov on G(F) - F from where the plain loop stopped.
  const Eigen::VectorXd support_z = support_heights(plan);
  Eigen::VectorXd start = heights;
  for (Eigen::Index v = 0; v < n; ++v)
    if (supported[v]) start(v) = support_z(v);
  SelfWeightOptions weight;
  weight.density = options.density;
  weight.area_kind = options.area_kind;
  weight.tolerance = std::min(options.tolerance, 1e-12);
  weight.method = SelfWeightMethod::Newton;
  const SelfWeightResult newton = iterate_self_weight(
      lifted(start), faces, supported, Eigen::VectorXd::Zero(n), Eigen::VectorXd(),
      [&](const Eigen::VectorXd& f) -> Eigen::VectorXd {
        if (!objective.set_force_densities(densities, f, start))
          return Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
        return objective.heights();
      },
      weight);
  result.newton = true;
  result.newton_solves = newton.iterations;
  result.newton_residual = newton.load_residual;
  if (newton.converged || newton.load_residual <= options.tolerance) {
    heights = newton.heights;
    result.loads = loads_of(heights);
    result.settled = true;
    return result;
  }
  std::ostringstream message;
  message << "the loads do not settle on the surface they produce: the plain loop ended at a relative change of "
          << change << " after " << round << " rounds, Newton-Krylov at a residual of " << newton.load_residual
          << " after " << newton.iterations << " equilibrium solves (" << newton.newton_steps
          << " Newton steps): with these supports the surface grows too steep for its own weight";
  return fail(message.str());
}

}  // namespace voussoir
