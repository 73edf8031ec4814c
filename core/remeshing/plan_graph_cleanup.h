#pragma once
// First clean-up of the line arrangement into the form diagram Gamma_+
// (Panozzo Sec. 4.2; Alliez et al. 2003): pieces of streamlines outside the
// domain and dangling pieces go. Chain edges are never removed.

#include "core/remeshing/cross_field_sampler.h"
#include "core/remeshing/plan_graph.h"

namespace voussoir {

// Removes off-chain edges whose midpoint is outside the mesh. Returns the count.
int remove_outside_edges(PlanGraph& graph, const CrossFieldSampler& domain);

// Removes off-chain edges with a free end until none is left, then the
// components without a chain edge (when there are chain edges), then the
// unused vertices. Returns the number of edges removed.
int prune_dangling_edges(PlanGraph& graph);

}  // namespace voussoir
