#pragma once
// Vertical loads from a load density over vertex dual areas (Panozzo et al.
// 2013 Sec. 3: F_i = rho A_i with rho the material density times the
// thickness), measured in plan or on the surface, plus point loads.

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace voussoir {

enum class DualArea {
  Barycentric,  // a third of each incident triangle
  Voronoi,      // mixed Voronoi cells (Meyer et al. 2003): circumcentric where
                // no angle is obtuse, so loads vanish nowhere
};

enum class AreaMeasure { Plan, Surface };

// Dual-cell area of every vertex. Triangles by `kind`; a polygon of four or
// more corners gives each corner the cell bounded by the midpoints of its two
// edges and the corners' mean, whatever the kind (for a triangle that cell is
// the barycentric third), so quad loads vary smoothly with the geometry.
//   vertices: #V by 3 positions; with AreaMeasure::Plan only x, y are used
//   faces: polygons of vertex indices
//   returns #V areas (0 at vertices in no face)
Eigen::VectorXd vertex_dual_areas(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces,
                                  DualArea kind, AreaMeasure measure);

// F_i = density * area_i.
Eigen::VectorXd area_loads(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces,
                           double density, DualArea kind, AreaMeasure measure);

// Adds point loads given as (vertex, load) pairs.
void add_point_loads(Eigen::VectorXd& loads, const std::vector<std::pair<int, double>>& point_loads);

}  // namespace voussoir
