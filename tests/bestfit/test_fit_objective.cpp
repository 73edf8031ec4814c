// Best-fit energy and gradient (Panozzo et al. 2013 Eq. 18, Appendix): the
// adjoint gradient and the Jacobian products match finite differences.

#include "core/bestfit/fit_objective.h"

#include <gtest/gtest.h>

#include <random>

#include "core/bestfit/form_diagram_grid.h"
#include "core/network.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

struct Network {
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
  Eigen::VectorXd w, loads, heights, targets;
  int n = 0;
};

Network random_setup(unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  PlanDomain domain;
  domain.outer = circle_polygon({0, 0}, 1, 30);
  domain.holes.push_back(circle_polygon({0.3, 0}, 0.25, 10));
  const FormDiagram diagram = triangulate_domain(domain, 0.22);
  Network s;
  s.edges = edges_from_faces(diagram.faces);
  s.n = static_cast<int>(diagram.vertices.rows());
  s.supported.assign(s.n, false);
  for (int v : diagram.boundary_loops[0]) s.supported[v] = true;
  s.w.resize(s.edges.rows());
  for (Eigen::Index e = 0; e < s.w.size(); ++e) s.w(e) = uniform(random);
  s.loads.resize(s.n);
  s.heights.resize(s.n);
  s.targets.resize(s.n);
  for (int v = 0; v < s.n; ++v) {
    s.loads(v) = uniform(random);
    s.heights(v) = s.supported[v] ? uniform(random) - 1 : 0;
    s.targets(v) = uniform(random);
  }
  return s;
}

TEST(FitObjective, SolveMatchesTheEquilibriumSolver) {
  const Network s = random_setup(1);
  FitObjective objective(s.n, s.edges, s.supported);
  ASSERT_TRUE(objective.set_force_densities(s.w, s.loads, s.heights));
  const auto reference = solve_vertical_equilibrium(s.edges, s.supported, s.w, s.loads, s.heights);
  EXPECT_LT((objective.heights() - reference.heights).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(FitObjective, GradientMatchesFiniteDifferences) {
  for (unsigned seed : {2u, 3u, 4u}) {
    const Network s = random_setup(seed);
    FitObjective objective(s.n, s.edges, s.supported);
    ASSERT_TRUE(objective.set_force_densities(s.w, s.loads, s.heights));
    const Eigen::VectorXd gradient = objective.gradient(s.targets);
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> pick(0, static_cast<int>(s.w.size()) - 1);
    for (int trial = 0; trial < 20; ++trial) {
      const int e = pick(random);
      const double h = 1e-6 * s.w(e);
      Eigen::VectorXd plus = s.w, minus = s.w;
      plus(e) += h;
      minus(e) -= h;
      objective.set_force_densities(plus, s.loads, s.heights);
      const double f_plus = objective.energy(s.targets);
      objective.set_force_densities(minus, s.loads, s.heights);
      const double f_minus = objective.energy(s.targets);
      const double difference = (f_plus - f_minus) / (2 * h);
      EXPECT_NEAR(gradient(e), difference, 1e-6 * (std::abs(difference) + gradient.cwiseAbs().maxCoeff()))
          << "edge " << e;
    }
    // Random direction: directional derivative.
    objective.set_force_densities(s.w, s.loads, s.heights);
    Eigen::VectorXd direction = Eigen::VectorXd::Random(s.w.size());
    const double h = 1e-6;
    objective.set_force_densities(s.w + h * direction, s.loads, s.heights);
    const double f_plus = objective.energy(s.targets);
    objective.set_force_densities(s.w - h * direction, s.loads, s.heights);
    const double f_minus = objective.energy(s.targets);
    EXPECT_NEAR(gradient.dot(direction), (f_plus - f_minus) / (2 * h), 1e-6 * std::abs(gradient.dot(direction)) + 1e-12);
  }
}

TEST(FitObjective, JacobianProductsAreAdjointAndMatchDifferences) {
  const Network s = random_setup(9);
  FitObjective objective(s.n, s.edges, s.supported);
  ASSERT_TRUE(objective.set_force_densities(s.w, s.loads, s.heights));
  const Eigen::VectorXd direction = Eigen::VectorXd::Random(s.w.size());
  Eigen::VectorXd u = Eigen::VectorXd::Random(s.n);
  for (int v = 0; v < s.n; ++v)
    if (s.supported[v]) u(v) = 0;
  const Eigen::VectorXd jv = objective.jacobian_times(direction);
  const Eigen::VectorXd jtu = objective.jacobian_transpose_times(u);
  EXPECT_NEAR(u.dot(jv), jtu.dot(direction), 1e-10 * std::abs(u.dot(jv)));
  const Eigen::VectorXd z = objective.heights();
  const double h = 1e-6;
  objective.set_force_densities(s.w + h * direction, s.loads, s.heights);
  const Eigen::VectorXd z_plus = objective.heights();
  objective.set_force_densities(s.w - h * direction, s.loads, s.heights);
  const Eigen::VectorXd z_minus = objective.heights();
  EXPECT_LT(((z_plus - z_minus) / (2 * h) - jv).cwiseAbs().maxCoeff(), 1e-6 * jv.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace voussoir
