#pragma once
// Blocks from a block pattern: every cell extruded by +-thickness/2 along the
// vertex normals of S into a closed block (Panozzo et al. 2013 Sec. 6: "each
// hexagon is then transformed into a block by extruding its vertices both in
// the positive and negative vertex normal directions, and the generated
// non-planar faces are arbitrarily triangulated").
//
// Points are shared: row v of BlockAssembly::points is the intrados point
// p_v - thickness/2 s_v n_v of vertex v of Q, row #V + v its extrados point
// p_v + thickness/2 s_v n_v, s_v >= 1 the offset scale of
// extrusion_offset_scales (the shell keeps its thickness across the faces
// where S turns). Faces of a block:
//   - extrados: the faces of Q in the cell, lifted; intrados: the same,
//     reversed. A non-planar face is split into the triangles of the face
//     of Q on S by triangulate_polygon (core/blocks/polygon_triangulation.h:
//     the best worst triangle, no fin at a corner of nearly 180 degrees),
//     the same on both sides;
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
  // Cap on the offset scale s_v (2: faces turning by up to 120 degrees
  // around a vertex keep the full thickness).
  double max_offset_scale = 2;
  std::string pattern_name = "staggered";
};

// Blocks, interfaces, volumes (divergence theorem), centroids, masses and
// support flags (a block is a support when its cell has a supported vertex).
// Throws InputError for thickness <= 0 or density < 0, NumericalFailure when a
// cell is not one disc.
BlockAssembly extrude_blocks(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                             const BlockPattern& pattern, const ExtrudeBlocksOptions& options);

// Offset scales along the unit vertex normals n_v, so that the shell is
// `thickness` thick across the faces of Q and not only along n_v. Extruding
// by +-thickness/2 along n_v leaves a planar face f only thickness
// (n_v . N_f) thick (N_f its unit normal): where S turns sharply between the
// faces around v (a Q coarse on the steps of Stairs (t)) blocks lost up to
// 37 % of their volume. With the faces of Q split by triangulate_polygon (as
// the caps are), to first order in the thickness vertex v's share of the
// blocks' volume is thickness s_v n_v . sum_t a_t / 3 over its triangles t
// (a_t their vector areas), and its share of the shell's thickness
// sum_t A_t / 3 (A_t = |a_t|); so
//   s_v = sum_t A_t / (n_v . sum_t a_t)  (>= 1),
// which at a crease between two planes of equal area puts
// p_v +- thickness/2 s_v n_v exactly thickness/2 from both planes (the mitre
// of offset polygons). Capped at max_scale.
// Inputs: mesh (points, faces, unit normals); Output: #V scales.
Eigen::VectorXd extrusion_offset_scales(const QuadSurfaceMesh& mesh, double max_scale);

// Volume and centroid of a closed, outward-oriented polyhedron (divergence
// theorem over the fan triangulation of each face, about its first point).
void polyhedron_volume_centroid(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                double& volume, Eigen::Vector3d& centroid);

// Largest distance of the points of a polygon from their least-squares plane.
double polygon_nonplanarity(const Eigen::MatrixX3d& points, const std::vector<int>& polygon);

}  // namespace voussoir
