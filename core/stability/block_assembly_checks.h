#pragma once
// Input checks of a block assembly before the rigid-block LP
// (rigid_block_equilibrium.h) or the simulation (rigid_body_simulation.h).

#include <string>

#include "core/scene_fields.h"

namespace voussoir {

// Throws InputError(source, element, problem, fix) naming the element when:
// the assembly has no blocks (run `voussoir blocks` first), no block is a
// support, a free block has no positive mass, an interface polygon has no area
// or joins a block to itself, a free block touches nothing (no interface), or
// two blocks overlap (a corner of one, or the centre of one of its surface
// triangles, lies deeper than `overlap_tolerance` times the smaller block's
// size inside the other, by ray parity: blocks need not be convex).
void check_block_assembly(const BlockAssembly& assembly, const std::string& source,
                          double overlap_tolerance = 1e-3);

}  // namespace voussoir
