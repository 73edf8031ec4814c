#include "core/bestfit/sample_target_surface.h"

#include <algorithm>

namespace voussoir {

TriangleMesh sample_target_surface(const HeightTarget& target, const Eigen::MatrixX2d& plan,
                                   const std::vector<std::vector<int>>& faces, int subdivisions) {
  const int k = std::max(1, subdivisions);
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> triangles;
  for (const auto& face : faces)
    for (size_t corner = 1; corner + 1 < face.size(); ++corner) {
      const Eigen::Vector2d a = plan.row(face[0]).transpose(), b = plan.row(face[corner]).transpose(),
                            c = plan.row(face[corner + 1]).transpose();
      const int base = static_cast<int>(points.size());
      auto index = [&](int i, int j) { return base + i * (k + 1) - i * (i - 1) / 2 + j; };
      for (int i = 0; i <= k; ++i)
        for (int j = 0; i + j <= k; ++j) {
          const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / k) + (c - a) * (static_cast<double>(j) / k);
          points.emplace_back(p.x(), p.y(), target.height(p.x(), p.y()));
        }
      for (int i = 0; i < k; ++i)
        for (int j = 0; i + j < k; ++j) {
          triangles.emplace_back(index(i, j), index(i + 1, j), index(i, j + 1));
          if (i + j + 1 < k) triangles.emplace_back(index(i + 1, j), index(i + 1, j + 1), index(i, j + 1));
        }
    }
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t v = 0; v < points.size(); ++v) mesh.vertices.row(static_cast<Eigen::Index>(v)) = points[v].transpose();
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t t = 0; t < triangles.size(); ++t) mesh.triangles.row(static_cast<Eigen::Index>(t)) = triangles[t].transpose();
  return mesh;
}

}  // namespace voussoir
