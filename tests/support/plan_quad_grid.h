#pragma once
// A form diagram for the best-fit tests: an n x n grid of unit squares, CCW
// quads, their edges, the border supported.

#include <Eigen/Core>
#include <vector>

namespace voussoir::test_support {

struct PlanQuadGrid {
  Eigen::MatrixX2d plan;                // (n + 1)^2 by 2, row y (n + 1) + x at (x, y)
  std::vector<std::vector<int>> faces;  // n^2 CCW quads
  Eigen::MatrixX2i edges;               // 2 n (n + 1) by 2
  std::vector<bool> supported;          // the border
};

inline PlanQuadGrid plan_quad_grid(int n) {
  PlanQuadGrid g;
  g.plan.resize((n + 1) * (n + 1), 2);
  std::vector<Eigen::Vector2i> edges;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const int v = y * (n + 1) + x;
      g.plan.row(v) << x, y;
      g.supported.push_back(x == 0 || y == 0 || x == n || y == n);
      if (x < n) edges.emplace_back(v, v + 1);
      if (y < n) edges.emplace_back(v, v + n + 1);
      if (x < n && y < n) g.faces.push_back({v, v + 1, v + n + 2, v + n + 1});
    }
  g.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) g.edges.row(static_cast<Eigen::Index>(e)) = edges[e].transpose();
  return g;
}

}  // namespace voussoir::test_support
