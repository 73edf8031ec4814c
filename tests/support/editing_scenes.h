#pragma once
// Scenes for the weight-editing tests and benchmark (Liu et al. 2013 Sec. 5):
// plans, supports, loads and weights, before any triangulation is made
// regular (each caller makes it its own way and checks what it needs).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/processing/plan_grid_triangulation.h"
#include "core/scene.h"

namespace voussoir::test_support {

struct EditingScene {
  Scene scene;                // vertices, supports, loads, weights (no faces yet)
  PlanTriangulation plan;     // the grid's triangles, not yet regular for the weights
};

// n x n jittered grid on [0, scale]^2, boundary supported, random weights of
// size amplitude x cell^2, loads cell^2.
inline EditingScene random_weight_grid(int n, double scale, unsigned seed, double amplitude = 0.1) {
  EditingScene result;
  result.plan = plan_grid_triangulation(n, 0, 0, scale, scale, 0.25, seed);
  Scene& scene = result.scene;
  scene.vertices = Eigen::MatrixX3d::Zero(result.plan.V.rows(), 3);
  scene.vertices.leftCols<2>() = result.plan.V;
  const std::vector<bool> boundary = plan_grid_boundary(n);
  for (int i = 0; i < static_cast<int>(boundary.size()); ++i)
    if (boundary[i]) scene.supports.push_back(i);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  const double cell = scale / n;
  scene.weights.resize(result.plan.V.rows());
  for (Eigen::Index i = 0; i < scene.weights.size(); ++i) scene.weights(i) = amplitude * cell * cell * unit(random);
  scene.loads = Eigen::VectorXd::Constant(result.plan.V.rows(), cell * cell);
  return result;
}

// A unit square plan whose bottom side is a circular arc bulging inwards
// (concave), its inner bottom vertices unsupported, all weights 0 (Voronoi):
// the arc's centre is the segment's common power-diagram vertex (a, b)
// (Fig. 4, 10), written into "segments" with its h.
inline EditingScene segment_arc_scene(int n) {
  EditingScene result;
  result.plan = plan_grid_triangulation(n, 0, 0, 1, 1, 0.0, 1, GridDiagonals::Alternating);
  const double bulge = 0.35 / n, radius = (0.25 + bulge * bulge) / (2 * bulge);
  const Eigen::Vector2d center(0.5, bulge - radius);
  Scene& scene = result.scene;
  scene.vertices = Eigen::MatrixX3d::Zero(result.plan.V.rows(), 3);
  std::vector<int> segment;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const int v = y * (n + 1) + x;
      const double px = double(x) / n;
      const double arc = center.y() + std::sqrt(radius * radius - (px - 0.5) * (px - 0.5));
      const double lift = arc * std::max(0.0, 1.0 - double(y) / 3);  // fades out over three rows
      scene.vertices.row(v) << px, double(y) / n + lift, 0;
      const bool boundary = x == 0 || y == 0 || x == n || y == n;
      if (y == 0) segment.push_back(v);
      if (boundary && !(y == 0 && x > 0 && x < n)) scene.supports.push_back(v);
    }
  scene.weights = Eigen::VectorXd::Zero(result.plan.V.rows());
  const Eigen::Vector2d first = scene.vertices.row(segment.front()).head<2>().transpose();
  const double h = 0.5 * first.squaredNorm() - center.dot(first);
  BoundarySegment tuple;
  tuple.vertices = segment;
  tuple.a = center.x();
  tuple.b = center.y();
  tuple.h = h;
  scene.segments = std::vector<BoundarySegment>{tuple};
  scene.loads = Eigen::VectorXd::Constant(result.plan.V.rows(), 1.0 / (n * n));
  return result;
}

}  // namespace voussoir::test_support
