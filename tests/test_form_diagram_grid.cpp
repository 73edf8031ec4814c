// Form diagrams over a plan domain: CCW triangles covering the domain, Euler
// counts matching its holes.

#include "core/bestfit/form_diagram_grid.h"

#include <gtest/gtest.h>

#include "core/network.h"

namespace voussoir {
namespace {

double signed_area(const FormDiagram& d, const std::vector<int>& f) {
  const Eigen::RowVector2d a = d.vertices.row(f[0]), b = d.vertices.row(f[1]), c = d.vertices.row(f[2]);
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

TEST(FormDiagramGrid, RectangleGridCounts) {
  for (int nx : {1, 3, 8})
    for (int ny : {1, 2, 5}) {
      const FormDiagram grid = rectangle_grid(-1, 2, 3, 5, nx, ny);
      EXPECT_EQ(grid.vertices.rows(), (nx + 1) * (ny + 1));
      EXPECT_EQ(grid.faces.size(), static_cast<size_t>(2 * nx * ny));
      double area = 0;
      for (const auto& f : grid.faces) {
        EXPECT_GT(signed_area(grid, f), 0);
        area += signed_area(grid, f);
      }
      EXPECT_NEAR(area, 12.0, 1e-12);
      ASSERT_EQ(grid.boundary_loops.size(), 1u);
      EXPECT_EQ(grid.boundary_loops[0].size(), static_cast<size_t>(2 * (nx + ny)));
    }
}

TEST(FormDiagramGrid, TriangulatedDomainWithHoles) {
  PlanDomain domain;
  domain.outer = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  domain.holes.push_back(circle_polygon({1, 1.5}, 0.5, 16));
  domain.holes.push_back({{2.5, 1}, {3.2, 1}, {3.2, 2}, {2.5, 2}});
  for (double spacing : {0.4, 0.2, 0.1}) {
    const FormDiagram d = triangulate_domain(domain, spacing);
    double area = 0;
    for (const auto& f : d.faces) {
      EXPECT_GT(signed_area(d, f), 0);
      area += signed_area(d, f);
    }
    const double hole_area = 16 * 0.25 * std::sin(2 * M_PI / 16) / 2 + 0.7;
    EXPECT_NEAR(area, 12 - hole_area, 1e-9);
    EXPECT_EQ(d.boundary_loops.size(), 3u);
    const Eigen::MatrixX2i edges = edges_from_faces(d.faces);
    EXPECT_EQ(d.vertices.rows() - edges.rows() + static_cast<Eigen::Index>(d.faces.size()), 2 - 3);
    // Edge lengths near the spacing.
    for (Eigen::Index e = 0; e < edges.rows(); ++e) {
      const double length = (d.vertices.row(edges(e, 0)) - d.vertices.row(edges(e, 1))).norm();
      EXPECT_LT(length, 2.0 * spacing);
    }
  }
}

}  // namespace
}  // namespace voussoir
