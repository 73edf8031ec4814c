#pragma once
// Clean-up of the cells the domain boundary cuts off the field-aligned grid
// (Panozzo et al. 2013 Sec. 4.2: Gamma_+ is quad-dominant). Where the field
// does not follow a boundary (supported edges, or open edges where another
// constraint wins), the boundary clips grid cells: a clipped corner is a
// triangle (one cell corner inside), a clipped cell with three corners inside
// a pentagon. Local operations remove the triangles, each kept only if no
// edge then crosses, touches or overlaps another (exact predicates). For a
// boundary triangle (p, q, r), p-q on a boundary chain, r off chains:
//   - next to a face of five or more corners, r moves onto p or q (by at
//     most max_move; the nearer first): that face loses a corner. If the
//     other end is left without an interior edge it goes onto the same point,
//     and the face beyond it, which must then also have five or more corners,
//     loses that corner (no straight corner is left on the boundary);
//   - else, next to a quad whose boundary end has no other interior edge, the
//     triangle joins the quad: r-p goes, p leaves the chain (its two chain
//     edges become one) and the quad stays a quad;
//   - a chain vertex of degree 2 in a face of five or more corners is
//     dissolved the same way.
// r moving by at most max_move (0.7 h by default) keeps the edges' angle to
// the field within the goals (Sec. 4.2: mean 5, p95 12 degrees).
// Corners of chains (ends, sharp turns) never move, and vertices on interior
// chains (features, supported curves) are left alone.

#include "core/remeshing/plan_graph.h"

namespace voussoir {

struct BoundaryCellCounts {
  int triangles_collapsed = 0;  // r moved onto the boundary
  int triangles_joined = 0;     // joined to a quad
  int vertices_dissolved = 0;   // chain vertices of degree 2
  int refused = 0;              // operations undone because edges would cross
};

// Inputs: graph, planar, with edge_side set on boundary chain edges;
//         max_move, how far a crossing may move onto the boundary.
// Output: graph with the operations applied; the counts.
BoundaryCellCounts clean_boundary_cells(PlanGraph& graph, double max_move);

}  // namespace voussoir
