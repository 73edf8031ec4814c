#include "core/blocks/polygon_triangulation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace voussoir {
namespace {

// Newell's normal: the polygon is counter-clockwise around it.
Eigen::Vector3d newell_normal(const Eigen::MatrixX3d& points, const std::vector<int>& polygon) {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  const size_t n = polygon.size();
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d a = points.row(polygon[k]).transpose(), b = points.row(polygon[(k + 1) % n]).transpose();
    normal += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                              (a.x() - b.x()) * (a.y() + b.y()));
  }
  return normal;
}

std::vector<std::array<int, 3>> fan(const std::vector<int>& polygon) {
  std::vector<std::array<int, 3>> triangles;
  for (size_t k = 1; k + 1 < polygon.size(); ++k) triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
  return triangles;
}

}  // namespace

double triangle_shape_in_plane(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                               const Eigen::Vector3d& normal) {
  const auto flat = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(normal) * normal); };
  const Eigen::Vector3d ab = flat(b - a), bc = flat(c - b), ca = flat(a - c);
  const double perimeter = ab.norm() + bc.norm() + ca.norm();
  if (!(perimeter > 0)) return 0;
  return ab.cross(-ca).dot(normal) / (perimeter * perimeter);
}

double triangulated_area(const Eigen::MatrixX3d& points, const std::vector<int>& polygon) {
  double area = 0;
  for (const auto& t : triangulate_polygon(points, polygon))
    area += 0.5 * (points.row(t[1]) - points.row(t[0])).cross(points.row(t[2]) - points.row(t[0])).norm();
  return area;
}

std::vector<std::array<int, 3>> triangulate_polygon(const Eigen::MatrixX3d& points, const std::vector<int>& polygon) {
  const int n = static_cast<int>(polygon.size());
  if (n < 3) return {};
  if (n == 3) return {{polygon[0], polygon[1], polygon[2]}};
  Eigen::Vector3d normal = newell_normal(points, polygon);
  if (!(normal.norm() > 0)) return fan(polygon);
  normal.normalize();
  const auto corner = [&](int k) { return Eigen::Vector3d(points.row(polygon[k]).transpose()); };
  // best[i][j]: the largest worst shape over triangulations of the
  // sub-polygon i, i+1, .., j (closed by the diagonal j-i); apex[i][j] the
  // third corner of the triangle on i-j in it.
  const double none = -std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> best(n, std::vector<double>(n, none));
  std::vector<std::vector<int>> apex(n, std::vector<int>(n, -1));
  for (int i = 0; i + 1 < n; ++i) best[i][i + 1] = std::numeric_limits<double>::infinity();
  for (int length = 2; length < n; ++length)
    for (int i = 0; i + length < n; ++i) {
      const int j = i + length;
      for (int k = i + 1; k < j; ++k) {
        const double shape = std::min({best[i][k], best[k][j], triangle_shape_in_plane(corner(i), corner(k), corner(j), normal)});
        if (shape > best[i][j]) best[i][j] = shape, apex[i][j] = k;
      }
    }
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::pair<int, int>> stack = {{0, n - 1}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j - i < 2) continue;
    const int k = apex[i][j];
    triangles.push_back({polygon[i], polygon[k], polygon[j]});
    stack.push_back({i, k});
    stack.push_back({k, j});
  }
  return triangles;
}

}  // namespace voussoir
