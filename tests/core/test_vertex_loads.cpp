// Dual areas partition the surface: they sum to the total area, in plan and
// on the surface, for barycentric and mixed Voronoi cells.

#include "core/vertex_loads.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace voussoir {
namespace {

struct Mesh {
  Eigen::MatrixX3d V;
  std::vector<std::vector<int>> faces;
};

Mesh random_grid(int n, double scale, std::mt19937& random, bool quads) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), height(-1, 1);
  Mesh mesh;
  mesh.V.resize((n + 1) * (n + 1), 3);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const bool interior = x > 0 && y > 0 && x < n && y < n;
      mesh.V.row(y * (n + 1) + x) << scale * (x + (interior ? jitter(random) : 0)) / n,
          scale * (y + (interior ? jitter(random) : 0)) / n, scale * height(random) / n;
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 2, d = a + n + 1;
      if (quads) {
        mesh.faces.push_back({a, b, c, d});
      } else {
        mesh.faces.push_back({a, b, c});
        mesh.faces.push_back({a, c, d});
      }
    }
  return mesh;
}

// Triangles as they are; a polygon as the fan from its corners' mean (on the
// surface a non-planar quad has no other area that does not depend on a
// choice of diagonal).
double total_area(const Mesh& mesh, AreaMeasure measure) {
  double total = 0;
  auto point = [&](int v) {
    Eigen::Vector3d p = mesh.V.row(v).transpose();
    if (measure == AreaMeasure::Plan) p.z() = 0;
    return p;
  };
  for (const auto& face : mesh.faces) {
    if (face.size() == 3) {
      total += 0.5 * (point(face[1]) - point(face[0])).cross(point(face[2]) - point(face[0])).norm();
      continue;
    }
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : face) centre += point(v);
    centre /= static_cast<double>(face.size());
    for (size_t k = 0; k < face.size(); ++k)
      total += 0.5 * (point(face[k]) - centre).cross(point(face[(k + 1) % face.size()]) - centre).norm();
  }
  return total;
}

TEST(VertexLoads, DualAreasPartitionTheSurface) {
  std::mt19937 random(7);
  for (double scale : {1e-3, 1.0, 1e4})
    for (bool quads : {false, true})
      for (DualArea kind : {DualArea::Barycentric, DualArea::Voronoi})
        for (AreaMeasure measure : {AreaMeasure::Plan, AreaMeasure::Surface}) {
          const Mesh mesh = random_grid(9, scale, random, quads);
          const Eigen::VectorXd areas = vertex_dual_areas(mesh.V, mesh.faces, kind, measure);
          const double total = total_area(mesh, measure);
          EXPECT_NEAR(areas.sum(), total, 1e-12 * total);
          EXPECT_GT(areas.minCoeff(), 0);
        }
}

TEST(VertexLoads, VoronoiAreaOfRegularGridIsCellArea) {
  std::mt19937 random(8);
  Mesh mesh = random_grid(4, 4.0, random, false);
  for (int y = 0; y <= 4; ++y)
    for (int x = 0; x <= 4; ++x) mesh.V.row(y * 5 + x) << x, y, 0;
  const Eigen::VectorXd areas = vertex_dual_areas(mesh.V, mesh.faces, DualArea::Voronoi, AreaMeasure::Plan);
  for (int y = 1; y < 4; ++y)
    for (int x = 1; x < 4; ++x) EXPECT_NEAR(areas(y * 5 + x), 1.0, 1e-14);
  EXPECT_NEAR(areas(0), 0.25, 1e-14);
}

// A quad's corner shares vary continuously with its corners: moving one corner
// of a rectangle by +-1e-9 across the right angle (where the mixed Voronoi cells
// of its fan triangles switch formula) changes every share by O(1e-9); and on a
// square grid every interior vertex gets its cell, 1.
TEST(VertexLoads, QuadSharesAreContinuousAndGiveTheCell) {
  for (DualArea kind : {DualArea::Barycentric, DualArea::Voronoi}) {
    Eigen::MatrixX3d V(4, 3);
    V << 0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0;
    const std::vector<std::vector<int>> quad = {{0, 1, 2, 3}};
    Eigen::MatrixX3d below = V, above = V;
    below(2, 0) -= 1e-9;
    above(2, 0) += 1e-9;
    const Eigen::VectorXd a = vertex_dual_areas(below, quad, kind, AreaMeasure::Plan);
    const Eigen::VectorXd b = vertex_dual_areas(above, quad, kind, AreaMeasure::Plan);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-8);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(vertex_dual_areas(V, quad, kind, AreaMeasure::Plan)(c), 0.5, 1e-15);
    std::mt19937 random(9);
    Mesh mesh = random_grid(4, 4.0, random, true);
    for (int y = 0; y <= 4; ++y)
      for (int x = 0; x <= 4; ++x) mesh.V.row(y * 5 + x) << x, y, 0;
    const Eigen::VectorXd areas = vertex_dual_areas(mesh.V, mesh.faces, kind, AreaMeasure::Plan);
    for (int y = 1; y < 4; ++y)
      for (int x = 1; x < 4; ++x) EXPECT_NEAR(areas(y * 5 + x), 1.0, 1e-14);
  }
}

TEST(VertexLoads, LoadsScaleWithDensityAndPointLoadsAdd) {
  std::mt19937 random(9);
  const Mesh mesh = random_grid(5, 1.0, random, false);
  Eigen::VectorXd loads = area_loads(mesh.V, mesh.faces, 2.5, DualArea::Barycentric, AreaMeasure::Plan);
  EXPECT_NEAR(loads.sum(), 2.5, 1e-12);
  add_point_loads(loads, {{3, 1.0}, {3, 0.5}});
  EXPECT_NEAR(loads.sum(), 4.0, 1e-12);
}

}  // namespace
}  // namespace voussoir
