#pragma once
// Test meshes for the blocks module: an n x m grid of quads over
// [0, n h] x [0, m h], lifted onto z = height(x, y), optionally supported
// along y = 0 and y = m h (a barrel vault with open edges x = 0, x = n h).

#include <functional>

#include "core/blocks/quad_surface_mesh.h"

namespace voussoir::test {

struct QuadGrid {
  QuadSurfaceMesh mesh;
  QuadMeshConnectivity connectivity;
  int n = 0, m = 0;
  int vertex(int i, int j) const { return i + (n + 1) * j; }
};

inline QuadGrid make_quad_grid(int n, int m, double h, const std::function<double(double, double)>& height,
                               bool supported_long_sides) {
  QuadGrid grid;
  grid.n = n;
  grid.m = m;
  Eigen::MatrixX3d points((n + 1) * (m + 1), 3);
  std::vector<bool> supported(points.rows(), false);
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = i * h, y = j * h;
      points.row(grid.vertex(i, j)) << x, y, height(x, y);
      supported[grid.vertex(i, j)] = supported_long_sides && (j == 0 || j == m);
    }
  std::vector<std::vector<int>> faces;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i)
      faces.push_back({grid.vertex(i, j), grid.vertex(i + 1, j), grid.vertex(i + 1, j + 1), grid.vertex(i, j + 1)});
  grid.connectivity = quad_mesh_connectivity(faces, static_cast<int>(points.rows()));
  grid.mesh = make_quad_surface_mesh(points, faces, supported, grid.connectivity);
  return grid;
}

// A barrel vault: parabolic arches across y, rise `rise` at y = m h / 2.
inline QuadGrid make_barrel_grid(int n, int m, double h, double rise) {
  const double width = m * h;
  return make_quad_grid(n, m, h, [=](double, double y) { return 4 * rise * y * (width - y) / (width * width); },
                        true);
}

// #E by 3: the same unit direction at every edge.
inline Eigen::MatrixX3d constant_edge_field(const QuadMeshConnectivity& c, const Eigen::Vector3d& direction) {
  Eigen::MatrixX3d field(c.num_edges(), 3);
  for (int e = 0; e < c.num_edges(); ++e) field.row(e) = direction.normalized().transpose();
  return field;
}

}  // namespace voussoir::test
