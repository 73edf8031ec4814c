#pragma once
// Merging of close crossings in Gamma_+ (Alliez et al. 2003 clean-up;
// Panozzo Sec. 4.2: polygons near singularities are fine, slivers are not).
// The ends of edges shorter than `distance` are merged, shortest first: a
// free vertex moves onto a chain vertex, two free vertices meet halfway,
// two chain vertices only when one lies on every chain of the other, corners
// never move. Edges that become repeated are made one (the sliver between
// them goes). A merge that would make edges cross, touch or overlap is
// undone, so the graph stays planar.

#include "core/remeshing/plan_graph.h"

namespace voussoir {

// Input: graph, planar; distance, the merge threshold (about 0.3 h).
// Output: graph with the merges applied. Returns the number of merges.
int merge_close_vertices(PlanGraph& graph, double distance);

}  // namespace voussoir
