#pragma once
// Vertex normals of S for the extrusion of blocks at folds (Panozzo et al.
// 2013 Sec. 6: "each cell is extruded ... along the positive and negative
// vertex normal directions"). Where the fitted surface folds (the steps of
// Stairs (t)), the area-weighted vertex normal can be more than 90 degrees
// off a cap triangle at the vertex (102 degrees on the 500-vertex force-flow
// fit of Stairs (t)); the extrados then dips below that triangle and the two
// caps cross at any thickness. There the normal is replaced by the axis of
// the smallest cone holding the normals of the cap triangles at the vertex:
// the direction whose largest angle to them is smallest (55 degrees at that
// vertex). Elsewhere the area-weighted normal is kept.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

// Inputs:
//   points        #V by 3 positions of Q on S
//   faces         polygons, consistently oriented (normals up)
//   normals       #V by 3 unit area-weighted vertex normals
//   fold_degrees  a vertex is a fold when its normal is more than this off
//                 the normal of one of its cap triangles (the triangles of
//                 triangulate_polygon, as the caps are split)
// Output: #V by 3 unit normals, those of fold vertices replaced by the cone
// axis when its largest angle is smaller.
Eigen::MatrixX3d fold_vertex_normals(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                     const Eigen::MatrixX3d& normals, double fold_degrees = 60);

// The unit direction whose smallest dot product with the unit vectors
// `directions` is largest (the axis of their smallest enclosing cone), by
// trying every cone defined by one, two or three of them; `start` when none
// does better. Output: the axis; `worst_dot` its smallest dot product.
Eigen::Vector3d smallest_cone_axis(const std::vector<Eigen::Vector3d>& directions, const Eigen::Vector3d& start,
                                   double& worst_dot);

}  // namespace voussoir
