// The moving-plan descent's f(u) and grad_u f (core/bestfit/moving_plan_problem.h;
// Panozzo et al. 2013 Eq. 18-19 with V = V(w), the Appendix's adjoints)
// against central differences of f, edge by edge: with the loads held, and
// with the loads following the surface (follow_loads: f at the loads' fixed
// point, dp/dz, dp/dx, dp/dy in the adjoints). The Bumps grid carries a
// pillar (an interior supported vertex), which moves in plan with the
// diagram: its own columns of dp/dx, dp/dy are part of the gradient.

#include "core/bestfit/moving_plan_problem.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/bestfit/fit_objective.h"
#include "core/vertex_loads.h"
#include "tests/support/bumps_problem.h"

namespace voussoir {
namespace {

struct PillarGrid {
  test_support::BumpsProblem bumps{0.25};
  std::vector<bool> supported, in_form;
  int pillar = -1;
  Eigen::VectorXd support_heights;

  PillarGrid() {
    const Eigen::MatrixX2d& plan = bumps.input.plan;
    supported.assign(static_cast<size_t>(plan.rows()), false);
    for (int v : bumps.input.supports) supported[v] = true;
    // The interior vertex nearest (0.1, 0.1): a pillar (off the centre, so the diagram is not symmetric about it).
    double nearest = 1e300;
    for (int v = 0; v < plan.rows(); ++v)
      if (!supported[v] && (plan.row(v) - Eigen::RowVector2d(0.1, 0.1)).norm() < nearest)
        nearest = (plan.row(v) - Eigen::RowVector2d(0.1, 0.1)).norm(), pillar = v;
    supported[pillar] = true;
    const Eigen::MatrixX2i& edges = bumps.input.edges;
    for (Eigen::Index e = 0; e < edges.rows(); ++e) in_form.push_back(!(supported[edges(e, 0)] && supported[edges(e, 1)]));
    support_heights = Eigen::VectorXd::Zero(plan.rows());
    support_heights(pillar) = 0.3;
  }
  Eigen::VectorXd loads(const Eigen::MatrixX2d& plan, const Eigen::VectorXd& z) const {
    Eigen::MatrixX3d vertices(z.size(), 3);
    vertices << plan, z;
    return area_loads(vertices, bumps.input.faces, 0.5, DualArea::Voronoi, AreaMeasure::Surface);
  }
};

// f at u: under `held` loads, or (held empty) at the loads' fixed point.
double energy_at(MovingPlanProblem& problem, const PillarGrid& grid, const LoadsOfSurface& loads_of,
                 const Eigen::VectorXd& u, const Eigen::VectorXd& held, PlanState& state) {
  const Eigen::VectorXd start = Eigen::VectorXd::Zero(grid.supported.size());
  EXPECT_TRUE(problem.evaluate(u, held.size() ? held : start, state));
  if (held.size() == 0) EXPECT_TRUE(problem.settle(loads_of, state, 400, 1e-15));
  return state.energy;
}

// Largest |g - central difference| over the edges of Gamma, and the largest |g|.
std::pair<double, double> gradient_error(bool follow_loads) {
  const PillarGrid grid;
  const Eigen::MatrixX2i& edges = grid.bumps.input.edges;
  const int n = static_cast<int>(grid.supported.size());
  FitObjective objective(n, edges, grid.supported);
  MovingPlanProblem problem(grid.bumps.input.faces, edges, grid.in_form, grid.supported, *grid.bumps.input.target,
                            objective, grid.bumps.input.plan, grid.support_heights, grid.bumps.input.plan, 3);
  const LoadsOfSurface loads_of = [&grid](const Eigen::MatrixX2d& p, const Eigen::VectorXd& z) {
    return grid.loads(p, z);
  };
  Eigen::VectorXd u(edges.rows());
  for (Eigen::Index e = 0; e < u.size(); ++e) u(e) = std::log(0.3) + 0.3 * std::sin(1.7 * e);
  PlanState state;
  // Held loads: those of the surface the settled state makes, so both checks see the same surface.
  energy_at(problem, grid, loads_of, u, Eigen::VectorXd(), state);
  const Eigen::VectorXd held = follow_loads ? Eigen::VectorXd() : grid.loads(state.plan, state.heights);
  energy_at(problem, grid, loads_of, u, held, state);
  EXPECT_GT((state.plan.row(grid.pillar) - grid.bumps.input.plan.row(grid.pillar)).norm(), 1e-4)
      << "the pillar does not move in plan";
  const Eigen::VectorXd g = problem.gradient(state, 1e-6, follow_loads ? &loads_of : nullptr);
  double worst = 0;
  const double h = 1e-5;
  for (Eigen::Index e = 0; e < u.size(); ++e) {
    if (!grid.in_form[static_cast<size_t>(e)]) {
      EXPECT_EQ(g(e), 0);
      continue;
    }
    Eigen::VectorXd up = u, down = u;
    up(e) += h, down(e) -= h;
    PlanState scratch;
    const double measured = (energy_at(problem, grid, loads_of, up, held, scratch) -
                             energy_at(problem, grid, loads_of, down, held, scratch)) /
                            (2 * h);
    worst = std::max(worst, std::abs(g(e) - measured));
  }
  return {worst, g.cwiseAbs().maxCoeff()};
}

TEST(MovingPlanProblem, GradientWithTheLoadsHeldMatchesCentralDifferences) {
  const auto [worst, largest] = gradient_error(false);
  EXPECT_GT(largest, 0);
  EXPECT_LT(worst, 1e-6 * largest);
}

// follow_loads: f at the loads' fixed point; the pillar's own load slopes included.
TEST(MovingPlanProblem, GradientWithTheLoadsFollowingMatchesCentralDifferences) {
  const auto [worst, largest] = gradient_error(true);
  EXPECT_GT(largest, 0);
  EXPECT_LT(worst, 1e-5 * largest);
}

}  // namespace
}  // namespace voussoir
