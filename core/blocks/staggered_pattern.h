#pragma once
// Staggered (hexagon-dominant) block pattern from a quad mesh Q and a 2-RoSy
// orientation field F (Panozzo et al. 2013 Sec. 6, Panozzo Eq. 21, Fig. 11).
//
// Alignment score of an edge (Panozzo Eq. 21): s(e) = |e^T F(e)|, e the unit
// edge direction, F(e) the field direction at the edge barycentre; edges
// across F score low and are the candidates for removal. The graph G has
// the edges of Q as nodes and
//   - per face of Q, an edge joining the face's two edges of lowest score;
//   - per interior vertex of Q, an edge joining its two incident edges of
//     lowest score
// (ties broken by the lower edge index). G is 2-coloured by breadth-first
// search and the edges of colour 0 are removed.
//
// Rules where the paper leaves a choice (documented in docs/cli.md):
//   - Seeds: every component of G is seeded at its lowest-index interior
//     edge of Q with colour 0; nodes of G without G-edges are never removed.
//   - Conflicts: G is not bipartite around singularities. When BFS meets a
//     neighbour that already has the colour of the current node, the
//     neighbour keeps its colour and the G-edge is counted in `conflicts`.
//   - Removal, in BFS order, of the colour-0 edges that are interior edges
//     of Q, skipping (and counting in `kept_for_conflict`) an edge whose
//     G-neighbour is already removed: both ends of a G-edge are never
//     removed. An edge is also kept (`kept_for_shape`) when its removal would
//     not make one disc of the two cells it separates (they share another
//     edge or vertex): every cell stays a disc with one simple boundary loop.

#include <Eigen/Core>
#include <vector>

#include "core/blocks/block_pattern.h"
#include "core/blocks/quad_surface_mesh.h"

namespace voussoir {

// Panozzo Eq. 21.
//   edge_field: #E by 3 unit field directions F(e) at the edge barycentres
//   returns #E scores s(e) = |e^T F(e)| in [0, 1]
// Throws InputError when edge_field has the wrong shape or a non-unit row.
Eigen::VectorXd alignment_scores(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                                 const Eigen::MatrixX3d& edge_field);

struct StaggeredPatternResult {
  BlockPattern pattern;
  // #E alignment scores (Panozzo Eq. 21).
  Eigen::VectorXd scores;
  // #G-edges by 2 edges of G (pairs of edges of Q), each once.
  std::vector<std::pair<int, int>> graph_edges;
  // #E colours (0 removed if possible, 1 kept, -1 not in any G-edge).
  std::vector<int> colours;
  int conflicts = 0;          // G-edges whose two ends got the same colour
  int kept_for_conflict = 0;  // colour-0 edges kept because a G-neighbour was removed
  int kept_for_shape = 0;     // colour-0 edges kept so that every cell stays a disc
  int removed_edges = 0;
};

// The staggered pattern (Panozzo Sec. 6).
//   edge_field: #E by 3 unit field directions F(e), rows aligned with
//     connectivity.edges
StaggeredPatternResult staggered_pattern(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                                         const Eigen::MatrixX3d& edge_field);

}  // namespace voussoir
