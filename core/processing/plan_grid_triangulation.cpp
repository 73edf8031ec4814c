#include "core/processing/plan_grid_triangulation.h"

#include <random>
#include <vector>

namespace voussoir {

PlanTriangulation plan_grid_triangulation(int n, double x0, double y0, double x1, double y1, double jitter,
                                          unsigned seed, GridDiagonals diagonals) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  std::bernoulli_distribution coin(0.5);
  PlanTriangulation mesh;
  mesh.V.resize((n + 1) * (n + 1), 2);
  const double hx = (x1 - x0) / n, hy = (y1 - y0) / n;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const bool interior = x > 0 && y > 0 && x < n && y < n;
      const double dx = interior ? offset(random) : 0, dy = interior ? offset(random) : 0;
      mesh.V.row(y * (n + 1) + x) << x0 + hx * (x + dx), y0 + hy * (y + dy);
    }
  mesh.F.resize(2 * n * n, 3);
  int f = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 2, d = a + n + 1;
      const bool main_diagonal = diagonals == GridDiagonals::Random        ? coin(random)
                                 : diagonals == GridDiagonals::Alternating ? ((x + y) % 2 == 0)
                                                                           : true;
      if (main_diagonal) {
        mesh.F.row(f++) << a, b, c;
        mesh.F.row(f++) << a, c, d;
      } else {
        mesh.F.row(f++) << a, b, d;
        mesh.F.row(f++) << b, c, d;
      }
    }
  return mesh;
}

std::vector<bool> plan_grid_boundary(int n) {
  std::vector<bool> boundary(static_cast<size_t>((n + 1) * (n + 1)), false);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) boundary[y * (n + 1) + x] = x == 0 || y == 0 || x == n || y == n;
  return boundary;
}

}  // namespace voussoir
