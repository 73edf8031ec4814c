// Weights from a self-supporting mesh (Liu et al. 2013 Sec. 3.4, the QP):
// the Ceres augmented-Lagrangian fit leaves no negative Hodge star, its
// objective is within 1% of an exact QP optimum (a dense primal active-set
// solver here, on problems with active constraints), and weights -> mesh ->
// fit -> mesh reproduces the mesh to 1e-8 of its bounding-box diagonal.

#include "core/power/weights_from_mesh.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <random>

#include "core/input_error.h"
#include "tests/support/plan_lattice.h"
#include "tests/support/regular_weights.h"
#include "core/power/hodge_star.h"
#include "core/power/mesh_from_weights.h"
#include "core/scene_io.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/param_name.h"
#include "tests/support/random_point.h"

namespace voussoir {
namespace {

using test_support::Domain;
using test_support::lattice;
using test_support::PlanMesh;
using test_support::regular_weights;

// Three corners of a big triangle and jittered lattice points inside it,
// Delaunay-triangulated (point insertion, then Lawson flips): a convex mesh
// with exactly three boundary vertices, so that with the corners supported
// the QP has as many equations as free weights (a positive definite
// Hessian, for the exact active-set solver). x_first: the order of each
// point's two offset draws (random_point draws y first, as GCC did; clang
// drew x first, which made other problems).
PlanMesh triangle_with_interior_points(int n, double scale, double jitter, std::mt19937& random,
                                       bool x_first = false) {
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  std::vector<Eigen::Vector2d> points = {Eigen::Vector2d(0, 0), Eigen::Vector2d(n, 0),
                                         Eigen::Vector2d(0.5 * n, std::sqrt(3.0) / 2 * n)};
  for (int j = 1; j < n; ++j)
    for (int i = 1; i + j < n; ++i) {
      const Eigen::Vector2d drawn = test_support::random_point(offset, random);  // (second draw, first draw)
      points.push_back(Eigen::Vector2d(i + 0.5 * j, std::sqrt(3.0) / 2 * j) + (x_first ? drawn.reverse().eval() : drawn));
    }
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  std::vector<Eigen::Vector3i> triangles = {Eigen::Vector3i(0, 1, 2)};
  for (int p = 3; p < static_cast<int>(points.size()); ++p)
    for (size_t t = 0; t < triangles.size(); ++t) {
      const Eigen::Vector3i tri = triangles[t];
      bool inside = true;
      for (int c = 0; c < 3; ++c)
        inside &= cross(points[tri((c + 1) % 3)] - points[tri(c)], points[p] - points[tri(c)]) > 0;
      if (!inside) continue;
      triangles[t] = Eigen::Vector3i(tri(0), tri(1), p);
      triangles.emplace_back(tri(1), tri(2), p);
      triangles.emplace_back(tri(2), tri(0), p);
      break;
    }
  PlanMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(points.size()), 2);
  for (size_t k = 0; k < points.size(); ++k) mesh.V.row(static_cast<Eigen::Index>(k)) = scale * points[k].transpose();
  auto to_matrix = [&] {
    Eigen::MatrixX3i F(static_cast<Eigen::Index>(triangles.size()), 3);
    for (size_t k = 0; k < triangles.size(); ++k) F.row(static_cast<Eigen::Index>(k)) = triangles[k].transpose();
    return F;
  };
  for (int pass = 0; pass < 1000; ++pass) {
    mesh.F = to_matrix();
    const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
    const Eigen::VectorXd star = hodge_star_cotan(mesh.V, mesh.F, Eigen::VectorXd::Zero(mesh.V.rows()), topology);
    int worst = -1;
    for (Eigen::Index e = 0; e < star.size(); ++e)
      if (!topology.is_boundary(e) && star(e) < -1e-12 && (worst < 0 || star(e) < star(worst))) worst = static_cast<int>(e);
    if (worst < 0) break;
    // Flip: quad i, l, j, k (CCW) gets the diagonal k-l.
    const int i = topology.edges(worst, 0), j = topology.edges(worst, 1);
    const int k = topology.edge_opposite(worst, 0), l = topology.edge_opposite(worst, 1);
    triangles[topology.edge_triangles(worst, 0)] = Eigen::Vector3i(i, l, k);
    triangles[topology.edge_triangles(worst, 1)] = Eigen::Vector3i(l, j, k);
  }
  mesh.F = to_matrix();
  mesh.on_boundary.assign(mesh.V.rows(), false);
  mesh.on_boundary[0] = mesh.on_boundary[1] = mesh.on_boundary[2] = true;
  mesh.corners = {0, 1, 2};
  return mesh;
}

// The self-supporting mesh of weighted points on a fixed regular
// triangulation: Hodge stars as force densities (boundary edges join
// supports and carry none), heights from vertical equilibrium.
struct SupportedMesh {
  Eigen::MatrixX3d vertices;
  std::vector<bool> supported;
  Eigen::VectorXd loads;
};

Eigen::VectorXd heights_from_weights(const PlanMesh& mesh, const Eigen::VectorXd& weights,
                                     const std::vector<bool>& supported, const Eigen::VectorXd& loads,
                                     const Eigen::VectorXd& support_heights) {
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
  Eigen::VectorXd star = hodge_star_cotan(mesh.V, mesh.F, weights, topology);
  for (Eigen::Index e = 0; e < star.size(); ++e)
    if (topology.is_boundary(e)) star(e) = 0;
  const VerticalEquilibriumResult equilibrium =
      solve_vertical_equilibrium(topology.edges, supported, star, loads, support_heights);
  EXPECT_TRUE(equilibrium.success) << equilibrium.message;
  return equilibrium.heights;
}

SupportedMesh mesh_from_true_weights(const PlanMesh& mesh, const Eigen::VectorXd& weights, double load_scale,
                                     double scale, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1);
  SupportedMesh result;
  result.supported = mesh.on_boundary;
  result.loads.resize(mesh.V.rows());
  Eigen::VectorXd support_heights = Eigen::VectorXd::Zero(mesh.V.rows());
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    result.loads(v) = load_scale * (0.5 + unit(random));
    if (result.supported[v]) support_heights(v) = 0.2 * scale * unit(random);
  }
  result.vertices.resize(mesh.V.rows(), 3);
  result.vertices.leftCols<2>() = mesh.V;
  result.vertices.col(2) = heights_from_weights(mesh, weights, result.supported, result.loads, support_heights);
  return result;
}

double bounding_box_diagonal(const Eigen::MatrixX3d& vertices) {
  return (vertices.colwise().maxCoeff() - vertices.colwise().minCoeff()).norm();
}

// Exact solution of min |A x + c|^2 s.t. C x + d >= 0 (A square and
// nonsingular, so the Hessian is positive definite) by the primal
// active-set method (Nocedal & Wright Alg. 16.3) from a feasible x.
struct ExactQp {
  Eigen::VectorXd x;
  double objective = 0;
  int active = 0;
  bool converged = false;
};

ExactQp solve_qp_active_set(const Eigen::MatrixXd& A, const Eigen::VectorXd& c, const Eigen::MatrixXd& C,
                            const Eigen::VectorXd& d, Eigen::VectorXd x) {
  const Eigen::MatrixXd H = A.transpose() * A;
  std::vector<int> working;
  ExactQp qp;
  for (int iteration = 0; iteration < 5000; ++iteration) {
    const Eigen::VectorXd gradient = H * x + A.transpose() * c;
    const int n = static_cast<int>(x.size()), m = static_cast<int>(working.size());
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
    kkt.topLeftCorner(n, n) = H;
    for (int k = 0; k < m; ++k) {
      kkt.block(0, n + k, n, 1) = -C.row(working[k]).transpose();
      kkt.block(n + k, 0, 1, n) = C.row(working[k]);
    }
    rhs.head(n) = -gradient;
    const Eigen::VectorXd solution = kkt.fullPivLu().solve(rhs);
    const Eigen::VectorXd p = solution.head(n);
    if (p.norm() <= 1e-13 * (1 + x.norm())) {
      int most_negative = -1;
      double lowest = -1e-12 * (1 + gradient.norm());
      for (int k = 0; k < m; ++k)
        if (solution(n + k) < lowest) lowest = solution(n + k), most_negative = k;
      if (most_negative < 0) {
        qp.converged = true;
        break;
      }
      working.erase(working.begin() + most_negative);
      continue;
    }
    double step = 1;
    int blocking = -1;
    for (Eigen::Index i = 0; i < C.rows(); ++i) {
      if (std::find(working.begin(), working.end(), static_cast<int>(i)) != working.end()) continue;
      const double slope = C.row(i).dot(p);
      if (slope >= 0) continue;
      const double limit = -(C.row(i).dot(x) + d(i)) / slope;
      if (limit < step) step = limit, blocking = static_cast<int>(i);
    }
    x += step * p;
    if (blocking >= 0) working.push_back(blocking);
  }
  qp.x = x;
  qp.objective = (A * x + c).squaredNorm();
  qp.active = static_cast<int>(working.size());
  return qp;
}

TEST(WeightsFromMesh, RoundTripReproducesTheMesh) {
  std::mt19937 random(21);
  int trial = 0;
  for (double scale : {1e-3, 1.0, 1e3})
    for (double load_scale : {1e-2, 1e4})
      for (Domain domain : {Domain::Hexagon, Domain::Triangle}) {
        ++trial;
        const PlanMesh mesh = lattice(domain, domain == Domain::Hexagon ? 4 : 7, scale, 0.2, random);
        const int num_vertices = static_cast<int>(mesh.V.rows());
        const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, num_vertices);
        const Eigen::VectorXd truth = regular_weights(mesh, topology, scale, 0.08, random);
        const SupportedMesh supported_mesh = mesh_from_true_weights(mesh, truth, load_scale, scale, random);

        WeightsFromMeshOptions options;
        options.verbose = getenv("VERBOSE") != nullptr;
        const WeightsFromMeshResult fit = weights_from_mesh(supported_mesh.vertices, mesh.F, supported_mesh.supported,
                                                            supported_mesh.loads, options);
        SCOPED_TRACE("trial " + std::to_string(trial) + ": " + fit.message);
        ASSERT_TRUE(fit.success);
        EXPECT_GE(fit.min_hodge_star, 0.0);
        EXPECT_EQ(fit.constraint_violation, 0.0);
        EXPECT_LT(fit.relative_objective, 1e-20);
        // The fitted weights' mesh on the same triangulation is the input mesh.
        const Eigen::VectorXd heights = heights_from_weights(mesh, fit.weights, supported_mesh.supported,
                                                             supported_mesh.loads, supported_mesh.vertices.col(2));
        const double diagonal = bounding_box_diagonal(supported_mesh.vertices);
        const double difference = (heights - supported_mesh.vertices.col(2)).lpNorm<Eigen::Infinity>();
        EXPECT_LT(difference, 1e-8 * diagonal);
        if (trial <= 2)
          std::cout << "  round trip " << trial << ": " << num_vertices << " vertices, max height difference / "
                    << "diagonal " << difference / diagonal << ", relative objective " << fit.relative_objective
                    << ", min star " << fit.min_hodge_star << ", " << fit.outer_iterations << " updates, "
                    << fit.inner_iterations << " Ceres iterations, " << fit.seconds << " s\n";
      }
}

// Loads that no regular weights balance: constraints become active; the fit
// must match the exact QP optimum within 1% and keep every star >= 0.
// `trials` random problems from `seed`; returns how many had active
// constraints at the optimum.
int expect_fits_match_exact_qp(unsigned seed, bool x_first, int trials) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> factor(-0.5, 2.5);
  int problems_with_active_constraints = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const double scale = trial % 2 ? 1.0 : 50.0;
    const PlanMesh mesh = triangle_with_interior_points(5 + trial % 3, scale, 0.2, random, x_first);
    const int num_vertices = static_cast<int>(mesh.V.rows());
    const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, num_vertices);
    Eigen::VectorXd truth = regular_weights(mesh, topology, scale, 0.01, random, 1e-6);
    SupportedMesh problem = mesh_from_true_weights(mesh, truth, 1.0, scale, random);
    for (Eigen::Index v = 0; v < problem.loads.size(); ++v) problem.loads(v) *= factor(random);

    // The exact QP over the weights of all but the three corners (the
    // gauge: star is unchanged by adding an affine function to the weights).
    const Eigen::Vector3i corners(mesh.corners[0], mesh.corners[1], mesh.corners[2]);
    Eigen::Matrix3d corner_system;
    for (int k = 0; k < 3; ++k) corner_system.row(k) << 1, mesh.V(corners(k), 0), mesh.V(corners(k), 1);
    const Eigen::Vector3d affine = corner_system.fullPivLu().solve(Eigen::Vector3d(truth(corners(0)), truth(corners(1)), truth(corners(2))));
    for (int v = 0; v < num_vertices; ++v) truth(v) -= affine(0) + affine(1) * mesh.V(v, 0) + affine(2) * mesh.V(v, 1);
    std::vector<int> free_vertices, unsupported;
    for (int v = 0; v < num_vertices; ++v) {
      if (v != corners(0) && v != corners(1) && v != corners(2)) free_vertices.push_back(v);
      if (!problem.supported[v]) unsupported.push_back(v);
    }
    const Eigen::VectorXd star0 = hodge_star_cotan(mesh.V, mesh.F, Eigen::VectorXd::Zero(num_vertices), topology);
    const Eigen::MatrixXd J(hodge_star_weight_jacobian(mesh.V, mesh.F, topology));
    Eigen::MatrixXd J_free(J.rows(), free_vertices.size());
    Eigen::VectorXd x0(free_vertices.size());
    for (size_t k = 0; k < free_vertices.size(); ++k) {
      J_free.col(k) = J.col(free_vertices[k]);
      x0(k) = truth(free_vertices[k]);
    }
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(unsupported.size(), J.rows());  // residual = G star - F
    for (size_t r = 0; r < unsupported.size(); ++r)
      for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
        const int i = topology.edges(e, 0), j = topology.edges(e, 1), v = unsupported[r];
        if (i == v) G(r, e) = problem.vertices(v, 2) - problem.vertices(j, 2);
        if (j == v) G(r, e) = problem.vertices(v, 2) - problem.vertices(i, 2);
      }
    Eigen::VectorXd F_unsupported(unsupported.size());
    for (size_t r = 0; r < unsupported.size(); ++r) F_unsupported(r) = problem.loads(unsupported[r]);
    const Eigen::MatrixXd A = G * J_free;
    const Eigen::VectorXd c = G * star0 - F_unsupported;
    std::vector<int> interior_edges;
    for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
      if (!topology.is_boundary(e)) interior_edges.push_back(static_cast<int>(e));
    Eigen::MatrixXd C(interior_edges.size(), free_vertices.size());
    Eigen::VectorXd d(interior_edges.size());
    for (size_t k = 0; k < interior_edges.size(); ++k) {
      C.row(k) = J_free.row(interior_edges[k]);
      d(k) = star0(interior_edges[k]);
    }
    EXPECT_EQ(A.rows(), A.cols());
    if (A.rows() != A.cols()) continue;
    const ExactQp exact = solve_qp_active_set(A, c, C, d, x0);
    EXPECT_TRUE(exact.converged);
    EXPECT_GE((C * exact.x + d).minCoeff(), -1e-12 * d.cwiseAbs().maxCoeff());
    if (!exact.converged) continue;

    // Start the fit far from the truth: zero weights (often infeasible).
    WeightsFromMeshOptions options;
    options.verbose = getenv("VERBOSE") != nullptr;
    const WeightsFromMeshResult fit =
        weights_from_mesh(problem.vertices, mesh.F, problem.supported, problem.loads, options);
    SCOPED_TRACE("seed " + std::to_string(seed) + (x_first ? " (x first)" : "") + ", trial " + std::to_string(trial) + ": " + fit.message);
    EXPECT_TRUE(fit.success);
    if (!fit.success) continue;
    EXPECT_GE(fit.min_hodge_star, 0.0);
    EXPECT_DOUBLE_EQ(fit.objective,
                     weights_from_mesh_objective(problem.vertices, mesh.F, problem.supported, problem.loads, fit.weights));
    const double load_squares = F_unsupported.squaredNorm();
    EXPECT_LE(fit.objective, 1.01 * exact.objective + 1e-12 * load_squares);
    EXPECT_GE(fit.objective, exact.objective - 1e-9 * load_squares);  // no better than the optimum
    problems_with_active_constraints += exact.active > 0 && exact.objective > 1e-6 * load_squares;
    std::cout << "  QP " << trial << ": " << free_vertices.size() << " weights, " << interior_edges.size()
              << " constraints, exact optimum " << exact.objective << " with " << exact.active
              << " active; fit " << fit.objective << " (ratio - 1: " << fit.objective / exact.objective - 1 << "), "
              << fit.num_active_edges << " active, min star " << fit.min_hodge_star << ", " << fit.outer_iterations
              << " updates, " << fit.seconds << " s\n";
  }
  return problems_with_active_constraints;
}

TEST(WeightsFromMesh, MatchesExactQpWithActiveConstraints) {
  EXPECT_GE(expect_fits_match_exact_qp(22, false, 8), 6);
}

// The same problems with each point's offsets drawn x first (clang's order
// of the former Vector2d(d(r), d(r))): trial 7 stalled the augmented-
// Lagrangian loop (60 updates, max relative residual 0.154).
TEST(WeightsFromMesh, MatchesExactQpWithActiveConstraintsOffsetsXFirst) {
  EXPECT_GE(expect_fits_match_exact_qp(22, true, 8), 6);
}

// A mesh whose stars are exactly 0 on many edges, as a best-fit result's
// (its q >= 0 bounds active): an unjittered square grid with equal weights,
// every diagonal co-circular. The margin lifts those stars, so the residuals
// cannot reach round-off; the fit must still stop, reproduced, with every
// star > 0 and the heights within 1e-7 of their range.
TEST(WeightsFromMesh, ReproducesAMeshWithZeroStars) {
  std::mt19937 random(23);
  const int n = 12;
  const PlanMesh mesh = test_support::square_grid(n, n, 0.0, random);
  const int num_vertices = static_cast<int>(mesh.V.rows());
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, num_vertices);
  const Eigen::VectorXd truth = Eigen::VectorXd::Zero(num_vertices);
  const Eigen::VectorXd true_stars = hodge_star_cotan(mesh.V, mesh.F, truth, topology);
  int zero_stars = 0;
  for (Eigen::Index e = 0; e < true_stars.size(); ++e) zero_stars += !topology.is_boundary(e) && true_stars(e) == 0;
  ASSERT_EQ(zero_stars, n * n)
      << "every diagonal of the " << n << " x " << n << " squares";
  const SupportedMesh problem = mesh_from_true_weights(mesh, truth, 1.0, n, random);
  const double range = problem.vertices.col(2).maxCoeff() - problem.vertices.col(2).minCoeff();
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const bool from_zero : {true, false}) {
    WeightsFromMeshOptions options;
    if (!from_zero) {
      options.initial_weights.resize(num_vertices);
      for (int v = 0; v < num_vertices; ++v) options.initial_weights(v) = 0.05 * unit(random);
    }
    const WeightsFromMeshResult fit =
        weights_from_mesh(problem.vertices, mesh.F, problem.supported, problem.loads, options);
    SCOPED_TRACE(std::string(from_zero ? "from zero: " : "from perturbed weights: ") + fit.message);
    ASSERT_TRUE(fit.success);
    EXPECT_TRUE(fit.reproduced);
    EXPECT_GT(fit.min_hodge_star, 0.0);
    EXPECT_LE(fit.max_relative_equilibrium_residual, options.reproduction_tolerance);
    const Eigen::VectorXd heights =
        heights_from_weights(mesh, fit.weights, problem.supported, problem.loads, problem.vertices.col(2));
    EXPECT_LE((heights - problem.vertices.col(2)).lpNorm<Eigen::Infinity>(), 1e-7 * range);
    std::cout << "  zero stars (" << zero_stars << " diagonals), " << (from_zero ? "from zero" : "perturbed")
              << ": " << fit.outer_iterations << " updates, max relative residual "
              << fit.max_relative_equilibrium_residual << ", height difference / range "
              << (heights - problem.vertices.col(2)).lpNorm<Eigen::Infinity>() / range << "\n";
  }
}

TEST(WeightsFromMesh, StartsFromInfeasibleWeightsAndKeepsTriangulation) {
  std::mt19937 random(23);
  std::normal_distribution<double> noise(0, 1);
  const PlanMesh mesh = lattice(Domain::Hexagon, 5, 2.0, 0.2, random);
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
  const Eigen::VectorXd truth = regular_weights(mesh, topology, 2.0, 0.08, random);
  const SupportedMesh problem = mesh_from_true_weights(mesh, truth, 3.0, 2.0, random);
  WeightsFromMeshOptions options;
  options.verbose = getenv("VERBOSE") != nullptr;
  options.initial_weights.resize(mesh.V.rows());
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) options.initial_weights(v) = 4.0 * noise(random);
  const Eigen::VectorXd initial_star = hodge_star_cotan(mesh.V, mesh.F, options.initial_weights, topology);
  int negative = 0;
  for (Eigen::Index e = 0; e < initial_star.size(); ++e) negative += !topology.is_boundary(e) && initial_star(e) < 0;
  EXPECT_GT(negative, 0);
  const WeightsFromMeshResult fit = weights_from_mesh(problem.vertices, mesh.F, problem.supported, problem.loads, options);
  ASSERT_TRUE(fit.success) << fit.message;
  EXPECT_GE(fit.min_hodge_star, 0.0);
  EXPECT_LT(fit.relative_objective, 1e-20);
}

// weights -> mesh_from_weights (regular triangulation, power diagram,
// heights) -> fit -> mesh_from_weights with the fitted weights: the same
// triangulation (hidden vertices stay hidden) and the same heights.
void expect_round_trip_through_mesh_from_weights(const Scene& weighted, const std::string& name) {
  SCOPED_TRACE(name);
  const MeshFromWeightsResult mesh = mesh_from_weights(weighted);
  ASSERT_TRUE(mesh.success) << mesh.message;
  Eigen::MatrixX3d vertices = weighted.vertices;
  vertices.col(2) = mesh.heights;
  const std::vector<bool> supported = weighted.supported_mask();
  WeightsFromMeshOptions options;
  options.fixed_vertex = mesh.triangles(0, 0);
  const WeightsFromMeshResult fit = weights_from_mesh(vertices, mesh.triangles, supported, mesh.loads, options);
  ASSERT_TRUE(fit.success) << fit.message;
  EXPECT_GE(fit.min_hodge_star, 0.0);
  EXPECT_EQ(fit.excluded_vertices, mesh.hidden_vertices);

  Scene refit = weighted;
  refit.weights = fit.weights;
  const MeshFromWeightsResult again = mesh_from_weights(refit);
  ASSERT_TRUE(again.success) << again.message;
  EXPECT_EQ(again.hidden_vertices, mesh.hidden_vertices);
  EXPECT_TRUE(again.non_regular_edges.empty());
  ASSERT_EQ(again.triangles.rows(), mesh.triangles.rows());
  const double diagonal = bounding_box_diagonal(vertices);
  double difference = 0;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
    if (std::find(mesh.hidden_vertices.begin(), mesh.hidden_vertices.end(), v) == mesh.hidden_vertices.end())
      difference = std::max(difference, std::abs(again.heights(v) - mesh.heights(v)));
  EXPECT_LT(difference, 1e-8 * diagonal);
  std::cout << "  " << name << ": " << vertices.rows() << " vertices, " << mesh.hidden_vertices.size()
            << " hidden, max height difference / diagonal " << difference / diagonal << ", relative objective "
            << fit.relative_objective << ", " << fit.outer_iterations << " updates, " << fit.newton_steps
            << " Ceres solves, " << fit.seconds << " s\n";
}

class WeightsFromMeshOnExample : public testing::TestWithParam<const char*> {};

TEST_P(WeightsFromMeshOnExample, RoundTripThroughMeshFromWeights) {
  expect_round_trip_through_mesh_from_weights(
      read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/examples/power/" + GetParam() + ".json"), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Examples, WeightsFromMeshOnExample,
                         testing::Values("convex_vault", "vault_supported_hole", "vault_hidden_vertices"),
                         test_support::ParamName());

TEST(WeightsFromMesh, RoundTripThroughMeshFromWeightsOnRandomSquares) {
  // Random weighted points in a square, supported on the boundary.
  std::mt19937 random(25);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 3; ++trial) {
    const int n = 8 + 2 * trial;
    Scene scene;
    std::vector<Eigen::Vector3d> points;
    for (int y = 0; y <= n; ++y)
      for (int x = 0; x <= n; ++x) {
        const bool boundary = x == 0 || y == 0 || x == n || y == n;
        const double jitter_x = boundary ? 0 : 0.3 * (unit(random) - 0.5), jitter_y = boundary ? 0 : 0.3 * (unit(random) - 0.5);
        if (boundary) scene.supports.push_back(static_cast<int>(points.size()));
        points.emplace_back((x + jitter_x) / n, (y + jitter_y) / n, 0);
      }
    scene.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
    for (size_t k = 0; k < points.size(); ++k) scene.vertices.row(static_cast<Eigen::Index>(k)) = points[k].transpose();
    scene.weights.resize(scene.vertices.rows());
    scene.loads.resize(scene.vertices.rows());
    for (Eigen::Index v = 0; v < scene.vertices.rows(); ++v) {
      scene.weights(v) = 0.1 * (unit(random) - 0.5) / (n * n);
      scene.loads(v) = 0.5 + unit(random);
    }
    expect_round_trip_through_mesh_from_weights(scene, "random square " + std::to_string(trial));
  }
}

// Unsupported concave boundary segment (Liu Sec. 3.4): the fit carries the
// segment tuples (a_k, b_k, h_k) as variables with the lifted points of the
// segment on its plane as equality constraints. From zero, from perturbed and
// from the true weights: the fitted tuples put every segment vertex on its
// plane, the open edges' stars (dual edge to (a_k, b_k)) equal
// mesh_from_weights' force densities, and mesh_from_weights of the fitted
// weights, with the fitted tuples imposed, gives the same triangles and z.
TEST(WeightsFromMesh, RoundTripWithUnsupportedConcaveSegment) {
  const Scene weighted =
      read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/examples/power/vault_unsupported_concave_segment.json");
  const MeshFromWeightsResult mesh = mesh_from_weights(weighted);
  ASSERT_TRUE(mesh.success) << mesh.message;
  ASSERT_EQ(mesh.segments.size(), 1u);
  Eigen::MatrixX3d vertices = weighted.vertices;
  vertices.col(2) = mesh.heights;
  const double diagonal = bounding_box_diagonal(vertices);
  std::mt19937 random(31);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const double perturbation : {-1.0, 0.0, 1e-6, 1e-4}) {  // -1: from zero weights
    SCOPED_TRACE("perturbation " + std::to_string(perturbation));
    WeightsFromMeshOptions options;
    options.fixed_vertex = mesh.triangles(0, 0);
    if (perturbation >= 0) {
      options.initial_weights = mesh.weights;
      for (Eigen::Index v = 0; v < options.initial_weights.size(); ++v) options.initial_weights(v) += perturbation * unit(random);
    }
    const WeightsFromMeshResult fit =
        weights_from_mesh(vertices, mesh.triangles, weighted.supported_mask(), mesh.loads, options);
    ASSERT_TRUE(fit.success) << fit.message;
    EXPECT_GE(fit.min_hodge_star, 0.0);
    ASSERT_EQ(fit.segments.size(), 1u);
    EXPECT_EQ(fit.segments[0].vertices, mesh.segments[0].vertices);
    EXPECT_LE(fit.max_segment_plane_misfit, 1e-12);
    // Every open segment edge is constrained, and its star is the dual length to (a, b) over |e|.
    const TriangleEdgeTopology topology = triangle_edge_topology(mesh.triangles, static_cast<int>(vertices.rows()));
    int open_edges = 0;
    for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
      if (!topology.is_boundary(e)) continue;
      const int i = topology.edges(e, 0), j = topology.edges(e, 1);
      const auto& segment = fit.segments[0].vertices;
      const auto at_i = std::find(segment.begin(), segment.end(), i), at_j = std::find(segment.begin(), segment.end(), j);
      if (at_i == segment.end() || at_j == segment.end() || std::abs(at_i - at_j) != 1) continue;
      ++open_edges;
      EXPECT_TRUE(fit.constrained[e]);
      EXPECT_GT(fit.hodge_stars(e), 0.0);
    }
    EXPECT_EQ(open_edges, static_cast<int>(fit.segments[0].vertices.size()) - 1);

    Scene refit = weighted;
    refit.weights = fit.weights;
    refit.segments = fit.segments;  // imposed (not fitted): must agree with the weights
    for (BoundarySegment& segment : *refit.segments) segment.fitted = false;
    const MeshFromWeightsResult again = mesh_from_weights(refit);
    ASSERT_TRUE(again.success) << again.message;
    EXPECT_TRUE(again.non_regular_edges.empty());
    ASSERT_EQ(again.triangles.rows(), mesh.triangles.rows());
    EXPECT_EQ(again.triangles, mesh.triangles);
    EXPECT_LT((again.heights - mesh.heights).lpNorm<Eigen::Infinity>(), 1e-8 * diagonal);
    // Open-edge stars equal mesh_from_weights' force densities edge by edge.
    std::map<std::pair<int, int>, double> fitted_star;
    for (Eigen::Index e = 0; e < fit.edges.rows(); ++e) fitted_star[{fit.edges(e, 0), fit.edges(e, 1)}] = fit.hodge_stars(e);
    double star_difference = 0, largest = again.force_densities.cwiseAbs().maxCoeff();
    for (Eigen::Index e = 0; e < again.edges.rows(); ++e) {
      const auto it = fitted_star.find({again.edges(e, 0), again.edges(e, 1)});
      ASSERT_NE(it, fitted_star.end());
      if (topology.is_boundary(e) && again.power_edges(e, 0) < 0) continue;  // between supports: no dual
      star_difference = std::max(star_difference, std::abs(it->second - again.force_densities(e)));
    }
    EXPECT_LT(star_difference, 1e-8 * largest);
    std::cout << "  concave segment, start " << (perturbation < 0 ? std::string("zero") : std::to_string(perturbation))
              << ": height difference / diagonal " << (again.heights - mesh.heights).lpNorm<Eigen::Infinity>() / diagonal
              << ", plane misfit " << fit.max_segment_plane_misfit << ", star difference / max " << star_difference / largest
              << ", relative objective " << fit.relative_objective << ", " << fit.outer_iterations << " updates, "
              << fit.newton_steps << " Ceres solves, " << fit.seconds << " s\n";
  }
}

// The weighted-grid vault of tests/data/make_power_grid_vault.py (n x n grid
// on [-1, 1]^2, supported on its boundary, w = h^2 (0.16 - 0.12 x y), loads
// 2 h^2, every cell split along its (x1, y0)-(x0, y1) diagonal) at 2,025
// vertices (n = 45), fitted from zero weights. Zero weights put the diagonals at
// star = 0 (right triangles), so the fit starts infeasible and ends with
// edges at the margin. Every update is a proximal-point step (a tiny proximal
// weight only halves the objective per update, docs/power-diagrams.md).
// Counters, not time.
TEST(WeightsFromMesh, FromZeroOnLargeGridConvergesInFewUpdates) {
  const int n = 45;
  const double h = 2.0 / (n - 1);
  PlanMesh mesh;
  mesh.V.resize(n * n, 2);
  mesh.on_boundary.assign(n * n, false);
  Eigen::VectorXd truth(n * n), loads(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = j * n + i;
      const double x = -1 + i * h, y = -1 + j * h;
      mesh.V.row(v) << x, y;
      truth(v) = h * h * (0.16 - 0.12 * x * y);
      mesh.on_boundary[v] = i == 0 || j == 0 || i == n - 1 || j == n - 1;
      loads(v) = mesh.on_boundary[v] ? 0.0 : 2.0 * h * h;
    }
  mesh.F.resize(2 * (n - 1) * (n - 1), 3);
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n, f = 2 * (j * (n - 1) + i);
      mesh.F.row(f) << a, b, d;
      mesh.F.row(f + 1) << b, c, d;
    }
  Eigen::MatrixX3d vertices(n * n, 3);
  vertices.leftCols<2>() = mesh.V;
  vertices.col(2) = heights_from_weights(mesh, truth, mesh.on_boundary, loads, Eigen::VectorXd::Zero(n * n));
  WeightsFromMeshOptions options;
  options.verbose = getenv("VERBOSE") != nullptr;
  const WeightsFromMeshResult fit = weights_from_mesh(vertices, mesh.F, mesh.on_boundary, loads, options);
  ASSERT_TRUE(fit.success) << fit.message;
  EXPECT_GE(fit.min_hodge_star, 0.99 * options.star_margin * fit.force_density_scale);
  EXPECT_LT(fit.relative_objective, 1e-20);
  EXPECT_LE(fit.outer_iterations, 8);
  const Eigen::VectorXd heights = heights_from_weights(mesh, fit.weights, mesh.on_boundary, loads, Eigen::VectorXd::Zero(n * n));
  const double diagonal = bounding_box_diagonal(vertices);
  EXPECT_LT((heights - vertices.col(2)).lpNorm<Eigen::Infinity>(), 1e-8 * diagonal);
  std::cout << "  grid " << n * n << " vertices from zero: " << fit.outer_iterations << " updates, " << fit.newton_steps
            << " Newton steps, penalty " << fit.final_penalty
            << ", relative objective " << fit.relative_objective << ", " << fit.seconds << " s\n";
}

TEST(WeightsFromMesh, RejectsUnsupportedBoundaryAndBadInput) {
  std::mt19937 random(24);
  const PlanMesh mesh = lattice(Domain::Hexagon, 2, 1.0, 0.1, random);
  Eigen::MatrixX3d vertices = Eigen::MatrixX3d::Zero(mesh.V.rows(), 3);
  vertices.leftCols<2>() = mesh.V;
  std::vector<bool> supported = mesh.on_boundary;
  const Eigen::VectorXd loads = Eigen::VectorXd::Ones(mesh.V.rows());
  int boundary_vertex = 0;
  while (!mesh.on_boundary[boundary_vertex]) ++boundary_vertex;
  supported[boundary_vertex] = false;
  EXPECT_THROW(weights_from_mesh(vertices, mesh.F, supported, loads), InputError);
  EXPECT_THROW(weights_from_mesh(vertices, mesh.F, mesh.on_boundary, Eigen::VectorXd::Ones(2)), InputError);
  std::vector<bool> all(mesh.V.rows(), true);
  EXPECT_THROW(weights_from_mesh(vertices, mesh.F, all, loads), InputError);
  Eigen::MatrixX3i clockwise = mesh.F;
  clockwise.col(1).swap(clockwise.col(2));
  EXPECT_THROW(weights_from_mesh(vertices, clockwise, mesh.on_boundary, loads), InputError);
}

}  // namespace
}  // namespace voussoir
