#include "core/power/hidden_vertex_heights.h"

#include "core/cross2.h"
#include "core/power/locate_in_triangles.h"

namespace voussoir {

void set_hidden_vertex_heights(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const std::vector<int>& hidden,
                               const std::vector<int>& containing, const std::vector<bool>& supported,
                               Eigen::VectorXd& heights) {
  auto given = [&](size_t k) { return k < containing.size() ? containing[k] : -1; };
  std::vector<int> unknown;
  for (size_t k = 0; k < hidden.size(); ++k)
    if (given(k) < 0) unknown.push_back(hidden[k]);
  const std::vector<int> located = locate_in_triangles(V, F, unknown);
  for (size_t k = 0, u = 0; k < hidden.size(); ++k) {
    const int v = hidden[k];
    const int f = given(k) >= 0 ? given(k) : located[u++];
    if (supported[static_cast<size_t>(v)]) continue;
    if (f < 0) {
      heights(v) = 0;  // outside every triangle (overlapping input): no height, kept finite
      continue;
    }
    const Eigen::Vector2d p = V.row(v).transpose(), a = V.row(F(f, 0)).transpose(), b = V.row(F(f, 1)).transpose(),
                          c = V.row(F(f, 2)).transpose();
    const double area = cross2(b - a, c - a);
    const double la = cross2(b - p, c - p) / area, lb = cross2(c - p, a - p) / area, lc = 1 - la - lb;
    heights(v) = la * heights(F(f, 0)) + lb * heights(F(f, 1)) + lc * heights(F(f, 2));
  }
}

}  // namespace voussoir
