#pragma once
// Geometry of one block of a BlockAssembly (core/scene_fields.h): volume and
// centroid of its closed polyhedron, the plane frame of an interface polygon.
// Used to build test assemblies and to check input before the rigid-block LP
// (rigid_block_equilibrium.h) and the simulation (rigid_body_simulation.h).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/scene_fields.h"

namespace voussoir {

// Volume and centroid of a closed polyhedron by the divergence theorem
// (faces fan-triangulated from their first corner).
// Inputs:
//   points  #P by 3 list of positions
//   faces   polygons (rows of points), outward oriented
// Outputs:
//   volume    signed volume (negative when the faces point inward)
//   centroid  3 centroid (zero when the volume is zero)
void polyhedron_volume_centroid(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                double& volume, Eigen::Vector3d& centroid);

// Newell's normal of a polygon: its direction is the polygon's normal
// (counter-clockwise seen from its tip), its length twice the area.
// Inputs:
//   points   #P by 3 list of positions
//   polygon  corners (rows of points)
Eigen::Vector3d polygon_area_vector(const Eigen::MatrixX3d& points, const std::vector<int>& polygon);

// The axis-aligned box of a block's corners: 3 by 2 (min, max columns).
Eigen::Matrix<double, 3, 2> block_bounds(const BlockAssembly& assembly, int block);

}  // namespace voussoir
