#pragma once
// Geometry of one block of a BlockAssembly (core/scene_fields.h): volume and
// centroid of its closed polyhedron, the plane frame of an interface polygon.
// Used to build test assemblies and to check input before the rigid-block LP
// (rigid_block_equilibrium.h) and the simulation (rigid_body_simulation.h).

#include "core/blocks/extrude_blocks.h"
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/scene_fields.h"

namespace voussoir {

// polyhedron_volume_centroid: core/blocks/extrude_blocks.h (one implementation).

// Newell's normal of a polygon: its direction is the polygon's normal
// (counter-clockwise seen from its tip), its length twice the area.
// Inputs:
//   points   #P by 3 list of positions
//   polygon  corners (rows of points)
Eigen::Vector3d polygon_area_vector(const Eigen::MatrixX3d& points, const std::vector<int>& polygon);

// The axis-aligned box of a block's corners: 3 by 2 (min, max columns).
Eigen::Matrix<double, 3, 2> block_bounds(const BlockAssembly& assembly, int block);

}  // namespace voussoir
