#pragma once
// Chains of blocks that can slide off an open edge (Panozzo et al. 2013
// Sec. 6, Fig. 10): "chains of consecutive quads (a quad strip between two
// edge loops) can freely slide and fall off".
//
// Definition implemented. A strip of Q is a maximal sequence of quads, each
// entered through one edge and left through the opposite one (corners k and
// k + 2), from a boundary edge of Q to a boundary edge of Q. Its sides are
// the two polylines of the quads' other two edges. A strip is a sliding
// chain when
//   - one end edge is an open edge and the other an open or supported edge
//     (every boundary edge is one of the two), and
//   - both sides are continuous interface polylines through the shell:
//     every side edge is an interior edge of Q that the pattern keeps (so
//     separates two blocks).
// The blocks of such a strip are then bounded by the two side polylines and
// the boundary alone, and nothing but friction holds them in the direction
// of the strip. Strips that meet a non-quad face are not chains.

#include <vector>

#include "core/blocks/block_pattern.h"
#include "core/blocks/quad_surface_mesh.h"

namespace voussoir {

struct SlidingChain {
  std::vector<int> faces;   // faces of Q along the strip, in order
  std::vector<int> blocks;  // cells (blocks) covering them, each once
  int first_edge = -1, last_edge = -1;  // the boundary edges at its ends
};

struct SlidingChainsResult {
  std::vector<SlidingChain> chains;
  int strips = 0;  // strips of Q examined (each once)
};

SlidingChainsResult sliding_chains(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                                   const BlockPattern& pattern);

}  // namespace voussoir
