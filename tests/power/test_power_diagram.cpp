// The power diagram (core/power/power_diagram.h): cell polygons against
// Liu Eq. 7, orthogonality of dual edges, signed dual ratio against Eq. 5.

#include <gtest/gtest.h>

#include <random>

#include "core/power/hodge_star.h"
#include "core/power/power_diagram.h"
#include "core/power/regular_triangulation.h"

namespace voussoir {
namespace {

TEST(PowerDiagram, CellPolygonAreasEqualEq7AndDualEdgesAreOrthogonal) {
  std::mt19937 random(21);
  std::uniform_real_distribution<double> unit(0, 1);
  for (double scale : {1e-2, 1.0, 1e2}) {
    for (int trial = 0; trial < 8; ++trial) {
      const int n = 100 + 50 * trial;
      Eigen::MatrixX2d V(n, 2);
      Eigen::VectorXd w(n);
      for (int i = 0; i < n; ++i) {
        V.row(i) << scale * unit(random), scale * unit(random);
        w(i) = 2.0 * scale * scale / n * unit(random);
      }
      const RegularTriangulationResult regular = regular_triangulation(V, w);
      ASSERT_TRUE(regular.success);
      const TriangleEdgeTopology topology = triangle_edge_topology(regular.triangles, n);
      const PowerDiagram diagram = power_diagram(V, w, regular.triangles, topology, nullptr);
      const Eigen::VectorXd star = hodge_star_cotan(V, regular.triangles, w, topology);
      const Eigen::VectorXd eq7 = power_cell_areas_from_hodge_star(V, w, topology, star);
      const std::vector<std::vector<int>> polygons = power_cell_polygons(diagram, topology, n);
      int closed = 0;
      for (int v = 0; v < n; ++v) {
        if (!diagram.closed[static_cast<size_t>(v)]) {
          EXPECT_EQ(diagram.cell_areas(v), 0.0);
          continue;
        }
        ++closed;
        const double polygon = polygon_area(diagram.vertices, polygons[static_cast<size_t>(v)]);
        EXPECT_NEAR(polygon, eq7(v), 1e-11 * std::max(scale * scale, std::abs(eq7(v)))) << "vertex " << v;
        EXPECT_NEAR(diagram.cell_areas(v), eq7(v), 1e-11 * std::max(scale * scale, std::abs(eq7(v))));
        EXPECT_GE(polygon, -1e-14 * scale * scale);  // regular: convex cells, positive area
      }
      EXPECT_GT(closed, n / 2);
      for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
        if (topology.is_boundary(e)) {
          EXPECT_EQ(diagram.edges(e, 0), -1);  // no segments: no dual
          continue;
        }
        const Eigen::Vector2d primal = (V.row(topology.edges(e, 1)) - V.row(topology.edges(e, 0))).transpose();
        const Eigen::Vector2d dual =
            (diagram.vertices.row(diagram.edges(e, 1)) - diagram.vertices.row(diagram.edges(e, 0))).transpose();
        EXPECT_NEAR(primal.dot(dual), 0.0, 1e-9 * primal.norm() * std::max(dual.norm(), scale));
        EXPECT_NEAR(diagram.signed_dual_ratio(e), star(e), 1e-9 * std::max(1.0, std::abs(star(e))));
      }
    }
  }
}

}  // namespace
}  // namespace voussoir
