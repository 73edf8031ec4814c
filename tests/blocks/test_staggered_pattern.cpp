#include "core/blocks/staggered_pattern.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/blocks/quad_grid.h"

namespace voussoir {
namespace {

// The edge of the grid from (i, j) along x (horizontal) or y, or -1.
int grid_edge(const test::QuadGrid& grid, int i, int j, bool along_x) {
  const int u = grid.vertex(i, j), v = along_x ? grid.vertex(i + 1, j) : grid.vertex(i, j + 1);
  for (int e : grid.connectivity.vertex_edges[u])
    if (grid.connectivity.edges(e, 0) == std::min(u, v) && grid.connectivity.edges(e, 1) == std::max(u, v)) return e;
  return -1;
}

// Fig. 11: F across the family `removed_along_x` is removed from. Checks the
// brick pattern exactly: interior edges of that family removed in a
// checkerboard (every second one along a row, rows offset by one), nothing
// else removed, cells of 2 quads except single quads in the border rows.
void expect_brick_pattern(int n, int m, bool removed_along_x) {
  const test::QuadGrid grid = test::make_quad_grid(n, m, 1.0, [](double, double) { return 0.0; }, false);
  const Eigen::Vector3d field = removed_along_x ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(1, 0, 0);
  const StaggeredPatternResult result =
      staggered_pattern(grid.mesh, grid.connectivity, test::constant_edge_field(grid.connectivity, field));
  const BlockPattern& pattern = result.pattern;
  EXPECT_EQ(result.conflicts, 0);
  EXPECT_EQ(result.kept_for_conflict, 0);
  EXPECT_EQ(result.kept_for_shape, 0);

  // Rows of the removed family run along `a`, with index b across.
  const int rows_a = removed_along_x ? n : m, rows_b = removed_along_x ? m : n;
  auto edge = [&](int a, int b) {
    return removed_along_x ? grid_edge(grid, a, b, true) : grid_edge(grid, b, a, false);
  };
  const int parity = pattern.removed[edge(0, 1)] ? 1 : 0;
  int removed = 0;
  for (int a = 0; a < rows_a; ++a)
    for (int b = 0; b <= rows_b; ++b) {
      const bool interior = b > 0 && b < rows_b;
      EXPECT_EQ(pattern.removed[edge(a, b)], interior && (a + b) % 2 == parity) << a << " " << b;
      removed += pattern.removed[edge(a, b)];
    }
  EXPECT_EQ(result.removed_edges, removed);
  int other_family_removed = 0;
  for (int e = 0; e < grid.connectivity.num_edges(); ++e) other_family_removed += pattern.removed[e];
  EXPECT_EQ(other_family_removed, removed);  // all removed edges are parallel
  EXPECT_EQ(static_cast<int>(pattern.cells.size()), n * m - removed);

  for (const auto& cell : pattern.cells) {
    ASSERT_LE(cell.size(), 2u);
    if (cell.size() == 2) {
      // Two quads stacked across the removed family.
      const int step = cell[1] - cell[0];
      EXPECT_EQ(step, removed_along_x ? n : 1);
    } else {
      const int f = cell[0], i = f % n, j = f / n;
      const int b = removed_along_x ? j : i;
      EXPECT_TRUE(b == 0 || b == rows_b - 1) << "single quad " << f << " away from the border";
    }
  }
}

TEST(StaggeredPattern, RegularGridGivesTheBrickPatternOfFig11) { expect_brick_pattern(8, 6, true); }

TEST(StaggeredPattern, TurningTheFieldByNinetyDegreesFlipsTheRemovedFamily) { expect_brick_pattern(8, 6, false); }

TEST(StaggeredPattern, AlignmentScoreIsEq21) {
  const test::QuadGrid grid = test::make_quad_grid(2, 2, 1.0, [](double x, double) { return 0.5 * x; }, false);
  const Eigen::Vector3d field = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::VectorXd scores =
      alignment_scores(grid.mesh, grid.connectivity, test::constant_edge_field(grid.connectivity, field));
  const int along_x = grid_edge(grid, 0, 0, true), along_y = grid_edge(grid, 0, 0, false);
  EXPECT_NEAR(scores[along_x], std::abs(Eigen::Vector3d(1, 0, 0.5).normalized().dot(field)), 1e-15);
  EXPECT_NEAR(scores[along_y], std::sqrt(0.5), 1e-15);
}

// k quads around a centre vertex of valence k, the field across every spoke:
// G has a k-cycle of spokes (odd k: not bipartite, a singularity).
struct Fan {
  test::QuadGrid grid;
  Eigen::MatrixX3d field;
};

Fan make_fan(int k) {
  Fan fan;
  Eigen::MatrixX3d points(1 + 2 * k, 3);
  points.row(0).setZero();
  std::vector<std::vector<int>> faces;
  for (int s = 0; s < 2 * k; ++s) {
    const double angle = M_PI * s / k, radius = s % 2 ? 1.2 : 1.0;
    points.row(1 + s) << radius * std::cos(angle), radius * std::sin(angle), 0;
  }
  for (int q = 0; q < k; ++q) faces.push_back({0, 1 + 2 * q, 2 + 2 * q, 1 + (2 * q + 2) % (2 * k)});
  fan.grid.connectivity = quad_mesh_connectivity(faces, static_cast<int>(points.rows()));
  fan.grid.mesh = make_quad_surface_mesh(points, faces, std::vector<bool>(points.rows(), false), fan.grid.connectivity);
  const auto& c = fan.grid.connectivity;
  fan.field.resize(c.num_edges(), 3);
  for (int e = 0; e < c.num_edges(); ++e) {
    const Eigen::Vector3d d = (points.row(c.edges(e, 1)) - points.row(c.edges(e, 0))).normalized();
    const bool spoke = c.edges(e, 0) == 0;
    fan.field.row(e) = (spoke ? Eigen::Vector3d(-d.y(), d.x(), 0) : d).transpose();
  }
  return fan;
}

void expect_valid_pattern(const Fan& fan, const StaggeredPatternResult& result) {
  for (const auto& [a, b] : result.graph_edges) EXPECT_FALSE(result.pattern.removed[a] && result.pattern.removed[b]);
  for (int e = 0; e < fan.grid.connectivity.num_edges(); ++e)
    if (result.pattern.removed[e]) EXPECT_FALSE(fan.grid.connectivity.is_boundary_edge(e));
  std::vector<int> loop, loop_edges;
  for (int cell = 0; cell < static_cast<int>(result.pattern.cells.size()); ++cell)
    EXPECT_NO_THROW(cell_boundary_loop(fan.grid.mesh, fan.grid.connectivity, result.pattern, cell, loop, loop_edges));
}

TEST(StaggeredPattern, EvenValenceIsBipartite) {
  const Fan fan = make_fan(4);
  const StaggeredPatternResult result = staggered_pattern(fan.grid.mesh, fan.grid.connectivity, fan.field);
  expect_valid_pattern(fan, result);
  EXPECT_EQ(result.conflicts, 0);
  EXPECT_EQ(result.removed_edges, 2);  // two opposite spokes
  EXPECT_EQ(result.pattern.cells.size(), 2u);
}

TEST(StaggeredPattern, OddValenceSingularityCountsItsConflict) {
  const Fan fan = make_fan(5);
  const StaggeredPatternResult result = staggered_pattern(fan.grid.mesh, fan.grid.connectivity, fan.field);
  expect_valid_pattern(fan, result);
  EXPECT_GE(result.conflicts, 1);  // an odd cycle cannot be 2-coloured
  EXPECT_EQ(result.removed_edges, 2);  // largest set of spokes with no two adjacent
  EXPECT_EQ(result.pattern.cells.size(), 3u);
}

}  // namespace
}  // namespace voussoir
