// Support selection by boundary, segments, interior points/curves and index.

#include "core/bestfit/support_selection.h"

#include <gtest/gtest.h>

#include "core/bestfit/form_diagram_grid.h"
#include "core/input_error.h"

namespace voussoir {
namespace {

TEST(SupportSelection, BoundarySegmentsPointsAndIndices) {
  const FormDiagram grid = rectangle_grid(0, 0, 4, 4, 4, 4);  // vertex (i, j) = 5 j + i
  SupportSelection outer;
  outer.outer_boundary = true;
  EXPECT_EQ(select_supports(grid.vertices, grid.boundary_loops, outer).size(), 16u);
  SupportSelection segment;
  segment.boundary_polylines = {{{0, 0}, {4, 0}}};  // the bottom side
  EXPECT_EQ(select_supports(grid.vertices, grid.boundary_loops, segment), (std::vector<int>{0, 1, 2, 3, 4}));
  SupportSelection pillar;
  pillar.interior_polylines = {{{2.1, 1.9}}};  // no vertex within tolerance: the nearest
  EXPECT_EQ(select_supports(grid.vertices, grid.boundary_loops, pillar), (std::vector<int>{12}));
  SupportSelection curve;
  curve.interior_polylines = {{{1, 2}, {3, 2}}};
  EXPECT_EQ(select_supports(grid.vertices, grid.boundary_loops, curve), (std::vector<int>{11, 12, 13}));
  SupportSelection indices;
  indices.indices = {7, 3, 7};
  EXPECT_EQ(select_supports(grid.vertices, grid.boundary_loops, indices), (std::vector<int>{3, 7}));
  indices.indices = {25};
  EXPECT_THROW(select_supports(grid.vertices, grid.boundary_loops, indices), InputError);
}

TEST(SupportSelection, HolesSeparately) {
  PlanDomain domain;
  domain.outer = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
  domain.holes.push_back({{1, 1}, {2, 1}, {2, 2}, {1, 2}});
  const FormDiagram d = triangulate_domain(domain, 0.25);
  SupportSelection holes;
  holes.hole_boundaries = true;
  const auto chosen = select_supports(d.vertices, d.boundary_loops, holes);
  EXPECT_EQ(chosen.size(), d.boundary_loops[1].size());
  for (int v : chosen) EXPECT_LE((d.vertices.row(v) - Eigen::RowVector2d(1.5, 1.5)).lpNorm<Eigen::Infinity>(), 0.5 + 1e-12);
}

}  // namespace
}  // namespace voussoir
