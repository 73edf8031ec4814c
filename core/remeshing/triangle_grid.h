#pragma once
// Point location in the dense plan mesh M (Panozzo et al. 2013 Sec. 4.2: the
// streamlines of the cross field are traced across M's triangles): a uniform
// grid of the triangles' bounding boxes, two cells per triangle, in
// compressed rows. It depends on M only, so it can be built before the field
// on M is solved (core/remeshing/field_aligned_quads.h).

#include "core/fields/plan_mesh.h"

#include <Eigen/Core>
#include <vector>

namespace voussoir {

class TriangleGrid {
 public:
  TriangleGrid() = default;
  // mesh: #V by 2 finite positions, #T >= 1 CCW triangles with indices in
  // range (CrossFieldSampler checks them first).
  explicit TriangleGrid(const PlanTriangleMesh& mesh);

  // The triangle of `mesh` (the one the grid was built on) containing p
  // (closed), or -1 when p is outside it.
  int locate(const PlanTriangleMesh& mesh, const Eigen::Vector2d& p) const;

  double diagonal() const { return diagonal_; }  // of M's bounding box

 private:
  Eigen::Vector2d lower_ = Eigen::Vector2d::Zero(), cell_size_ = Eigen::Vector2d::Ones();
  int columns_ = 1, rows_ = 1;
  Eigen::Vector2d box_cell_size_ = Eigen::Vector2d::Ones();  // the box test's cells (triangle_grid.cpp)
  int box_columns_ = 1, box_rows_ = 1;
  std::vector<int> cell_start_, cell_triangles_;  // CSR: triangles overlapping each cell
  double diagonal_ = 0;
};

}  // namespace voussoir
