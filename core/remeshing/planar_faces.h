#pragma once
// Faces of a planar straight-line graph in plan by the half-edge walk
// (next half-edge = the clockwise neighbour of the twin at its head), with
// the angular order decided by exact predicates. A cycle is outside the
// domain when it runs along a boundary chain edge with the domain on its
// right (PlanGraph::edge_side); the other cycles are the faces of Gamma_+.

#include "core/remeshing/plan_graph.h"

#include <vector>

namespace voussoir {

struct PlanarFaces {
  std::vector<std::vector<int>> faces;      // #F interior faces, vertex lists, CCW
  std::vector<std::vector<int>> exterior;   // cycles outside the domain (outer boundary, holes)
  int components = 0;                       // connected components with at least one edge
  int nonpositive_faces = 0;                // interior faces of area <= 0
  int nonsimple_faces = 0;                  // interior faces that visit a vertex twice
  double smallest_area = 0;                 // smallest signed area of an interior face
};

// Inputs: graph  vertices, edges and the side of each boundary edge.
// Output: the faces and the counts above.
PlanarFaces trace_planar_faces(const PlanGraph& graph);

// Signed area of a polygon (positive when counter-clockwise).
double polygon_area(const std::vector<Eigen::Vector2d>& points, const std::vector<int>& polygon);

}  // namespace voussoir
