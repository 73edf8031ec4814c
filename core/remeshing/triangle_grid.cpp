#include "core/remeshing/triangle_grid.h"

#include "core/cross2.h"

#include <algorithm>
#include <cmath>

namespace voussoir {

TriangleGrid::TriangleGrid(const PlanTriangleMesh& mesh) {
  const Eigen::Index nt = mesh.triangles.rows();
  lower_ = mesh.vertices.colwise().minCoeff().transpose();
  const Eigen::Vector2d upper = mesh.vertices.colwise().maxCoeff().transpose();
  const Eigen::Vector2d extent = (upper - lower_).cwiseMax(1e-300);
  diagonal_ = extent.norm();
  // Whether p is in the box: tested with the cells of the grid of two
  // triangles per cell that this grid was first, p's position rounded in
  // them, so that points at the box's edge are refused as they were (a
  // compatibility test: the outputs stay those of the coarser grid).
  const double box_cell = std::sqrt(extent.x() * extent.y() / std::max<double>(1, nt / 2.0));
  box_columns_ = std::clamp(static_cast<int>(extent.x() / box_cell) + 1, 1, 4096);
  box_rows_ = std::clamp(static_cast<int>(extent.y() / box_cell) + 1, 1, 4096);
  box_cell_size_ = Eigen::Vector2d(extent.x() / box_columns_, extent.y() / box_rows_).cwiseMax(1e-300);
  // Two cells per triangle (a cell lists half as many triangles as there),
  // since the streamlines ask for two points per step. locate gives the
  // smallest index of p's cell's triangles whose closed test passes: the
  // same triangle at any cell size except at points within round-off
  // outside a triangle's box, where the closed test can still pass (one ulp
  // left of a leftmost corner passes for about one triangle in eight).
  const double cell = std::sqrt(extent.x() * extent.y() / std::max<double>(1, 2.0 * nt));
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

int TriangleGrid::locate(const PlanTriangleMesh& mesh, const Eigen::Vector2d& p) const {
  const double bx = (p.x() - lower_.x()) / box_cell_size_.x(), by = (p.y() - lower_.y()) / box_cell_size_.y();
  if (!(bx >= 0 && by >= 0 && bx <= box_columns_ && by <= box_rows_)) return -1;
  const double fx = (p.x() - lower_.x()) / cell_size_.x(), fy = (p.y() - lower_.y()) / cell_size_.y();
  const int i = std::min(static_cast<int>(fx), columns_ - 1), j = std::min(static_cast<int>(fy), rows_ - 1);
  const int cell = j * columns_ + i;
  for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
    const int t = cell_triangles_[k];
    const Eigen::Vector2d a = mesh.vertices.row(mesh.triangles(t, 0));
    const Eigen::Vector2d b = mesh.vertices.row(mesh.triangles(t, 1));
    const Eigen::Vector2d c = mesh.vertices.row(mesh.triangles(t, 2));
    if (cross2(b - a, p - a) >= 0 && cross2(c - b, p - b) >= 0 && cross2(a - c, p - c) >= 0) return t;
  }
  return -1;
}

}  // namespace voussoir
