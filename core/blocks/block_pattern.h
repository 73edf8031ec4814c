#pragma once
// A block pattern on the quad mesh Q: some interior edges of Q removed, the
// faces of Q merged across them into cells (Panozzo et al. 2013 Sec. 6).
// Every cell is a disc whose boundary is one simple loop of Q edges.

#include <vector>

#include "core/blocks/quad_surface_mesh.h"

namespace voussoir {

struct BlockPattern {
  // #E flags: edge of Q removed (its two faces are in one cell).
  std::vector<bool> removed;
  // Cells as lists of faces of Q, ordered by their lowest face.
  std::vector<std::vector<int>> cells;
  // #F cell of every face.
  std::vector<int> face_cell;
};

// The plain pattern of Panozzo Fig. 10 (left): every face of Q is a cell.
BlockPattern quad_pattern(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity);

// The cells from the removed edges (connected components of faces across
// removed edges), ordered by their lowest face.
BlockPattern pattern_from_removed_edges(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                                        const std::vector<bool>& removed);

// The boundary loop of a cell: its vertices in the order the faces walk them
// (counter-clockwise seen from above), and loop_edges[k] the edge of Q from
// loop[k] to loop[k + 1]. Throws NumericalFailure when the cell's boundary is
// not one simple loop.
void cell_boundary_loop(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                        const BlockPattern& pattern, int cell, std::vector<int>& loop, std::vector<int>& loop_edges);

}  // namespace voussoir
