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

double total_area(const Mesh& mesh, AreaMeasure measure) {
  double total = 0;
  for (const auto& face : mesh.faces)
    for (size_t k = 1; k + 1 < face.size(); ++k) {
      Eigen::Vector3d a = mesh.V.row(face[0]), b = mesh.V.row(face[k]), c = mesh.V.row(face[k + 1]);
      if (measure == AreaMeasure::Plan) a.z() = b.z() = c.z() = 0;
      total += 0.5 * (b - a).cross(c - a).norm();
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
