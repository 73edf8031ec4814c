// CIMC smoothing (Liu et al. 2013 Sec. 4.2, Eq. 6-8): the area Jacobian that
// gives Liu Eq. 8's derivative matches finite differences of Eq. 7; the residual
// falls below tolerance on random meshes and scales (full Newton; Liu Eq. 8 as a
// sequential sweep, in fewer iterations than simultaneously); keep_topology keeps the
// triangulation; boundary weights never move; weight averaging keeps a large
// CIMC residual.

#include "core/processing/cimc_smoothing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "core/power/hodge_star.h"
#include "core/processing/plan_grid_triangulation.h"
#include "core/processing/power_mesh.h"
#include "core/processing/weighted_edge_flips.h"

namespace voussoir {
namespace {

struct Case {
  PlanTriangulation mesh;
  Eigen::VectorXd w, loads, heights;
  std::vector<bool> supported;
};

// Fig. 5-like: n x n grid with cells of area `cell_area`, random weights, supported
// boundary, loads F_i = cell_area / 2 (so H = 1 is attainable), regular triangulation.
Case make_case(int n, double cell_area, unsigned seed, double weight_amplitude = 0.2) {
  Case c;
  const double side = n * std::sqrt(cell_area);
  c.mesh = plan_grid_triangulation(n, -side / 2, -side / 2, side / 2, side / 2, 0.25, seed);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  c.w.resize(c.mesh.V.rows());
  for (Eigen::Index i = 0; i < c.w.size(); ++i) c.w(i) = weight_amplitude * cell_area * unit(random);
  c.supported = plan_grid_boundary(n);
  for (Eigen::Index i = 0; i < c.w.size(); ++i)
    if (c.supported[i]) c.w(i) = 0;
  EXPECT_TRUE(flip_to_locally_regular(c.mesh.V, c.w, c.mesh.F).success);
  c.loads = Eigen::VectorXd::Constant(c.w.size(), 0.5 * cell_area);
  c.heights = Eigen::VectorXd::Zero(c.w.size());
  return c;
}

TEST(CimcSmoothing, AreaJacobianMatchesFiniteDifferences) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    for (double cell_area : {1e-4, 0.06, 100.0}) {
      const Case c = make_case(5, cell_area, seed);
      const Eigen::MatrixXd jacobian = power_cell_area_jacobian_dense(c.mesh.V, c.mesh.F, c.w);
      PowerMesh mesh{c.mesh.V, c.w, c.mesh.F, {}, {}, {}};
      update_power_mesh(mesh);
      const double step = 1e-6 * cell_area;
      for (Eigen::Index m = 0; m < c.w.size(); m += 3) {
        PowerMesh plus = mesh, minus = mesh;
        plus.w(m) += step;
        minus.w(m) -= step;
        update_power_mesh_weights(plus);
        update_power_mesh_weights(minus);
        const Eigen::VectorXd derivative = 4 * (plus.power_cell_areas - minus.power_cell_areas) / (2 * step);
        // Liu Eq. 7 is quadratic in w: the central difference is exact up to round-off.
        EXPECT_LT((derivative - jacobian.col(m)).cwiseAbs().maxCoeff(), 1e-6 * (1 + jacobian.col(m).cwiseAbs().maxCoeff()));
      }
    }
  }
}

TEST(CimcSmoothing, Eq8DenominatorIsTheDiagonal) {
  // Liu Eq. 8's denominator: sum_j (star1 + star0)_ij + sum_j d star1_ij / d w_i (w_i - w_j).
  const Case c = make_case(6, 0.06, 11);
  PowerMesh mesh{c.mesh.V, c.w, c.mesh.F, {}, {}, {}};
  update_power_mesh(mesh);
  const Eigen::VectorXd star0 = hodge_star_cotan(mesh.V, mesh.F, Eigen::VectorXd::Zero(c.w.size()), mesh.topology);
  const Eigen::SparseMatrix<double> J = hodge_star_weight_jacobian(mesh.V, mesh.F, mesh.topology);
  Eigen::VectorXd denominator = Eigen::VectorXd::Zero(c.w.size());
  for (Eigen::Index e = 0; e < star0.size(); ++e) {
    const int i = mesh.topology.edges(e, 0), j = mesh.topology.edges(e, 1);
    denominator(i) += mesh.hodge_star(e) + star0(e) + J.coeff(e, i) * (c.w(i) - c.w(j));
    denominator(j) += mesh.hodge_star(e) + star0(e) + J.coeff(e, j) * (c.w(j) - c.w(i));
  }
  const Eigen::MatrixXd jacobian = power_cell_area_jacobian_dense(mesh.V, mesh.F, c.w);
  const std::vector<bool> boundary = boundary_vertex_mask(mesh.topology, static_cast<int>(c.w.size()));
  for (Eigen::Index i = 0; i < c.w.size(); ++i)
    if (!boundary[i]) { EXPECT_NEAR(denominator(i), jacobian(i, i), 1e-9 * std::abs(jacobian(i, i))); }
}

TEST(CimcSmoothing, FullNewtonConvergesAndKeepsBoundaryWeights) {
  for (unsigned seed = 0; seed < 6; ++seed) {
    for (double cell_area : {1e-3, 0.06, 50.0}) {
      const Case c = make_case(12, cell_area, seed);
      CimcSmoothingOptions options;
      options.mean_curvature = 1;
      const CimcSmoothingResult result = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
      EXPECT_TRUE(result.success) << result.message << " seed " << seed;
      EXPECT_LT(result.final_relative_residual, 1e-6);
      EXPECT_LE(result.iterations, 35);
      EXPECT_LT(result.history.back().max_relative_residual, result.history.front().max_relative_residual);
      for (Eigen::Index i = 0; i < c.w.size(); ++i)
        if (c.supported[i]) { EXPECT_EQ(result.weights(i), c.w(i)); }
      // The result is a regular triangulation and in vertical equilibrium.
      const TriangleEdgeTopology topology = triangle_edge_topology(result.triangles, static_cast<int>(c.w.size()));
      for (Eigen::Index e = 0; e < result.force_densities.size(); ++e)
        if (!topology.is_boundary(e)) { EXPECT_GE(result.force_densities(e), -1e-9); }
      const Eigen::VectorXd residual =
          vertical_equilibrium_residuals(result.edges, result.force_densities, c.loads, result.heights, c.supported);
      EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8 * c.loads.maxCoeff());
    }
  }
}

TEST(CimcSmoothing, Eq8DiagonalReducesResidual) {
  const Case c = make_case(8, 0.06, 4);
  CimcSmoothingOptions options;
  options.mean_curvature = 1;
  options.update = NewtonUpdate::Eq8Diagonal;
  options.max_iterations = 200;
  const CimcSmoothingResult result = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
  EXPECT_LT(result.final_relative_residual, 0.1 * result.history.front().max_relative_residual);
}

// Liu Eq. 8 applied vertex by vertex (Gauss-Seidel, each update sees the neighbours' new
// weights): on random cases at three scales the residual falls and reaches the tolerance,
// boundary and supported weights never move, and it needs fewer iterations than Liu Eq. 8
// applied to all vertices at once (its linearisation's spectral radius is about the
// square of the simultaneous one's). It is still a point iteration: on Fig. 5's setting
// it needs ~150 sweeps, not 35 (bench_processing fig5, docs/processing.md).
TEST(CimcSmoothing, Eq8SequentialReachesToleranceFasterThanSimultaneous) {
  for (unsigned seed = 0; seed < 4; ++seed) {
    for (double cell_area : {1e-4, 0.06, 100.0}) {
      const Case c = make_case(8, cell_area, seed);
      CimcSmoothingOptions options;
      options.mean_curvature = 1;
      options.max_iterations = 600;
      options.update = NewtonUpdate::Eq8Sequential;
      const CimcSmoothingResult sequential = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
      options.update = NewtonUpdate::Eq8Diagonal;
      const CimcSmoothingResult simultaneous = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
      SCOPED_TRACE("seed " + std::to_string(seed) + " cell area " + std::to_string(cell_area));
      ASSERT_TRUE(sequential.success) << sequential.message;
      EXPECT_LT(sequential.final_relative_residual, options.tolerance);
      EXPECT_LT(sequential.history[1].max_relative_residual, sequential.history[0].max_relative_residual);
      // Linear convergence at the end: every one of the last 10 sweeps lowers the residual.
      for (size_t k = sequential.history.size() - 10; k < sequential.history.size(); ++k)
        EXPECT_LT(sequential.history[k].max_relative_residual, sequential.history[k - 1].max_relative_residual);
      const std::vector<bool> boundary = boundary_vertex_mask(
          triangle_edge_topology(c.mesh.F, static_cast<int>(c.w.size())), static_cast<int>(c.w.size()));
      for (Eigen::Index i = 0; i < c.w.size(); ++i)
        if (boundary[i] || c.supported[i]) { EXPECT_EQ(sequential.weights(i), c.w(i)); }
      if (simultaneous.success) { EXPECT_LT(sequential.iterations, simultaneous.iterations); }
    }
  }
}

// The stop reason is the one channel callers read: converged (and heights solved),
// the iteration limit, or nothing to smooth (every vertex supported), each with
// success exactly when it converged.
TEST(CimcSmoothing, StopSaysWhyTheIterationsEnded) {
  const Case c = make_case(6, 0.06, 3);
  CimcSmoothingOptions options;
  options.mean_curvature = 1;
  const CimcSmoothingResult converged = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
  EXPECT_EQ(converged.stop, SmoothingStop::Converged) << converged.message;
  EXPECT_TRUE(converged.heights_solved);
  EXPECT_TRUE(converged.success);
  EXPECT_TRUE(converged.message.empty()) << converged.message;

  options.max_iterations = 1;
  const CimcSmoothingResult limited = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
  EXPECT_EQ(limited.stop, SmoothingStop::IterationLimit);
  EXPECT_EQ(limited.iterations, 1);
  EXPECT_TRUE(limited.heights_solved);
  EXPECT_FALSE(limited.success);

  const std::vector<bool> all_supported(c.supported.size(), true);
  const CimcSmoothingResult nothing = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, all_supported, c.loads, c.heights, options);
  EXPECT_EQ(nothing.stop, SmoothingStop::NothingToSmooth);
  EXPECT_EQ(nothing.iterations, 0);
  EXPECT_FALSE(nothing.success);
  EXPECT_EQ(nothing.weights, c.w);
}

TEST(CimcSmoothing, KeepTopologyKeepsTriangles) {
  const Case c = make_case(10, 0.06, 7);
  CimcSmoothingOptions options;
  options.keep_topology = true;
  options.max_iterations = 10;
  const CimcSmoothingResult result = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
  EXPECT_EQ(result.total_flips, 0);
  EXPECT_EQ(result.triangles, c.mesh.F);
  EXPECT_LT(result.history.back().max_relative_residual, result.history.front().max_relative_residual);
}

TEST(CimcSmoothing, WeightAveragingDoesNotReachCimc) {
  const Case c = make_case(12, 0.06, 2);
  CimcSmoothingOptions options;
  options.mean_curvature = 1;
  options.max_iterations = 100;
  const CimcSmoothingResult result =
      weight_averaging_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
  EXPECT_GT(result.final_relative_residual, 1e-2);
}

TEST(CimcSmoothing, HiddenVertexResetKeepsEveryVertex) {
  // Undamped Newton steps on rough weights hide vertices; reset them onto their lifted triangles.
  int resets = 0;
  for (unsigned seed = 0; seed < 6; ++seed) {
    const Case c = make_case(10, 0.06, seed, 0.4);
    CimcSmoothingOptions options;
    options.mean_curvature = 1;
    options.max_halvings = 0;
    options.reset_hidden_vertices = true;
    options.max_iterations = 1;  // one step: the reset itself (convergence afterwards is not guaranteed)
    const CimcSmoothingResult result = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
    for (const SmoothingIteration& it : result.history) resets += it.hidden_reset;
    // Every vertex is in the triangulation, which is locally regular (zero stars allowed).
    std::vector<bool> present(static_cast<size_t>(c.w.size()), false);
    for (Eigen::Index f = 0; f < result.triangles.rows(); ++f)
      for (int k = 0; k < 3; ++k) present[result.triangles(f, k)] = true;
    for (Eigen::Index i = 0; i < c.w.size(); ++i) EXPECT_TRUE(present[i]) << "vertex " << i << " seed " << seed;
    const TriangleEdgeTopology topology = triangle_edge_topology(result.triangles, static_cast<int>(c.w.size()));
    for (Eigen::Index e = 0; e < result.force_densities.size(); ++e)
      if (!topology.is_boundary(e)) { EXPECT_GE(result.force_densities(e), -1e-6 * result.force_densities.cwiseAbs().maxCoeff()); }
  }
  EXPECT_GT(resets, 0) << "the case should exercise the reset";
}

// Sec. 4.2 over many random rough cases: undamped Newton steps hide vertices, the
// reset (onto the lifted triangle, lowered by reset_lift) reinserts them, and CIMC
// still converges with every vertex present and a locally regular triangulation.
TEST(CimcSmoothing, HiddenVertexResetConvergesOnManyRandomCases) {
  int resetting_cases = 0, cases = 0;
  for (unsigned seed = 0; seed < 80; ++seed) {
    const double cell = 0.06;
    const int n = 10;
    const double side = n * std::sqrt(cell);
    Case c;
    c.mesh = plan_grid_triangulation(n, -side / 2, -side / 2, side / 2, side / 2, 0.25, seed);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1, 1);
    c.supported = plan_grid_boundary(n);
    c.w.resize(c.mesh.V.rows());
    for (Eigen::Index i = 0; i < c.w.size(); ++i) c.w(i) = c.supported[i] ? 0.0 : 0.4 * cell * unit(random);
    if (!flip_to_locally_regular(c.mesh.V, c.w, c.mesh.F).success) continue;  // the input hides a vertex
    ++cases;
    c.loads = Eigen::VectorXd::Constant(c.w.size(), 0.5 * cell);
    c.heights = Eigen::VectorXd::Zero(c.w.size());
    CimcSmoothingOptions options;
    options.mean_curvature = 1;
    options.max_halvings = 0;
    options.reset_hidden_vertices = true;
    const CimcSmoothingResult result = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
    int resets = 0;
    for (const SmoothingIteration& it : result.history) resets += it.hidden_reset;
    resetting_cases += resets > 0;
    EXPECT_TRUE(result.success) << "seed " << seed << ": " << result.message;
    EXPECT_LT(result.final_relative_residual, 1e-6) << "seed " << seed;
    std::vector<bool> present(static_cast<size_t>(c.w.size()), false);
    for (Eigen::Index f = 0; f < result.triangles.rows(); ++f)
      for (int k = 0; k < 3; ++k) present[result.triangles(f, k)] = true;
    for (Eigen::Index i = 0; i < c.w.size(); ++i) EXPECT_TRUE(present[i]) << "vertex " << i << " seed " << seed;
    const TriangleEdgeTopology topology = triangle_edge_topology(result.triangles, static_cast<int>(c.w.size()));
    const double scale = result.force_densities.cwiseAbs().maxCoeff();
    for (Eigen::Index e = 0; e < result.force_densities.size(); ++e)
      if (!topology.is_boundary(e)) { EXPECT_GE(result.force_densities(e), -1e-6 * scale) << "seed " << seed; }
    for (Eigen::Index i = 0; i < c.w.size(); ++i)
      if (c.supported[i]) { EXPECT_EQ(result.weights(i), c.w(i)); }
  }
  EXPECT_GT(cases, 70);
  EXPECT_GE(resetting_cases, 5) << "the cases should exercise the reset";
}


TEST(CimcSmoothing, ProgressIsReportedAndCancelStopsAfterThatIteration) {
  const Case c = make_case(12, 0.06, 3);
  CimcSmoothingOptions options;
  options.mean_curvature = 1;
  options.update = NewtonUpdate::Eq8Diagonal;  // many iterations, so a stop is visible
  options.max_iterations = 200;
  std::vector<double> fractions;
  options.progress = [&fractions](double fraction, const std::string& stage) {
    EXPECT_EQ(stage, "CIMC iterations");
    fractions.push_back(fraction);
    return fractions.size() < 3;  // Cancel pressed during the third iteration
  };
  const CimcSmoothingResult result = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
  EXPECT_FALSE(result.success);
  EXPECT_TRUE(result.cancelled);
  EXPECT_EQ(result.stop, SmoothingStop::Cancelled);
  EXPECT_EQ(result.message, cancelled_message());
  EXPECT_EQ(result.iterations, 3);
  EXPECT_EQ(result.heights.size(), 0) << "a cancelled run returns without solving the heights";
  ASSERT_EQ(fractions.size(), 3u);
  for (size_t k = 0; k < fractions.size(); ++k) EXPECT_DOUBLE_EQ(fractions[k], (k + 1) / 200.0);
  // What it returns is the state after those iterations: residual lowered, boundary weights unmoved.
  EXPECT_GT(result.history.front().max_relative_residual, result.final_relative_residual);
  for (Eigen::Index i = 0; i < c.w.size(); ++i)
    if (c.supported[i]) { EXPECT_EQ(result.weights(i), c.w(i)); }
}

}  // namespace
}  // namespace voussoir
