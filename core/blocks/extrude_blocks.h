#pragma once
// Blocks from a block pattern: every cell extruded by +-thickness/2 along the
// vertex normals of S into a closed block (Panozzo et al. 2013 Sec. 6: "each
// hexagon is then transformed into a block by extruding its vertices both in
// the positive and negative vertex normal directions, and the generated
// non-planar faces are arbitrarily triangulated").
//
// Points are shared: row v of BlockAssembly::points is the intrados point
// p_v - thickness/2 n_v of vertex v of Q, row #V + v its extrados point
// p_v + thickness/2 n_v. Faces of a block:
//   - extrados: the faces of Q in the cell, lifted; intrados: the same,
//     reversed. A non-planar face is split (a quad along its shorter
//     diagonal, other polygons as a fan from their first corner);
//   - one side face per boundary edge u -> v of the cell, [u_in, v_in, v_out,
//     u_out]; when non-planar it is split along the diagonal from the
//     intrados point of min(u, v) to the extrados point of max(u, v), so the
//     two neighbours on an edge triangulate it identically (reversed).
// Interfaces: one per maximal run of boundary edges that a block a shares
// with a neighbour b > a, its polygon [u0_in .. uk_in, uk_out .. u0_out]
// along a's boundary, so its normal points from a into b.

#include "core/blocks/block_pattern.h"
#include "core/blocks/quad_surface_mesh.h"
#include "core/scene_fields.h"

namespace voussoir {

struct ExtrudeBlocksOptions {
  double thickness = 0.1;  // shell thickness (> 0)
  double density = 1.0;    // weight per unit volume (>= 0)
  // A face whose points lie within planar_tolerance x its diameter of their
  // best-fit plane is kept as one polygon; others are triangulated.
  double planar_tolerance = 1e-12;
  std::string pattern_name = "staggered";
};

// Blocks, interfaces, volumes (divergence theorem), centroids, masses and
// support flags (a block is a support when its cell has a supported vertex).
// Throws InputError for thickness <= 0 or density < 0, NumericalFailure when a
// cell is not one disc.
BlockAssembly extrude_blocks(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                             const BlockPattern& pattern, const ExtrudeBlocksOptions& options);

// Volume and centroid of a closed, outward-oriented polyhedron (divergence
// theorem over the fan triangulation of each face, about its first point).
void polyhedron_volume_centroid(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                double& volume, Eigen::Vector3d& centroid);

// Largest distance of the points of a polygon from their least-squares plane.
double polygon_nonplanarity(const Eigen::MatrixX3d& points, const std::vector<int>& polygon);

}  // namespace voussoir
