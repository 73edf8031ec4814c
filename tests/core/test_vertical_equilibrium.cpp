// Vertical equilibrium: residuals on random networks, agreement with an
// independent dense solver, exact closed forms, a refinement study, and
// singular networks.

#include "core/vertical_equilibrium.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <set>

namespace voussoir {
namespace {

struct Network {
  int num_vertices = 0;
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
  Eigen::VectorXd force_densities, loads, heights;
};

// A random connected graph (random spanning tree plus extra edges), random
// supports, densities spread over `decades` orders of magnitude.
Network random_network(int n, int extra_edges, double decades, std::mt19937& random) {
  Network network;
  network.num_vertices = n;
  std::set<std::pair<int, int>> edges;
  for (int v = 1; v < n; ++v) {
    const int parent = std::uniform_int_distribution<int>(0, v - 1)(random);
    edges.insert({parent, v});
  }
  std::uniform_int_distribution<int> vertex(0, n - 1);
  while (static_cast<int>(edges.size()) < n - 1 + extra_edges) {
    const int a = vertex(random), b = vertex(random);
    if (a != b) edges.insert({std::min(a, b), std::max(a, b)});
  }
  network.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  int e = 0;
  for (const auto& [a, b] : edges) network.edges.row(e++) << a, b;
  network.supported.assign(n, false);
  for (int k = 0; k < std::max(1, n / 10); ++k) network.supported[vertex(random)] = true;
  std::uniform_real_distribution<double> exponent(-decades / 2, decades / 2), unit(0, 1);
  network.force_densities.resize(network.edges.rows());
  for (Eigen::Index k = 0; k < network.force_densities.size(); ++k)
    network.force_densities(k) = std::pow(10.0, exponent(random));
  network.loads.resize(n);
  network.heights.resize(n);
  for (int v = 0; v < n; ++v) {
    network.loads(v) = 0.1 + unit(random);
    network.heights(v) = network.supported[v] ? unit(random) : 0.0;
  }
  return network;
}

VerticalEquilibriumResult solve(const Network& network) {
  return solve_vertical_equilibrium(network.edges, network.supported, network.force_densities, network.loads,
                                    network.heights);
}

// Independent solver: dense assembly of the full system with the supported
// rows replaced by z_i = given, LU with partial pivoting.
Eigen::VectorXd dense_reference(const Network& network) {
  const int n = network.num_vertices;
  Eigen::MatrixXd matrix = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = network.loads;
  for (Eigen::Index e = 0; e < network.edges.rows(); ++e) {
    const int a = network.edges(e, 0), b = network.edges(e, 1);
    const double q = network.force_densities(e);
    matrix(a, a) += q;
    matrix(b, b) += q;
    matrix(a, b) -= q;
    matrix(b, a) -= q;
  }
  for (int v = 0; v < n; ++v)
    if (network.supported[v]) {
      matrix.row(v).setZero();
      matrix(v, v) = 1;
      rhs(v) = network.heights(v);
    }
  return matrix.partialPivLu().solve(rhs);
}

TEST(VerticalEquilibrium, ResidualIsTinyOnRandomNetworks) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 40; ++trial) {
    const Network network = random_network(20 + 30 * trial, 2 * (20 + 30 * trial), trial % 2 ? 6.0 : 2.0, random);
    const VerticalEquilibriumResult result = solve(network);
    ASSERT_TRUE(result.success) << result.message;
    EXPECT_LE(result.max_relative_residual, 1e-10) << "trial " << trial;
    for (int v = 0; v < network.num_vertices; ++v)
      if (network.supported[v]) EXPECT_EQ(result.heights(v), network.heights(v));
  }
}

TEST(VerticalEquilibrium, AgreesWithIndependentDenseSolver) {
  std::mt19937 random(12);
  for (int trial = 0; trial < 20; ++trial) {
    const Network network = random_network(50 + 10 * trial, 120, 3.0, random);
    const VerticalEquilibriumResult result = solve(network);
    ASSERT_TRUE(result.success) << result.message;
    const Eigen::VectorXd reference = dense_reference(network);
    EXPECT_LE((result.heights - reference).norm(), 1e-9 * reference.norm()) << "trial " << trial;
  }
}

TEST(VerticalEquilibrium, ResultIsScaleInvariant) {
  // Scaling all force densities by s divides the rise above the supports by s.
  std::mt19937 random(13);
  Network network = random_network(200, 300, 2.0, random);
  for (int v = 0; v < network.num_vertices; ++v) network.heights(v) = 0;
  const VerticalEquilibriumResult base = solve(network);
  for (double scale : {1e-8, 1e-3, 1e3, 1e8}) {
    Network scaled = network;
    scaled.force_densities *= scale;
    const VerticalEquilibriumResult result = solve(scaled);
    ASSERT_TRUE(result.success);
    EXPECT_LE((result.heights * scale - base.heights).norm(), 1e-10 * base.heights.norm());
    EXPECT_LE(result.max_relative_residual, 1e-10);
  }
}

// Square grid, unit force densities, loads p h^2: the discrete Laplacian is
// exact on quadratics, so z = p / (4 q) (C - x^2 - y^2) solves it exactly
// when the supports (the grid boundary) carry that height.
TEST(VerticalEquilibrium, ExactOnParaboloidOverSquareGrid) {
  for (double q : {1e-3, 1.0, 1e3}) {
    const int n = 24;
    const double h = 1.0 / n, p = 2.0, C = 3.0;
    Network network;
    network.num_vertices = (n + 1) * (n + 1);
    std::vector<Eigen::Vector2i> edges;
    network.supported.assign(network.num_vertices, false);
    Eigen::VectorXd exact(network.num_vertices);
    network.loads = Eigen::VectorXd::Constant(network.num_vertices, p * h * h);
    network.heights = Eigen::VectorXd::Zero(network.num_vertices);
    for (int y = 0; y <= n; ++y)
      for (int x = 0; x <= n; ++x) {
        const int v = y * (n + 1) + x;
        const double px = x * h - 0.3, py = y * h - 0.6;
        exact(v) = p / (4 * q) * (C - px * px - py * py);
        if (x < n) edges.emplace_back(v, v + 1);
        if (y < n) edges.emplace_back(v, v + n + 1);
        if (x == 0 || y == 0 || x == n || y == n) {
          network.supported[v] = true;
          network.heights(v) = exact(v);
        }
      }
    network.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
    for (size_t e = 0; e < edges.size(); ++e) network.edges.row(static_cast<Eigen::Index>(e)) = edges[e].transpose();
    network.force_densities = Eigen::VectorXd::Constant(network.edges.rows(), q);
    const VerticalEquilibriumResult result = solve(network);
    ASSERT_TRUE(result.success);
    EXPECT_LE((result.heights - exact).cwiseAbs().maxCoeff(), 1e-11 * exact.cwiseAbs().maxCoeff()) << "q " << q;
  }
}

// Refinement study against the continuous membrane: -q Laplacian(z) = p on
// the unit square, z = 0 on the boundary (Fourier series solution). The
// 5-point discretisation converges at second order; the measured order must
// be 2 within 0.1.
double membrane_centre_height(double p, double q) {
  const double pi = 3.14159265358979323846;
  double sum = 0;
  for (int m = 1; m < 400; m += 2)
    for (int k = 1; k < 400; k += 2)
      sum += std::sin(m * pi / 2) * std::sin(k * pi / 2) / (m * k * (double(m) * m + double(k) * k));
  return 16 * p / (std::pow(pi, 4) * q) * sum;
}

double grid_centre_height(int n, double p, double q) {
  const double h = 1.0 / n;
  Network network;
  network.num_vertices = (n + 1) * (n + 1);
  std::vector<Eigen::Vector2i> edges;
  network.supported.assign(network.num_vertices, false);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const int v = y * (n + 1) + x;
      if (x < n) edges.emplace_back(v, v + 1);
      if (y < n) edges.emplace_back(v, v + n + 1);
      network.supported[v] = x == 0 || y == 0 || x == n || y == n;
    }
  network.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) network.edges.row(static_cast<Eigen::Index>(e)) = edges[e].transpose();
  network.force_densities = Eigen::VectorXd::Constant(network.edges.rows(), q);
  network.loads = Eigen::VectorXd::Constant(network.num_vertices, p * h * h);
  network.heights = Eigen::VectorXd::Zero(network.num_vertices);
  const VerticalEquilibriumResult result = solve(network);
  EXPECT_TRUE(result.success);
  return result.heights((n / 2) * (n + 1) + n / 2);
}

TEST(VerticalEquilibrium, RefinementStudyShowsSecondOrder) {
  const double p = 1.0, q = 1.0, exact = membrane_centre_height(p, q);
  double previous_error = 0;
  for (int n : {8, 16, 32, 64}) {
    const double error = std::abs(grid_centre_height(n, p, q) - exact);
    if (previous_error > 0) {
      const double order = std::log2(previous_error / error);
      EXPECT_NEAR(order, 2.0, 0.1) << "n " << n;
    }
    previous_error = error;
  }
}

TEST(VerticalEquilibrium, ReportsAPartWithNoSupport) {
  std::mt19937 random(14);
  Network network = random_network(30, 30, 1.0, random);
  // Append a triangle of three unsupported vertices joined to nothing else.
  const int base = network.num_vertices;
  network.num_vertices += 3;
  network.supported.resize(network.num_vertices, false);
  network.loads.conservativeResize(network.num_vertices);
  network.heights.conservativeResize(network.num_vertices);
  network.loads.tail(3).setOnes();
  network.heights.tail(3).setZero();
  const Eigen::Index old_rows = network.edges.rows();
  network.edges.conservativeResize(old_rows + 3, 2);
  network.edges.row(old_rows) << base, base + 1;
  network.edges.row(old_rows + 1) << base + 1, base + 2;
  network.edges.row(old_rows + 2) << base, base + 2;
  network.force_densities.conservativeResize(old_rows + 3);
  network.force_densities.tail(3).setOnes();
  const VerticalEquilibriumResult result = solve(network);
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.message.find("vertex " + std::to_string(base)), std::string::npos) << result.message;

  // A zero force density cuts the network just as a missing edge does.
  Network cut = random_network(10, 0, 1.0, random);
  cut.supported.assign(10, false);
  cut.supported[0] = true;
  cut.force_densities.setOnes();
  cut.force_densities(4) = 0;
  EXPECT_FALSE(solve(cut).success);
  EXPECT_GE(first_unsupported_floating_vertex(10, cut.edges, cut.force_densities, cut.supported), 0);
}

// A random network, a solver analysed for it, and random factors in [0.5, 2].
struct AnalysedNetwork {
  std::mt19937 random;
  Network network;
  VerticalEquilibriumSolver solver;
  std::uniform_real_distribution<double> factor{0.5, 2.0};
  explicit AnalysedNetwork(unsigned seed) : random(seed), network(random_network(400, 800, 2.0, random)) {
    solver.analyze(network.num_vertices, network.edges, network.supported);
  }
  Network with_scaled_densities() {
    Network changed = network;
    for (Eigen::Index e = 0; e < changed.force_densities.size(); ++e) changed.force_densities(e) *= factor(random);
    return changed;
  }
  // The solver's answer for `changed` (same graph) equals a fresh solver's.
  void expect_matches_a_fresh_solver(const Network& changed) {
    const VerticalEquilibriumResult reused = solver.solve(changed.force_densities, changed.loads, changed.heights);
    const VerticalEquilibriumResult fresh = solve(changed);
    ASSERT_TRUE(reused.success && fresh.success);
    EXPECT_LE((reused.heights - fresh.heights).norm(), 1e-12 * fresh.heights.norm());
    EXPECT_LE(reused.max_relative_residual, 1e-9);
  }
};

TEST(VerticalEquilibrium, RefactorisationMatchesAFreshSolver) {
  AnalysedNetwork analysed(15);
  for (int step = 0; step < 5; ++step) analysed.expect_matches_a_fresh_solver(analysed.with_scaled_densities());
}

// A solve with the force densities of the last factorisation reuses it (only
// the loads and support heights change); other densities, or a new analyze(),
// factorise again. Every answer matches a fresh solver's.
TEST(VerticalEquilibrium, KeptFactorisationMatchesAFreshSolver) {
  AnalysedNetwork analysed(16);
  const Network other = analysed.with_scaled_densities();
  for (int step = 0; step < 6; ++step) {
    Network changed = step % 3 == 2 ? other : analysed.network;
    for (Eigen::Index v = 0; v < changed.loads.size(); ++v) changed.loads(v) *= analysed.factor(analysed.random);
    for (Eigen::Index v = 0; v < changed.heights.size(); ++v) changed.heights(v) += analysed.factor(analysed.random);
    analysed.expect_matches_a_fresh_solver(changed);
  }
  Network resupported = analysed.network;
  for (int v = 0; v < 10; ++v) resupported.supported[v] = !resupported.supported[v];
  analysed.solver.analyze(resupported.num_vertices, resupported.edges, resupported.supported);
  analysed.expect_matches_a_fresh_solver(resupported);
}

// With the plan given and the threshold lowered, a solve runs CG
// (core/two_level_cg.h): the heights of the factorisation to 1e-12 relative,
// on a grid with force densities over two decades; a second solve with the
// same densities factorises, and CG that stops short falls back to it.
TEST(VerticalEquilibrium, ConjugateGradientsMatchTheFactorisation) {
  const int k = 80;
  Network network;
  network.num_vertices = (k + 1) * (k + 1);
  Eigen::MatrixX2d plan(network.num_vertices, 2);
  std::vector<Eigen::Vector2i> edges;
  network.supported.assign(network.num_vertices, false);
  network.heights = Eigen::VectorXd::Zero(network.num_vertices);
  for (int y = 0; y <= k; ++y)
    for (int x = 0; x <= k; ++x) {
      const int v = y * (k + 1) + x;
      plan.row(v) << x, y;
      if (x < k) edges.emplace_back(v, v + 1);
      if (y < k) edges.emplace_back(v, v + k + 1);
      network.supported[v] = x == 0 || y == 0 || x == k || y == k;
      if (network.supported[v]) network.heights(v) = 0.01 * x;
    }
  network.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) network.edges.row(static_cast<Eigen::Index>(e)) = edges[e].transpose();
  std::mt19937 random(21);
  std::uniform_real_distribution<double> exponent(-1, 1), unit(0, 1);
  network.force_densities.resize(network.edges.rows());
  for (Eigen::Index e = 0; e < network.force_densities.size(); ++e) network.force_densities(e) = std::pow(10.0, exponent(random));
  network.loads.resize(network.num_vertices);
  for (int v = 0; v < network.num_vertices; ++v) network.loads(v) = 0.1 + unit(random);

  const VerticalEquilibriumResult factorised = solve(network);
  ASSERT_TRUE(factorised.success);
  EXPECT_EQ(factorised.cg_iterations, 0);
  const double scale = factorised.heights.cwiseAbs().maxCoeff();
  VerticalEquilibriumSolverOptions options;
  options.iterative_from_unknowns = 100;
  // A solver analysed with `given_plan` and its first solve.
  auto first_solve = [&](VerticalEquilibriumSolver& solver, const Eigen::MatrixX2d* given_plan) {
    solver.analyze(network.num_vertices, network.edges, network.supported, given_plan);
    return solver.solve(network.force_densities, network.loads, network.heights);
  };
  VerticalEquilibriumSolver solver(options);
  const VerticalEquilibriumResult iterated = first_solve(solver, &plan);
  ASSERT_TRUE(iterated.success);
  EXPECT_GT(iterated.cg_iterations, 0);
  EXPECT_LE((iterated.heights - factorised.heights).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_LE(iterated.max_relative_residual, 1e-9);
  // The same densities again (a self-weight loop): factorised, then kept.
  const VerticalEquilibriumResult again = solver.solve(network.force_densities, 2.0 * network.loads, network.heights);
  EXPECT_EQ(again.cg_iterations, 0);
  const VerticalEquilibriumResult doubled = solve_vertical_equilibrium(
      network.edges, network.supported, network.force_densities, 2.0 * network.loads, network.heights);
  EXPECT_LE((again.heights - doubled.heights).cwiseAbs().maxCoeff(), 1e-12 * doubled.heights.cwiseAbs().maxCoeff());
  // Without the plan, or below the threshold, nothing changes.
  VerticalEquilibriumSolver no_plan(options);
  EXPECT_EQ(first_solve(no_plan, nullptr).cg_iterations, 0);
  // CG allowed one iteration stops short: the factorisation answers.
  options.max_iterations = 1;
  VerticalEquilibriumSolver short_cg(options);
  const VerticalEquilibriumResult fallen_back = first_solve(short_cg, &plan);
  ASSERT_TRUE(fallen_back.success);
  EXPECT_EQ(fallen_back.cg_iterations, 0);
  EXPECT_LE((fallen_back.heights - factorised.heights).cwiseAbs().maxCoeff(), 1e-12 * scale);
}

// A polar network (a dome's plan: meridians meeting at the crown, hoops
// closer near the rim) with loads of the cells' areas, more than a decade apart:
// CG with its refinement steps is kept, every vertex within 1e-10 of its
// load, the heights those of the factorisation.
TEST(VerticalEquilibrium, ConjugateGradientsMeetSmallLoadsOnAPolarNetwork) {
  const int hoops = 30, meridians = 96;
  Network network;
  network.num_vertices = 1 + hoops * meridians;
  Eigen::MatrixX2d plan(network.num_vertices, 2);
  plan.row(0) << 0, 0;
  std::vector<Eigen::Vector2i> edges;
  network.supported.assign(network.num_vertices, false);
  network.heights = Eigen::VectorXd::Zero(network.num_vertices);
  network.loads = Eigen::VectorXd::Zero(network.num_vertices);
  const double pi = std::acos(-1.0);
  auto radius = [&](int h) { return std::sin(0.5 * pi * h / hoops); };
  for (int h = 1; h <= hoops; ++h)
    for (int m = 0; m < meridians; ++m) {
      const int v = 1 + (h - 1) * meridians + m;
      const double angle = 2 * pi * m / meridians;
      plan.row(v) << radius(h) * std::cos(angle), radius(h) * std::sin(angle);
      edges.emplace_back(h == 1 ? 0 : v - meridians, v);
      edges.emplace_back(v, 1 + (h - 1) * meridians + (m + 1) % meridians);
      network.supported[v] = h == hoops;
      const double outer = h < hoops ? 0.5 * (radius(h) + radius(h + 1)) : radius(h);
      const double inner = 0.5 * (radius(h - 1) + radius(h));
      network.loads(v) = pi * (outer * outer - inner * inner) / meridians;
    }
  network.loads(0) = pi * 0.25 * radius(1) * radius(1);
  network.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) network.edges.row(static_cast<Eigen::Index>(e)) = edges[e].transpose();
  network.force_densities = Eigen::VectorXd::Ones(network.edges.rows());
  const double smallest = network.loads.head(network.num_vertices - meridians).minCoeff();
  ASSERT_LT(smallest, 0.1 * network.loads.maxCoeff());

  const VerticalEquilibriumResult factorised = solve(network);
  ASSERT_TRUE(factorised.success);
  VerticalEquilibriumSolverOptions options;
  options.iterative_from_unknowns = 100;
  VerticalEquilibriumSolver solver(options);
  solver.analyze(network.num_vertices, network.edges, network.supported, &plan);
  const VerticalEquilibriumResult iterated = solver.solve(network.force_densities, network.loads, network.heights);
  ASSERT_TRUE(iterated.success);
  EXPECT_GT(iterated.cg_iterations, 0);
  EXPECT_LE(iterated.max_relative_residual, 1e-10);
  const Eigen::VectorXd independent = vertical_equilibrium_residuals(network.edges, network.force_densities,
                                                                     network.loads, iterated.heights, network.supported);
  EXPECT_EQ(max_relative_residual(independent, network.loads, network.supported), iterated.max_relative_residual);
  EXPECT_LE((iterated.heights - factorised.heights).cwiseAbs().maxCoeff(), 1e-12 * factorised.heights.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace voussoir
