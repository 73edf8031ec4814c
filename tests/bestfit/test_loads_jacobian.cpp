// The loads' Jacobian dp/dz (loads_jacobian.h) and the gradient of f(w)
// (Panozzo et al. 2013 Eq. 18) with the loads following the surface they
// produce: z = K(w)^-1 p(z), self-weight on mixed Voronoi cells of the
// surface (Panozzo Sec. 3). Checked against finite differences of the
// converged fixed point, where the gradient with the loads held misses.

#include "core/bestfit/loads_jacobian.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/bestfit/fit_objective.h"
#include "core/vertex_loads.h"
#include "tests/support/bumps_problem.h"

namespace voussoir {
namespace {

struct LoadedGrid {
  test_support::BumpsProblem bumps{0.2};
  std::vector<bool> supported;
  Eigen::VectorXd targets;

  LoadedGrid() {
    supported.assign(static_cast<size_t>(bumps.input.plan.rows()), false);
    for (int v : bumps.input.supports) supported[v] = true;
    targets = bumps.input.target->heights(bumps.input.plan);
  }
  Eigen::VectorXd loads(const Eigen::VectorXd& z) const {
    Eigen::MatrixX3d vertices(z.size(), 3);
    vertices << bumps.input.plan, z;
    return area_loads(vertices, bumps.input.faces, 0.5, DualArea::Voronoi, AreaMeasure::Surface);
  }
  // The heights of w at the fixed point z = K(w)^-1 p(z) (supports at 0).
  Eigen::VectorXd settled_heights(FitObjective& objective, const Eigen::VectorXd& w) const {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(targets.size());
    for (int round = 0; round < 200; ++round) {
      EXPECT_TRUE(objective.set_force_densities(w, loads(z), Eigen::VectorXd::Zero(z.size())));
      const double change = (objective.heights() - z).norm();
      z = objective.heights();
      if (change < 1e-15 * z.norm()) break;
    }
    return z;
  }
  double settled_energy(const Eigen::VectorXd& w) const {
    FitObjective objective(static_cast<int>(targets.size()), bumps.input.edges, supported);
    settled_heights(objective, w);
    return objective.energy(targets);
  }
};

TEST(LoadsJacobian, ProbeGroupsShareNoLoadAndMatchColumnByColumnDifferences) {
  const LoadedGrid grid;
  const LoadProbes probes = load_probes(static_cast<int>(grid.targets.size()), grid.bumps.input.faces, grid.supported);
  std::set<int> probed;
  for (const std::vector<int>& group : probes.groups) {
    std::set<int> rows;
    for (int j : group) {
      EXPECT_FALSE(grid.supported[j]);
      EXPECT_TRUE(probed.insert(j).second) << "vertex " << j << " probed twice";
      for (int i : probes.neighbours[j]) EXPECT_TRUE(rows.insert(i).second) << "load " << i << " seen twice";
    }
  }
  EXPECT_EQ(probed.size(), static_cast<size_t>(std::count(grid.supported.begin(), grid.supported.end(), false)));
  EXPECT_LE(probes.groups.size(), 20u);

  const Eigen::VectorXd z = 0.8 * grid.targets;
  const Eigen::VectorXd p = grid.loads(z);
  const Eigen::MatrixXd jacobian =
      loads_jacobian([&grid](const Eigen::VectorXd& h) { return grid.loads(h); }, z, p, probes);
  double largest = 0, worst = 0;
  for (int j = 0; j < z.size(); ++j) {
    if (grid.supported[j]) continue;
    Eigen::VectorXd up = z, down = z;
    up(j) += 1e-5, down(j) -= 1e-5;
    const Eigen::VectorXd column = (grid.loads(up) - grid.loads(down)) / 2e-5;
    largest = std::max(largest, column.cwiseAbs().maxCoeff());
    worst = std::max(worst, (column - jacobian.col(j)).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest, 0);
  EXPECT_LT(worst, 1e-5 * largest);
}

TEST(LoadsJacobian, GradientWithTheLoadsJacobianIsTheDerivativeOfTheSettledFit) {
  const LoadedGrid grid;
  const Eigen::Index edges = grid.bumps.input.edges.rows();
  Eigen::VectorXd w(edges), direction(edges);
  for (Eigen::Index e = 0; e < edges; ++e) {
    w(e) = 1.0 + 0.3 * std::sin(1.7 * e);
    direction(e) = std::cos(0.9 * e);
  }
  FitObjective objective(static_cast<int>(grid.targets.size()), grid.bumps.input.edges, grid.supported);
  const Eigen::VectorXd z = grid.settled_heights(objective, w);
  const LoadProbes probes = load_probes(static_cast<int>(z.size()), grid.bumps.input.faces, grid.supported);
  const Eigen::SparseMatrix<double> jacobian =
      loads_jacobian([&grid](const Eigen::VectorXd& h) { return grid.loads(h); }, z, grid.loads(z), probes);
  const double with_loads = objective.gradient(grid.targets, &jacobian).dot(direction);
  const double held_loads = objective.gradient(grid.targets).dot(direction);
  const double h = 1e-5;
  const double measured = (grid.settled_energy(w + h * direction) - grid.settled_energy(w - h * direction)) / (2 * h);
  EXPECT_NEAR(with_loads, measured, 1e-4 * std::abs(measured));
  EXPECT_GT(std::abs(held_loads - measured), 3e-3 * std::abs(measured)) << "the loads' derivative does not matter here";
}

}  // namespace
}  // namespace voussoir
