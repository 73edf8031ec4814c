#pragma once
// The quad(-dominant) mesh Q on the self-supporting surface S that the block
// pattern is cut from (Panozzo et al. 2013 Sec. 6, "Initial quad mesh").
// Geometry (points, normals, flags) is kept apart from connectivity (edges
// and their incidences), which depends on the faces only.

#include <Eigen/Core>
#include <array>
#include <vector>

namespace voussoir {

struct QuadSurfaceMesh {
  // #V by 3 points on S.
  Eigen::MatrixX3d points;
  // Polygons (mostly quads), counter-clockwise seen from above S (the side
  // the normals point to), 0-based rows of `points`.
  std::vector<std::vector<int>> faces;
  // #V by 3 unit normals of S (area-weighted face normals; at folds the
  // axis of the cap triangles' normals, fold_vertex_normals.h).
  Eigen::MatrixX3d normals;
  // #V flags: on a boundary edge that is not supported (an open edge).
  std::vector<bool> open_boundary;
  // #V flags: supported (the surface rests on the ground there).
  std::vector<bool> supported;

  int num_vertices() const { return static_cast<int>(points.rows()); }
  int num_faces() const { return static_cast<int>(faces.size()); }
};

struct QuadMeshConnectivity {
  // #E by 2 undirected edges (min, max), in order of first appearance.
  Eigen::MatrixX2i edges;
  // #E faces on either side: [0] the face that walks the edge min -> max,
  // [1] the one walking max -> min; -1 where there is none (boundary).
  std::vector<std::array<int, 2>> edge_faces;
  // #F lists: face_edges[f][k] is the edge from corner k to corner k+1.
  std::vector<std::vector<int>> face_edges;
  // #V lists of incident edges.
  std::vector<std::vector<int>> vertex_edges;

  int num_edges() const { return static_cast<int>(edges.rows()); }
  bool is_boundary_edge(int e) const { return edge_faces[e][0] < 0 || edge_faces[e][1] < 0; }
  // The face on the other side of edge e from face f (-1 on the boundary).
  int opposite_face(int e, int f) const { return edge_faces[e][0] == f ? edge_faces[e][1] : edge_faces[e][0]; }
};

// Edges and incidences of a polygon mesh.
//   faces: polygons, consistently oriented
//   num_vertices: #V
// Throws InputError (source "quad mesh") on a face with fewer than 3 corners,
// a repeated corner, an index out of range, or a non-manifold or
// inconsistently oriented edge (the same direction walked twice).
QuadMeshConnectivity quad_mesh_connectivity(const std::vector<std::vector<int>>& faces, int num_vertices);

// #V by 3 area-weighted vertex normals: the sum of the incident faces' vector
// areas (each polygon's area vector, sum of p_k x p_k+1 / 2), normalised.
// Throws NumericalFailure at a vertex whose sum vanishes.
Eigen::MatrixX3d area_weighted_vertex_normals(const Eigen::MatrixX3d& points,
                                              const std::vector<std::vector<int>>& faces);

// The quad surface mesh Q from points, faces and supported vertices: normals
// (fold_vertex_normals of the area-weighted ones) and flags (open_boundary = on a boundary edge whose two ends are not both
// supported).
QuadSurfaceMesh make_quad_surface_mesh(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                       const std::vector<bool>& supported, const QuadMeshConnectivity& connectivity);

// A boundary edge is supported when both its ends are; otherwise it is open.
bool is_open_edge(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity, int e);

}  // namespace voussoir
