#include "core/blocks/polygon_triangulation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace voussoir {
namespace {

// Twice the signed area of triangle abc in the plane with coordinates (u, v).
double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Is p inside triangle abc or within a thousandth of its longest edge of
// it? A corner that nearly touches an ear's edge (a slightly non-planar
// polygon projects a 180-degree corner just off the line) blocks the ear, as
// clipping it would leave a sliver behind.
bool inside_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::Vector2d& c) {
  const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
  const double tolerance = 1e-3 * std::max({ab, bc, ca});
  return signed_area(a, b, p) >= -tolerance * ab && signed_area(b, c, p) >= -tolerance * bc &&
         signed_area(c, a, p) >= -tolerance * ca;
}

}  // namespace

std::vector<std::array<int, 3>> triangulate_polygon(const Eigen::MatrixX3d& points, const std::vector<int>& polygon) {
  const size_t n = polygon.size();
  std::vector<std::array<int, 3>> triangles;
  if (n < 3) return triangles;
  if (n == 3) return {{polygon[0], polygon[1], polygon[2]}};
  // Newell's normal: the polygon is counter-clockwise around it.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d a = points.row(polygon[k]).transpose(), b = points.row(polygon[(k + 1) % n]).transpose();
    normal += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                              (a.x() - b.x()) * (a.y() + b.y()));
  }
  std::vector<Eigen::Vector2d> plane(n);
  double scale = 0;
  if (normal.norm() > 0) {
    normal.normalize();
    const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
    for (size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d p = points.row(polygon[k]).transpose();
      plane[k] = {p.dot(u), p.dot(v)};
      scale = std::max(scale, (plane[k] - plane[0]).squaredNorm());
    }
  }
  const double degenerate = 1e-12 * scale;
  std::vector<size_t> left(n);
  for (size_t k = 0; k < n; ++k) left[k] = k;
  // Clip the best-shaped ear each time (largest area over squared
  // perimeter), so that near-collinear corners end up inside fat triangles
  // instead of in slivers.
  while (left.size() > 3 && scale > 0) {
    double best_shape = 0;
    size_t best = left.size();
    for (size_t i = 0; i < left.size(); ++i) {
      const size_t a = left[(i + left.size() - 1) % left.size()], b = left[i], c = left[(i + 1) % left.size()];
      const double area = signed_area(plane[a], plane[b], plane[c]);
      if (area <= degenerate) continue;  // reflex or 180 degrees
      bool empty = true;
      for (size_t k : left)
        if (k != a && k != b && k != c && inside_triangle(plane[k], plane[a], plane[b], plane[c])) empty = false;
      if (!empty) continue;
      const double perimeter = (plane[b] - plane[a]).norm() + (plane[c] - plane[b]).norm() + (plane[a] - plane[c]).norm();
      const double shape = area / (perimeter * perimeter);
      if (shape > best_shape) best_shape = shape, best = i;
    }
    if (best == left.size()) break;
    const size_t a = left[(best + left.size() - 1) % left.size()], b = left[best], c = left[(best + 1) % left.size()];
    triangles.push_back({polygon[a], polygon[b], polygon[c]});
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (left.size() == 3) {
    triangles.push_back({polygon[left[0]], polygon[left[1]], polygon[left[2]]});
    return triangles;
  }
  // No ear (degenerate polygon): a fan, which validation then reports.
  triangles.clear();
  for (size_t k = 1; k + 1 < n; ++k) triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
  return triangles;
}

}  // namespace voussoir
