#pragma once
// Straight edges for Gamma_+: each path of degree-2 vertices of the line
// arrangement (a piece of streamline or chain between two crossings)
// becomes its chord, as the form diagram is a straight-line graph
// (Panozzo Sec. 3-4). Where a chord would cross, touch or repeat another
// edge, the path keeps its middle vertex, until the graph is planar again;
// the arrangement itself is planar, so this ends.

#include "core/remeshing/plan_graph.h"

namespace voussoir {

// Input: graph, a planar straight-line graph (corners are path ends).
// Output: the straightened graph; `kept` counts the intermediate vertices
// kept to stay planar.
PlanGraph straighten_paths(const PlanGraph& graph, int& kept);

}  // namespace voussoir
