#pragma once
// Test meshes: jittered triangular lattices filling a big triangle or a
// hexagon, and square grids split along random diagonals; all triangles
// counter-clockwise, deterministic for a given random engine. Shared by the
// power-diagram tests.

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "tests/support/random_point.h"

namespace voussoir::test_support {

struct PlanMesh {
  Eigen::MatrixX2d V;             // #V by 2 plan positions
  Eigen::MatrixX3i F;             // #F by 3 CCW triangles
  std::vector<bool> on_boundary;  // #V flags
  std::vector<int> corners;       // the three corners of a triangle domain (empty for a hexagon)
};

enum class Domain { Triangle, Hexagon };

// Triangular lattice (spacing `scale`) filling a big triangle of side n or a
// hexagon of n rings; interior vertices jittered by up to `jitter` spacings.
inline PlanMesh lattice(Domain domain, int n, double scale, double jitter, std::mt19937& random) {
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  auto inside = [&](int i, int j) {
    if (domain == Domain::Triangle) return i >= 0 && j >= 0 && i + j <= n;
    return std::abs(i) <= n && std::abs(j) <= n && std::abs(i + j) <= n;
  };
  auto boundary = [&](int i, int j) {
    if (domain == Domain::Triangle) return i == 0 || j == 0 || i + j == n;
    return std::abs(i) == n || std::abs(j) == n || std::abs(i + j) == n;
  };
  std::map<std::pair<int, int>, int> index;
  std::vector<Eigen::Vector2d> points;
  PlanMesh mesh;
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      if (!inside(i, j)) continue;
      const bool on_boundary = boundary(i, j);
      Eigen::Vector2d p(i + 0.5 * j, std::sqrt(3.0) / 2 * j);
      if (!on_boundary) p += random_point(offset, random);
      index[{i, j}] = static_cast<int>(points.size());
      points.push_back(scale * p);
      mesh.on_boundary.push_back(on_boundary);
    }
  if (domain == Domain::Triangle) mesh.corners = {index[{0, 0}], index[{n, 0}], index[{0, n}]};
  std::vector<Eigen::Vector3i> triangles;
  for (int j = -n - 1; j <= n; ++j)
    for (int i = -n - 1; i <= n; ++i) {
      if (inside(i, j) && inside(i + 1, j) && inside(i, j + 1))
        triangles.emplace_back(index[{i, j}], index[{i + 1, j}], index[{i, j + 1}]);
      if (inside(i + 1, j) && inside(i + 1, j + 1) && inside(i, j + 1))
        triangles.emplace_back(index[{i + 1, j}], index[{i + 1, j + 1}], index[{i, j + 1}]);
    }
  mesh.V.resize(static_cast<Eigen::Index>(points.size()), 2);
  for (size_t k = 0; k < points.size(); ++k) mesh.V.row(static_cast<Eigen::Index>(k)) = points[k].transpose();
  mesh.F.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t k = 0; k < triangles.size(); ++k) mesh.F.row(static_cast<Eigen::Index>(k)) = triangles[k].transpose();
  return mesh;
}

// n x n squares on [0, scale]^2, each split along a random diagonal; interior
// vertices jittered by up to `jitter` cells (no random numbers are drawn for
// offsets when jitter is 0, so an unjittered grid of integer spacing is exact:
// with equal weights every diagonal then has Hodge star exactly 0).
inline PlanMesh square_grid(int n, double scale, double jitter, std::mt19937& random) {
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  std::bernoulli_distribution flip(0.5);
  PlanMesh mesh;
  mesh.V.resize((n + 1) * (n + 1), 2);
  const double h = scale / n;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const bool interior = x > 0 && y > 0 && x < n && y < n;
      const double dx = interior && jitter > 0 ? offset(random) : 0.0;
      const double dy = interior && jitter > 0 ? offset(random) : 0.0;
      mesh.V.row(y * (n + 1) + x) << h * (x + dx), h * (y + dy);
      mesh.on_boundary.push_back(!interior);
    }
  mesh.F.resize(2 * n * n, 3);
  int f = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 2, d = a + n + 1;
      if (flip(random)) {
        mesh.F.row(f++) << a, b, c;
        mesh.F.row(f++) << a, c, d;
      } else {
        mesh.F.row(f++) << a, b, d;
        mesh.F.row(f++) << b, c, d;
      }
    }
  return mesh;
}

}  // namespace voussoir::test_support
