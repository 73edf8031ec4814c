#pragma once
// Crossings snapped onto straight supported boundaries, a clean-up of
// Gamma_+ (Panozzo Sec. 4.2). Supported edges need not follow the field
// (only open edges and features are constraints, Panozzo Sec. 4.1), so
// where the field meets a supported boundary obliquely the grid of
// streamlines is clipped into triangles: a crossing c of two streamlines
// and the points p1, p2 where they reach the boundary. Moving c onto the
// boundary edge p1 p2 makes that triangle vanish; p1 and p2, then straight
// points of the boundary, go, so each neighbour across c p1 and c p2 loses
// one corner and no face keeps a straight corner (unlike joining the
// triangle to a neighbour). A neighbour with five or more corners becomes a
// quad, a quad becomes a triangle: a snap is made only when it lowers the
// number of faces that are not quads, best gain first, and only where the
// boundary is straight at p1 and p2, so the boundary stays the same set.

#include "core/remeshing/plan_graph.h"

#include <vector>

namespace voussoir {

struct BoundarySnapOptions {
  double max_distance = 0;          // c moves at most this far (about 0.3 h)
  double straight_sine = 1e-9;      // p0 p1 p2 is straight when |sin(turn)| is below this
};

// Inputs:
//   graph      planar, faces CCW as trace_planar_faces finds them
//   supported  #chains: 1 for the chains of supported boundary edges
//   options    as above
// Output: graph with the snaps applied (still planar: a snap that would make
// edges cross or a face lose its area is not made). Returns the number of snaps.
int snap_boundary_crossings(PlanGraph& graph, const std::vector<char>& supported,
                            const BoundarySnapOptions& options);

}  // namespace voussoir
