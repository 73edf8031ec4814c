#include "core/power/locate_in_triangles.h"

#include <algorithm>
#include <cmath>

#include "core/cross2.h"

namespace voussoir {

std::vector<int> locate_in_triangles(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const std::vector<int>& points) {
  std::vector<int> found(points.size(), -1);
  if (points.empty() || F.rows() == 0) return found;
  const Eigen::Vector2d low = V.colwise().minCoeff().transpose(), high = V.colwise().maxCoeff().transpose();
  const int cells = std::max(1, static_cast<int>(std::sqrt(0.5 * static_cast<double>(F.rows()))));
  const Eigen::Vector2d size = (high - low).cwiseMax(1e-300) / cells;
  auto cell_x = [&](double x) { return std::clamp(static_cast<int>((x - low.x()) / size.x()), 0, cells - 1); };
  auto cell_y = [&](double y) { return std::clamp(static_cast<int>((y - low.y()) / size.y()), 0, cells - 1); };
  std::vector<int> start(static_cast<size_t>(cells) * cells + 1, 0);
  std::vector<int> entries;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> cursor;
    if (pass == 1) {
      for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
      entries.resize(static_cast<size_t>(start.back()));
      cursor.assign(start.begin(), start.end() - 1);
    }
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      double x0 = V(F(f, 0), 0), x1 = x0, y0 = V(F(f, 0), 1), y1 = y0;
      for (int c = 1; c < 3; ++c) {
        x0 = std::min(x0, V(F(f, c), 0)); x1 = std::max(x1, V(F(f, c), 0));
        y0 = std::min(y0, V(F(f, c), 1)); y1 = std::max(y1, V(F(f, c), 1));
      }
      for (int y = cell_y(y0); y <= cell_y(y1); ++y)
        for (int x = cell_x(x0); x <= cell_x(x1); ++x) {
          const size_t cell = static_cast<size_t>(y) * cells + x;
          if (pass == 0) ++start[cell + 1];
          else entries[static_cast<size_t>(cursor[cell]++)] = static_cast<int>(f);
        }
    }
  }
  for (size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector2d p = V.row(points[k]).transpose();
    const size_t cell = static_cast<size_t>(cell_y(p.y())) * cells + cell_x(p.x());
    double best = -1e300;
    for (int slot = start[cell]; slot < start[cell + 1]; ++slot) {
      const int f = entries[static_cast<size_t>(slot)];
      // Smallest barycentric coordinate: >= 0 inside; keep the best one (round-off on edges).
      const Eigen::Vector2d a = V.row(F(f, 0)).transpose(), b = V.row(F(f, 1)).transpose(), c = V.row(F(f, 2)).transpose();
      const double area = cross2(b - a, c - a);
      const double la = cross2(b - p, c - p) / area, lb = cross2(c - p, a - p) / area, lc = 1 - la - lb;
      const double worst = std::min({la, lb, lc});
      if (worst > best) { best = worst; found[k] = f; }
    }
    if (best < -1e-9) found[k] = -1;
  }
  return found;
}

}  // namespace voussoir
