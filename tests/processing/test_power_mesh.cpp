// The weighted plan triangulation every processing loop of Liu et al. 2013
// Sec. 4-5 reads (core/processing/power_mesh.h): on an unjittered square grid
// with equal weights every interior power cell is the h x h square (Liu Eq. 7),
// a weight change alone gives what a full update gives, the boundary mask and
// spread statistics match closed forms, the equilibrium solver satisfies
// Liu Eq. 2 while analysing the pattern only when the edges change, and the
// free vertices of a processing loop are exactly the vertices off the
// triangulation's boundary that are not supported, numbered in index order.

#include "core/processing/power_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/processing/plan_grid_triangulation.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/plan_lattice.h"

namespace voussoir {
namespace {

PowerMesh grid_mesh(int n, double jitter, unsigned seed) {
  std::mt19937 random(seed);
  const test_support::PlanMesh plan = test_support::square_grid(n, static_cast<double>(n), jitter, random);
  PowerMesh mesh;
  mesh.V = plan.V;
  mesh.F = plan.F;
  mesh.w = Eigen::VectorXd::Zero(plan.V.rows());
  update_power_mesh(mesh);
  return mesh;
}

TEST(PowerMesh, EqualWeightsOnASquareGridGiveUnitCells) {
  const int n = 6;
  const PowerMesh mesh = grid_mesh(n, 0.0, 1);  // spacing h = 1
  const std::vector<bool> boundary = boundary_vertex_mask(mesh.topology, static_cast<int>(mesh.V.rows()));
  int interior = 0;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    if (boundary[static_cast<size_t>(v)]) continue;
    EXPECT_NEAR(mesh.power_cell_areas(v), 1.0, 1e-12) << v;
    ++interior;
  }
  EXPECT_EQ(interior, (n - 1) * (n - 1));
  EXPECT_EQ(std::count(boundary.begin(), boundary.end(), true), 4 * n);
  // Axis edges have star 1 (dual length h over primal h); diagonals star 0 (cocircular corners).
  for (Eigen::Index e = 0; e < mesh.topology.edges.rows(); ++e) {
    if (mesh.topology.is_boundary(e)) continue;
    const Eigen::Vector2d d = mesh.V.row(mesh.topology.edges(e, 1)) - mesh.V.row(mesh.topology.edges(e, 0));
    const bool diagonal = std::abs(d.x()) > 0.5 && std::abs(d.y()) > 0.5;
    EXPECT_NEAR(mesh.hodge_star(e), diagonal ? 0.0 : 1.0, 1e-12) << e;
  }
}

TEST(PowerMesh, WeightUpdateEqualsFullUpdate) {
  PowerMesh mesh = grid_mesh(7, 0.2, 2);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> weight(-0.05, 0.05);
  for (Eigen::Index v = 0; v < mesh.w.size(); ++v) mesh.w(v) = weight(random);
  PowerMesh full = mesh;
  update_power_mesh_weights(mesh);
  update_power_mesh(full);
  EXPECT_EQ(mesh.hodge_star, full.hodge_star);
  EXPECT_EQ(mesh.power_cell_areas, full.power_cell_areas);
}

TEST(PowerMesh, SpreadStatisticsOfFlaggedEntries) {
  Eigen::VectorXd values(5);
  values << 1, 100, 2, 3, -7;
  const SpreadStatistics s = spread_statistics(values, {true, false, true, true, false});
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.minimum, 1.0);
  EXPECT_DOUBLE_EQ(s.maximum, 3.0);
  EXPECT_NEAR(s.relative_std, std::sqrt(2.0 / 3.0) / 2.0, 1e-15);
  const SpreadStatistics none = spread_statistics(values, std::vector<bool>(5, false));
  EXPECT_EQ(none.mean, 0.0);
  EXPECT_EQ(none.minimum, 0.0);
  EXPECT_EQ(none.maximum, 0.0);
}

TEST(PowerMesh, EquilibriumHoldsAndThePatternIsAnalysedOncePerEdgeSet) {
  PowerMesh mesh = grid_mesh(8, 0.0, 4);  // Delaunay: every star >= 0
  const std::vector<bool> supported = boundary_vertex_mask(mesh.topology, static_cast<int>(mesh.V.rows()));
  const Eigen::VectorXd heights = Eigen::VectorXd::Zero(mesh.V.rows());
  PowerMeshEquilibrium equilibrium;
  const VerticalEquilibriumResult first = equilibrium.solve(mesh, supported, mesh.power_cell_areas, heights);
  ASSERT_TRUE(first.success) << first.message;
  const Eigen::VectorXd residuals = vertical_equilibrium_residuals(mesh.topology.edges, mesh.hodge_star,
                                                                   mesh.power_cell_areas, first.heights, supported);
  EXPECT_LT(max_relative_residual(residuals, mesh.power_cell_areas, supported), 1e-10);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    if (!supported[static_cast<size_t>(v)]) EXPECT_GT(first.heights(v), 0) << "a loaded network rises above its supports";

  mesh.w(10) += 0.01;  // a weight edit: same edges, no new analysis
  update_power_mesh_weights(mesh);
  ASSERT_TRUE(equilibrium.solve(mesh, supported, mesh.power_cell_areas, heights).success);
  EXPECT_EQ(equilibrium.analyses(), 1);

  const PowerMesh other = grid_mesh(8, 0.0, 5);  // other diagonals: other edges
  ASSERT_NE(other.topology.edges, mesh.topology.edges);
  ASSERT_TRUE(equilibrium.solve(other, supported, other.power_cell_areas, heights).success);
  EXPECT_EQ(equilibrium.analyses(), 2);
}

TEST(PowerMesh, FreeVerticesAreInteriorAndUnsupportedInIndexOrder) {
  const int n = 5;
  const PlanTriangulation grid = plan_grid_triangulation(n, 0, 0, 1, 1, 0.2, 4);
  PowerMesh mesh{grid.V, Eigen::VectorXd::Zero(grid.V.rows()), grid.F, {}, {}, {}};
  update_power_mesh(mesh);
  const std::vector<bool> outline = plan_grid_boundary(n);
  std::vector<bool> supported(outline.size(), false);
  const int center = (n / 2) * (n + 1) + n / 2;
  supported[static_cast<size_t>(center)] = true;
  const FreeVertices free = free_vertices(mesh, supported);
  ASSERT_EQ(free.is_free.size(), outline.size());
  ASSERT_EQ(free.index.size(), outline.size());
  EXPECT_EQ(free.list.size(), static_cast<size_t>((n - 1) * (n - 1) - 1));
  for (size_t v = 0; v < outline.size(); ++v) {
    EXPECT_EQ(free.is_free[v], !outline[v] && !supported[v]) << "vertex " << v;
    if (free.is_free[v]) EXPECT_EQ(free.list[static_cast<size_t>(free.index[v])], static_cast<int>(v));
    else EXPECT_EQ(free.index[v], -1);
  }
  for (size_t k = 1; k < free.list.size(); ++k) EXPECT_LT(free.list[k - 1], free.list[k]);
}

}  // namespace
}  // namespace voussoir
