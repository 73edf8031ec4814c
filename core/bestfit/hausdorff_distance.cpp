#include "core/bestfit/hausdorff_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace voussoir {
namespace {

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

class NearestTriangle {
 public:
  explicit NearestTriangle(const TriangleMesh& mesh) : mesh_(mesh) {
    lower_ = mesh.vertices.leftCols<2>().colwise().minCoeff().transpose();
    upper_ = mesh.vertices.leftCols<2>().colwise().maxCoeff().transpose();
    const double extent = std::max((upper_ - lower_).maxCoeff(), 1e-12);
    const int side = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(mesh.triangles.rows()) / 2)));
    cell_ = extent / side * 1.000001;
    columns_ = static_cast<int>((upper_.x() - lower_.x()) / cell_) + 1;
    rows_ = static_cast<int>((upper_.y() - lower_.y()) / cell_) + 1;
    cells_.assign(static_cast<size_t>(columns_ * rows_), {});
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
      Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d p = mesh.vertices.row(mesh.triangles(t, k)).head<2>().transpose();
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      for (int r = row(lo.y()); r <= row(hi.y()); ++r)
        for (int c = column(lo.x()); c <= column(hi.x()); ++c) cells_[static_cast<size_t>(r * columns_ + c)].push_back(static_cast<int>(t));
    }
    visited_.assign(static_cast<size_t>(mesh.triangles.rows()), -1);
  }

  double distance(const Eigen::Vector3d& p) {
    ++query_;
    double best = std::numeric_limits<double>::infinity();
    const int c0 = column(p.x()), r0 = row(p.y());
    // Plan distance from p to the cells outside the ring: ring * cell, at least
    // the distance to the grid's box when p lies outside it.
    const double outside = std::max({lower_.x() - p.x(), p.x() - upper_.x(), lower_.y() - p.y(), p.y() - upper_.y(), 0.0});
    for (int ring = 0; ring <= std::max(columns_, rows_); ++ring) {
      const double ring_distance = (ring - 1) * cell_;  // plan gap to cells beyond this ring
      if (ring > 0 && std::max(ring_distance, outside) > best) break;
      for (int r = r0 - ring; r <= r0 + ring; ++r)
        for (int c = c0 - ring; c <= c0 + ring; ++c) {
          if (std::max(std::abs(r - r0), std::abs(c - c0)) != ring) continue;
          if (r < 0 || c < 0 || r >= rows_ || c >= columns_) continue;
          for (int t : cells_[static_cast<size_t>(r * columns_ + c)]) {
            if (visited_[t] == query_) continue;
            visited_[t] = query_;
            const Eigen::Vector3d a = mesh_.vertices.row(mesh_.triangles(t, 0)).transpose();
            const Eigen::Vector3d b = mesh_.vertices.row(mesh_.triangles(t, 1)).transpose();
            const Eigen::Vector3d c3 = mesh_.vertices.row(mesh_.triangles(t, 2)).transpose();
            best = std::min(best, (p - closest_on_triangle(p, a, b, c3)).norm());
          }
        }
    }
    return best;
  }

 private:
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - lower_.x()) / cell_)), 0, columns_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - lower_.y()) / cell_)), 0, rows_ - 1); }
  const TriangleMesh& mesh_;
  Eigen::Vector2d lower_, upper_;
  double cell_ = 1;
  int columns_ = 1, rows_ = 1;
  std::vector<std::vector<int>> cells_;
  std::vector<long> visited_;
  long query_ = 0;
};

double one_sided(const TriangleMesh& from, const TriangleMesh& to, double spacing) {
  NearestTriangle nearest(to);
  double worst = 0;
  for (Eigen::Index t = 0; t < from.triangles.rows(); ++t) {
    const Eigen::Vector3d a = from.vertices.row(from.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = from.vertices.row(from.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = from.vertices.row(from.triangles(t, 2)).transpose();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int k = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 0; i <= k; ++i)
      for (int j = 0; i + j <= k; ++j) {
        const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / k) + (c - a) * (static_cast<double>(j) / k);
        worst = std::max(worst, nearest.distance(p));
      }
  }
  return worst;
}

}  // namespace

TriangleMesh triangle_mesh(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces) {
  TriangleMesh mesh;
  mesh.vertices = vertices;
  std::vector<Eigen::Vector3i> corners;
  for (const auto& face : faces)
    for (size_t k = 1; k + 1 < face.size(); ++k) corners.emplace_back(face[0], face[k], face[k + 1]);
  mesh.triangles.resize(static_cast<Eigen::Index>(corners.size()), 3);
  for (size_t t = 0; t < corners.size(); ++t) mesh.triangles.row(static_cast<Eigen::Index>(t)) = corners[t].transpose();
  return mesh;
}

double bounding_box_diagonal(const TriangleMesh& mesh) {
  if (mesh.vertices.rows() == 0) return 0;
  return (mesh.vertices.colwise().maxCoeff() - mesh.vertices.colwise().minCoeff()).norm();
}

double hausdorff_distance(const TriangleMesh& first, const TriangleMesh& second, double spacing) {
  if (first.triangles.rows() == 0 || second.triangles.rows() == 0) return std::numeric_limits<double>::infinity();
  if (!(spacing > 0)) spacing = std::max(bounding_box_diagonal(first), bounding_box_diagonal(second)) / 400;
  return std::max(one_sided(first, second, spacing), one_sided(second, first, spacing));
}

}  // namespace voussoir
