#include "core/remeshing/cross_field_sampler.h"

#include "core/cross2.h"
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

CrossFieldSampler::CrossFieldSampler(const PlanTriangleMesh& mesh, const Eigen::VectorXd& angles)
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
  for (Eigen::Index t = 0; t < nt; ++t) {
    if (!std::isfinite(angles[t]))
      throw InputError("cross field", "angles[" + std::to_string(t) + "]", "is not finite",
                       "give a finite angle in radians");
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles(t, k) < 0 || mesh.triangles(t, k) >= nv)
        throw InputError("plan mesh", "triangles[" + std::to_string(t) + "]", "refers to a vertex out of range",
                         "use vertex indices in [0, #V)");
  }
  // Per-vertex 4-fold vectors, weighted by the corner angle.
  vertex_vectors_ = Eigen::MatrixX2d::Zero(nv, 2);
  for (Eigen::Index t = 0; t < nt; ++t) {
    const Eigen::Vector2d u(std::cos(4 * angles[t]), std::sin(4 * angles[t]));
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d p = mesh.vertices.row(mesh.triangles(t, k));
      const Eigen::Vector2d a = mesh.vertices.row(mesh.triangles(t, (k + 1) % 3)).transpose() - p;
      const Eigen::Vector2d b = mesh.vertices.row(mesh.triangles(t, (k + 2) % 3)).transpose() - p;
      const double corner = std::atan2(std::abs(cross2(a, b)), a.dot(b));
      vertex_vectors_.row(mesh.triangles(t, k)) += corner * u.transpose();
    }
  }
  // Uniform grid of triangle bounding boxes, about two triangles per cell.
  lower_ = mesh.vertices.colwise().minCoeff().transpose();
  const Eigen::Vector2d upper = mesh.vertices.colwise().maxCoeff().transpose();
  const Eigen::Vector2d extent = (upper - lower_).cwiseMax(1e-300);
  diagonal_ = extent.norm();
  const double cell = std::sqrt(extent.x() * extent.y() / std::max<double>(1, nt / 2.0));
  columns_ = std::clamp(static_cast<int>(extent.x() / cell) + 1, 1, 4096);
  rows_ = std::clamp(static_cast<int>(extent.y() / cell) + 1, 1, 4096);
  cell_size_ = Eigen::Vector2d(extent.x() / columns_, extent.y() / rows_).cwiseMax(1e-300);
  // Counting sort of (cell, triangle) pairs into CSR, in two passes.
  cell_start_.assign(static_cast<size_t>(columns_) * rows_ + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
      cell_triangles_.resize(cell_start_.back());
      fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    }
    for (Eigen::Index t = 0; t < nt; ++t) {
      Eigen::Vector2d lo = mesh.vertices.row(mesh.triangles(t, 0)), hi = lo;
      for (int k = 1; k < 3; ++k) {
        lo = lo.cwiseMin(mesh.vertices.row(mesh.triangles(t, k)).transpose());
        hi = hi.cwiseMax(mesh.vertices.row(mesh.triangles(t, k)).transpose());
      }
      const int i0 = std::clamp(static_cast<int>((lo.x() - lower_.x()) / cell_size_.x()), 0, columns_ - 1);
      const int i1 = std::clamp(static_cast<int>((hi.x() - lower_.x()) / cell_size_.x()), 0, columns_ - 1);
      const int j0 = std::clamp(static_cast<int>((lo.y() - lower_.y()) / cell_size_.y()), 0, rows_ - 1);
      const int j1 = std::clamp(static_cast<int>((hi.y() - lower_.y()) / cell_size_.y()), 0, rows_ - 1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const int cell = j * columns_ + i;
          if (pass == 0) ++cell_start_[cell + 1];
          else cell_triangles_[fill[cell]++] = static_cast<int>(t);
        }
    }
  }
}

int CrossFieldSampler::locate(const Eigen::Vector2d& p) const {
  const double fx = (p.x() - lower_.x()) / cell_size_.x(), fy = (p.y() - lower_.y()) / cell_size_.y();
  if (!(fx >= 0 && fy >= 0 && fx <= columns_ && fy <= rows_)) return -1;
  const int i = std::min(static_cast<int>(fx), columns_ - 1), j = std::min(static_cast<int>(fy), rows_ - 1);
  const int cell = j * columns_ + i;
  for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
    const int t = cell_triangles_[k];
    const Eigen::Vector2d a = mesh_.vertices.row(mesh_.triangles(t, 0));
    const Eigen::Vector2d b = mesh_.vertices.row(mesh_.triangles(t, 1));
    const Eigen::Vector2d c = mesh_.vertices.row(mesh_.triangles(t, 2));
    if (cross2(b - a, p - a) >= 0 && cross2(c - b, p - b) >= 0 && cross2(a - c, p - c) >= 0) return t;
  }
  return -1;
}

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
