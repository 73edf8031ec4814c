#include "core/remeshing/cross_field_sampler.h"

#include "core/cross2.h"
#include "core/remeshing/triangle_grid.h"
#include "core/input_error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace voussoir {

namespace {


// Barycentric coordinates of p in triangle (a, b, c).
Eigen::Vector3d barycentric(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                            const Eigen::Vector2d& c) {
  const double area = cross2(b - a, c - a);
  const double wa = cross2(b - p, c - p) / area;
  const double wb = cross2(c - p, a - p) / area;
  return {wa, wb, 1.0 - wa - wb};
}

}  // namespace

CrossFieldSamplerMesh cross_field_sampler_mesh(const PlanTriangleMesh& mesh) {
  CrossFieldSamplerMesh made;
  made.corner_angles.resize(mesh.triangles.rows(), 3);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d p = mesh.vertices.row(mesh.triangles(t, k));
      const Eigen::Vector2d a = mesh.vertices.row(mesh.triangles(t, (k + 1) % 3)).transpose() - p;
      const Eigen::Vector2d b = mesh.vertices.row(mesh.triangles(t, (k + 2) % 3)).transpose() - p;
      made.corner_angles(t, k) = std::atan2(std::abs(cross2(a, b)), a.dot(b));
    }
  made.grid = TriangleGrid(mesh);
  return made;
}

CrossFieldSampler::CrossFieldSampler(const PlanTriangleMesh& mesh, const Eigen::VectorXd& angles,
                                     std::optional<CrossFieldSamplerMesh> made)
    : mesh_(mesh), angles_(angles) {
  const Eigen::Index nv = mesh.vertices.rows(), nt = mesh.triangles.rows();
  if (nt == 0 || nv < 3)
    throw InputError("plan mesh", "triangles", "the mesh is empty", "pass a triangulated plan domain");
  if (angles.size() != nt)
    throw InputError("cross field", "angles", "has " + std::to_string(angles.size()) + " angles for " +
                     std::to_string(nt) + " triangles", "give one representative angle per triangle");
  for (Eigen::Index v = 0; v < nv; ++v)
    if (!mesh.vertices.row(v).allFinite())
      throw InputError("plan mesh", "vertices[" + std::to_string(v) + "]", "is not finite", "give finite plan positions");
  for (Eigen::Index t = 0; t < nt; ++t)
    if (!std::isfinite(angles[t]))
      throw InputError("cross field", "angles[" + std::to_string(t) + "]", "is not finite",
                       "give a finite angle in radians");
  check_triangle_vertex_indices(mesh);
  if (!made) made = cross_field_sampler_mesh(mesh);
  // Per-vertex 4-fold vectors, weighted by the corner angle.
  vertex_vectors_ = Eigen::MatrixX2d::Zero(nv, 2);
  for (Eigen::Index t = 0; t < nt; ++t) {
    const Eigen::Vector2d u(std::cos(4 * angles[t]), std::sin(4 * angles[t]));
    for (int k = 0; k < 3; ++k) vertex_vectors_.row(mesh.triangles(t, k)) += made->corner_angles(t, k) * u.transpose();
  }
  grid_ = std::move(made->grid);
}

int CrossFieldSampler::locate(const Eigen::Vector2d& p) const { return grid_.locate(mesh_, p); }

double CrossFieldSampler::angle(const Eigen::Vector2d& p, int t) const {
  const Eigen::Vector3d w = barycentric(p, mesh_.vertices.row(mesh_.triangles(t, 0)),
                                        mesh_.vertices.row(mesh_.triangles(t, 1)),
                                        mesh_.vertices.row(mesh_.triangles(t, 2)));
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) u += w[k] * vertex_vectors_.row(mesh_.triangles(t, k)).transpose();
  // At a singular vertex the averaged vectors cancel: keep the triangle's own cross.
  if (u.norm() < 1e-6) return angles_[t];
  return std::atan2(u.y(), u.x()) / 4;
}

Eigen::Vector2d CrossFieldSampler::direction(const Eigen::Vector2d& p, int t, const Eigen::Vector2d& near) const {
  const double theta = angle(p, t);
  const Eigen::Vector2d a(std::cos(theta), std::sin(theta)), b(-a.y(), a.x());
  const double da = a.dot(near), db = b.dot(near);
  if (std::abs(da) >= std::abs(db)) return da >= 0 ? a : Eigen::Vector2d(-a);
  return db >= 0 ? b : Eigen::Vector2d(-b);
}

}  // namespace voussoir
