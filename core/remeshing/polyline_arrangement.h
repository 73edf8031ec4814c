#pragma once
// The planar arrangement of the streamlines and the constraint chains,
// computed with exact predicates and constructions (CGAL Arrangement_2 on
// segments, Epeck): every crossing of two polylines becomes a vertex, so the
// graph is planar by construction (Alliez et al. 2003: the mesh is made of
// the intersections of the two line families; Panozzo Sec. 4.2).

#include "core/remeshing/plan_graph.h"

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct ArrangedPolyline {
  std::vector<Eigen::Vector2d> points;
  int chain = -1;  // constraint chain index, -1 for a streamline
  int side = 0;    // +1: the domain is left of the polyline's direction (a boundary chain); 0: both sides
};

// Inputs: polylines (segments of zero length are skipped).
// Output: the arrangement's vertices (rounded to double) and edges; an edge
// on a chain carries its chain and the side of the domain. The vertices of
// the input polylines keep their exact coordinates.
PlanGraph arrange_polylines(const std::vector<ArrangedPolyline>& polylines);

}  // namespace voussoir
