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

}  // namespace voussoir::test_support
