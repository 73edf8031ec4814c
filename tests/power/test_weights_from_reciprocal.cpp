// Weights from a reciprocal diagram (Liu et al. 2013 Sec. 3.3-3.4): the
// closure rule leaves a system whose kernel is two-dimensional (the paper's
// conjecture, checked by dense SVD), and the recovered weights reproduce the
// reciprocal diagram edge by edge. Reciprocal diagrams are generated from
// random weights, so the truth is known.

#include "core/power/weights_from_reciprocal.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

#include "core/input_error.h"
#include "tests/support/plan_lattice.h"
#include "tests/support/regular_weights.h"

namespace voussoir {
namespace {

using test_support::Domain;
using test_support::lattice;
using test_support::regular_weights;
using test_support::square_grid;
using test_support::PlanMesh;

int count_interior_vertices(const PlanMesh& mesh) {
  int count = 0;
  for (bool b : mesh.on_boundary) count += !b;
  return count;
}

TEST(WeightsFromReciprocal, ClosureRuleRemovesTwoNonParallelEdgesPerInteriorVertex) {
  std::mt19937 random(11);
  for (const PlanMesh& mesh : {lattice(Domain::Hexagon, 4, 1.0, 0.2, random), square_grid(6, 6.0, 0.0, random),
                               lattice(Domain::Triangle, 7, 1.0, 0.2, random)}) {
    const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
    std::vector<int> removed, removed_by;
    ASSERT_TRUE(closure_rule_removed_edges(mesh.V, topology, removed, removed_by));
    const int interior = count_interior_vertices(mesh);
    ASSERT_EQ(static_cast<int>(removed.size()), 2 * interior);
    std::map<int, std::vector<int>> by_vertex;
    for (size_t k = 0; k < removed.size(); ++k) {
      const int e = removed[k], v = removed_by[k];
      EXPECT_FALSE(topology.is_boundary(e));
      EXPECT_FALSE(mesh.on_boundary[v]);
      EXPECT_TRUE(topology.edges(e, 0) == v || topology.edges(e, 1) == v);
      by_vertex[v].push_back(e);
    }
    ASSERT_EQ(static_cast<int>(by_vertex.size()), interior);
    for (const auto& [v, edges] : by_vertex) {
      ASSERT_EQ(edges.size(), 2u);
      const Eigen::Vector2d a = mesh.V.row(topology.edges(edges[0], 1)) - mesh.V.row(topology.edges(edges[0], 0));
      const Eigen::Vector2d b = mesh.V.row(topology.edges(edges[1], 1)) - mesh.V.row(topology.edges(edges[1], 0));
      EXPECT_GT(std::abs(a.x() * b.y() - a.y() * b.x()), 1e-6 * a.norm() * b.norm()) << "parallel pair at " << v;
    }
  }
}

// The paper's conjecture: the (N_f - N_i - 1) x (N_v - 1) system has a kernel
// of dimension exactly 2 (dense SVD).
TEST(WeightsFromReciprocal, KernelOfSelectedSystemIsTwoDimensional) {
  std::mt19937 random(12);
  std::vector<PlanMesh> meshes = {lattice(Domain::Triangle, 3, 1.0, 0.2, random),
                                  lattice(Domain::Triangle, 6, 1.0, 0.25, random),
                                  lattice(Domain::Hexagon, 2, 1.0, 0.2, random),
                                  lattice(Domain::Hexagon, 4, 1.0, 0.25, random),
                                  lattice(Domain::Hexagon, 4, 1.0, 0.0, random),
                                  square_grid(5, 5.0, 0.0, random),
                                  square_grid(8, 8.0, 0.0, random)};
  for (size_t m = 0; m < meshes.size(); ++m) {
    const PlanMesh& mesh = meshes[m];
    const int num_vertices = static_cast<int>(mesh.V.rows());
    const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, num_vertices);
    std::vector<int> removed, removed_by;
    ASSERT_TRUE(closure_rule_removed_edges(mesh.V, topology, removed, removed_by));
    std::vector<bool> is_removed(topology.edges.rows(), false);
    for (int e : removed) is_removed[e] = true;
    std::vector<int> selected, interior_edges;
    for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
      if (topology.is_boundary(e)) continue;
      interior_edges.push_back(static_cast<int>(e));
      if (!is_removed[e]) selected.push_back(static_cast<int>(e));
    }
    const int interior = count_interior_vertices(mesh);
    ASSERT_EQ(static_cast<int>(selected.size()), static_cast<int>(mesh.F.rows()) - interior - 1);
    for (const std::vector<int>* rows : {&selected, &interior_edges}) {
      const Eigen::MatrixXd system(selected_hodge_star_system(mesh.V, mesh.F, topology, *rows, 0));
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(system.transpose());  // tall: columns become rows
      const Eigen::VectorXd sigma = svd.singularValues();
      const double tolerance = 1e-10 * sigma(0);
      int rank = 0;
      for (Eigen::Index k = 0; k < sigma.size(); ++k) rank += sigma(k) > tolerance;
      EXPECT_EQ(num_vertices - 1 - rank, 2) << "mesh " << m;
      if (rows == &selected) {
        EXPECT_EQ(rank, static_cast<int>(selected.size())) << "selected rows must be independent";
        std::cout << "  mesh " << m << ": " << system.rows() << " x " << system.cols()
                  << " selected system, singular values max " << sigma(0) << ", smallest "
                  << sigma(sigma.size() - 1) << " (ratio " << sigma(sigma.size() - 1) / sigma(0)
                  << "), kernel dimension " << num_vertices - 1 - rank << "\n";
      }
    }
  }
}

void expect_reproduces(const PlanMesh& mesh, const Eigen::VectorXd& true_weights, double scale, bool pin_truth) {
  const int num_vertices = static_cast<int>(mesh.V.rows());
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, num_vertices);
  const Eigen::VectorXd r = hodge_star_cotan(mesh.V, mesh.F, true_weights, topology);
  const Eigen::MatrixX2d true_centers = weighted_circumcenters(mesh.V, mesh.F, true_weights);
  WeightsFromReciprocalOptions options;
  options.fixed_vertex = num_vertices / 2;
  options.fixed_weight = true_weights(options.fixed_vertex);
  options.fixed_triangle = static_cast<int>(mesh.F.rows()) / 3;
  if (pin_truth) options.fixed_circumcenter = true_centers.row(options.fixed_triangle).transpose();
  const WeightsFromReciprocalResult result = weights_from_reciprocal(mesh.V, mesh.F, r, options);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_TRUE(result.consistent) << result.message;
  EXPECT_EQ(result.rank, num_vertices - 1);
  EXPECT_EQ(result.num_equations, result.num_unknowns);
  EXPECT_LT(result.max_edge_residual, 1e-10);
  EXPECT_LT(result.max_closure_residual, 1e-10);

  // The power diagram of the recovered weights, measured geometrically
  // (Liu Eq. 4): every dual edge has length r_e |e|, edge by edge.
  const Eigen::VectorXd star = hodge_star_geometric(mesh.V, mesh.F, result.weights, topology);
  const Eigen::MatrixX2d centers = weighted_circumcenters(mesh.V, mesh.F, result.weights);
  double max_dual_length = 0;
  for (Eigen::Index e = 0; e < r.size(); ++e)
    if (!topology.is_boundary(e))
      max_dual_length = std::max(max_dual_length, r(e) * (mesh.V.row(topology.edges(e, 1)) - mesh.V.row(topology.edges(e, 0))).norm());
  for (Eigen::Index e = 0; e < r.size(); ++e) {
    if (topology.is_boundary(e)) continue;
    const double length = (mesh.V.row(topology.edges(e, 1)) - mesh.V.row(topology.edges(e, 0))).norm();
    const double dual_length = (centers.row(topology.edge_triangles(e, 0)) - centers.row(topology.edge_triangles(e, 1))).norm();
    EXPECT_NEAR(star(e), r(e), 1e-9 * r.cwiseAbs().maxCoeff()) << "edge " << e;
    EXPECT_NEAR(dual_length, std::abs(r(e)) * length, 1e-9 * max_dual_length) << "edge " << e;
  }
  // Same diagram: circumcentres coincide with the truth up to one common
  // translation (zero when the truth's circumcentre is pinned).
  const Eigen::RowVector2d shift = centers.row(options.fixed_triangle) - true_centers.row(options.fixed_triangle);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    EXPECT_LT((centers.row(f) - true_centers.row(f) - shift).norm(), 1e-9 * scale) << "triangle " << f;
  if (pin_truth) {
    EXPECT_LT(shift.norm(), 1e-9 * scale);
    EXPECT_LT((result.weights - true_weights).lpNorm<Eigen::Infinity>(), 1e-8 * scale * scale);
  }
}

TEST(WeightsFromReciprocal, RecoversRandomWeightsAndReproducesTheDiagram) {
  std::mt19937 random(13);
  for (double scale : {1e-3, 1.0, 1e3}) {
    for (int trial = 0; trial < 4; ++trial) {
      const PlanMesh mesh = lattice(trial % 2 ? Domain::Hexagon : Domain::Triangle, 3 + trial, scale, 0.2, random);
      const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
      const Eigen::VectorXd truth = regular_weights(mesh, topology, scale, 0.08, random, 0.05);
      SCOPED_TRACE("scale " + std::to_string(scale) + " trial " + std::to_string(trial));
      expect_reproduces(mesh, truth, scale, true);
      expect_reproduces(mesh, truth, scale, false);
    }
  }
}

// Zero-length dual edges (r = 0, as on edges added to fill holes and
// concave parts) and parallel edge pairs at every vertex.
TEST(WeightsFromReciprocal, ZeroForceDensityEdgesAndParallelEdges) {
  std::mt19937 random(14);
  const PlanMesh mesh = square_grid(7, 7.0, 0.0, random);
  const int num_vertices = static_cast<int>(mesh.V.rows());
  Eigen::VectorXd truth(num_vertices);
  for (int v = 0; v < num_vertices; ++v) truth(v) = 0.3 * mesh.V(v, 0) - 0.7 * mesh.V(v, 1) + 2;  // kernel only
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, num_vertices);
  const Eigen::VectorXd r = hodge_star_cotan(mesh.V, mesh.F, truth, topology);
  int zeros = 0;
  for (Eigen::Index e = 0; e < r.size(); ++e) zeros += !topology.is_boundary(e) && std::abs(r(e)) < 1e-12;
  EXPECT_EQ(zeros, 49);
  expect_reproduces(mesh, truth, 1.0, true);
}

TEST(WeightsFromReciprocal, PerturbedDiagramReportsItsInconsistency) {
  std::mt19937 random(15);
  std::normal_distribution<double> noise(0, 1);
  const PlanMesh mesh = lattice(Domain::Hexagon, 4, 1.0, 0.2, random);
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
  const Eigen::VectorXd truth = regular_weights(mesh, topology, 1.0, 0.08, random, 0.05);
  Eigen::VectorXd r = hodge_star_cotan(mesh.V, mesh.F, truth, topology);
  for (Eigen::Index e = 0; e < r.size(); ++e) r(e) *= 1 + 1e-3 * noise(random);
  const WeightsFromReciprocalResult result = weights_from_reciprocal(mesh.V, mesh.F, r);
  ASSERT_TRUE(result.success) << result.message;  // the square system is still solvable
  EXPECT_FALSE(result.consistent);
  EXPECT_GT(result.max_edge_residual, 1e-5);
  EXPECT_GT(result.max_closure_residual, 1e-6);
  EXPECT_GE(result.worst_edge, 0);
  EXPECT_LT(result.solve_residual, 1e-10);
  std::cout << "  perturbed by 1e-3: max edge residual " << result.max_edge_residual << ", closure residual "
            << result.max_closure_residual << "\n  message: " << result.message << "\n";
}

TEST(WeightsFromReciprocal, RejectsConcaveOrHoledPrimalDiagrams) {
  std::mt19937 random(16);
  PlanMesh mesh = lattice(Domain::Hexagon, 2, 1.0, 0.0, random);
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
  // Drop the triangles at the centre vertex: a hole.
  int centre = -1;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    if (mesh.V.row(v).norm() < 1e-12) centre = static_cast<int>(v);
  std::vector<Eigen::Vector3i> kept;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if ((mesh.F.row(f).array() != centre).all()) kept.push_back(mesh.F.row(f).transpose());
  // Remove the centre vertex itself, so the only defect is the hole.
  Eigen::MatrixX2d V(mesh.V.rows() - 1, 2);
  for (Eigen::Index v = 0, k = 0; v < mesh.V.rows(); ++v)
    if (v != centre) V.row(k++) = mesh.V.row(v);
  Eigen::MatrixX3i holed(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t k = 0; k < kept.size(); ++k)
    for (int c = 0; c < 3; ++c) holed(static_cast<Eigen::Index>(k), c) = kept[k](c) - (kept[k](c) > centre);
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(triangle_edge_topology(holed, static_cast<int>(V.rows())).edges.rows());
  EXPECT_THROW(weights_from_reciprocal(V, holed, zeros), InputError);
  // Drop one boundary triangle: a concave notch.
  Eigen::MatrixX3i notched = mesh.F.bottomRows(mesh.F.rows() - 1);
  const Eigen::VectorXd zeros2 =
      Eigen::VectorXd::Zero(triangle_edge_topology(notched, static_cast<int>(mesh.V.rows())).edges.rows());
  EXPECT_THROW(weights_from_reciprocal(mesh.V, notched, zeros2), InputError);
  EXPECT_THROW(weights_from_reciprocal(mesh.V, mesh.F, Eigen::VectorXd::Zero(3)), InputError);
  (void)topology;
}

}  // namespace
}  // namespace voussoir
