#pragma once
// Step 1 of Liu et al. 2013, Sec. 3.4 "Computing the 3D mesh": the initial
// plan triangulation, a constrained Delaunay triangulation (CGAL) of the
// points with the outer boundary and hole polylines as constraints, with the
// triangles outside the outer boundary and inside holes removed.
//
// Inputs:  V #V by 2 plan points; outer: vertex loop of the outer boundary
//          (either orientation; empty: the convex hull); holes: vertex loops.
// Outputs: triangles #F by 3 CCW; uncovered_vertices: points in no triangle
//          (outside the domain or inside a hole).
// Failure (success = false, message): crossing constraints, fewer than three
// non-collinear points.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace voussoir {

struct ConstrainedDelaunayResult {
  bool success = false;
  std::string message;
  Eigen::MatrixX3i triangles;
  std::vector<int> uncovered_vertices;
  double seconds = 0;
};

ConstrainedDelaunayResult constrained_delaunay(const Eigen::MatrixX2d& V, const std::vector<int>& outer,
                                               const std::vector<std::vector<int>>& holes);

}  // namespace voussoir
