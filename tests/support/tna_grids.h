#pragma once
// Test scenes for the TNA steps: COMPAS TNA's FormDiagram.create_ortho (an
// n x n grid of quads over [0, span]^2, 0-based row-major vertices), or the
// same grid with every quad split on its diagonal from (i, j) to (i+1, j+1),
// supported at the four corners or along the whole boundary; loads 0 and
// force densities 1.

#include "core/network.h"
#include "core/scene.h"

namespace voussoir::test_support {

enum class GridSupports { Corners, Boundary };

inline Scene ortho_grid_scene(int n, double span, bool triangulated, GridSupports supports) {
  Scene scene;
  const int side = n + 1;
  scene.vertices.resize(side * side, 3);
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) scene.vertices.row(j * side + i) << span * i / n, span * j / n, 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * side + i, b = a + 1, c = a + side + 1, d = a + side;
      if (triangulated) {
        scene.faces.push_back({a, b, c});
        scene.faces.push_back({a, c, d});
      } else {
        scene.faces.push_back({a, b, c, d});
      }
    }
  scene.edges = edges_from_faces(scene.faces);
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const bool corner = (i == 0 || i == n) && (j == 0 || j == n);
      const bool boundary = i == 0 || i == n || j == 0 || j == n;
      if (supports == GridSupports::Corners ? corner : boundary) scene.supports.push_back(j * side + i);
    }
  scene.loads = Eigen::VectorXd::Zero(scene.num_vertices());
  scene.force_densities = Eigen::VectorXd::Ones(scene.num_edges());
  return scene;
}

// The self-weight tests' grid: 10 x 10 quads over [0, 10]^2 held along the
// boundary, q = 2, fixed loads 0.05 + 0.01 x and thickness 0.3 + 0.1 x + 0.02 y.
inline Scene thick_grid_scene() {
  Scene scene = ortho_grid_scene(10, 10, false, GridSupports::Boundary);
  scene.force_densities.setConstant(2);
  scene.thickness.resize(scene.num_vertices());
  for (int v = 0; v < scene.num_vertices(); ++v) {
    scene.loads(v) = 0.05 + 0.01 * scene.vertices(v, 0);
    scene.thickness(v) = 0.3 + 0.1 * scene.vertices(v, 0) + 0.02 * scene.vertices(v, 1);
  }
  return scene;
}

}  // namespace voussoir::test_support
