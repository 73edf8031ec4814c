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
// two blocks overlap (a corner or the centroid of one lies deeper than
// `overlap_tolerance` times the smaller block's size inside every face plane
// of the other: exact for convex blocks, approximate for others).
void check_block_assembly(const BlockAssembly& assembly, const std::string& source,
                          double overlap_tolerance = 1e-3);

}  // namespace voussoir
