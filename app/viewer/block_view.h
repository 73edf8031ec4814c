#pragma once
// The blocks view and the block hover overlays (GL-free), registered from a
// scene's block assembly (Panozzo Sec. 6; block_geometry.h):
//   "blocks":         one shaded solid per block, flat per face, coloured by
//                     block_color (categorical or by a per-block quantity);
//   "block edges":    every block's polygon edges;
//   "support blocks": the edges of blocks resting on a support, red and thick.
// Blocks are drawn where the exploded view puts them (exploded_offsets).
// Without blocks the view only holds a message saying how to make them.

#include <vector>

#include "app/viewer/scene_geometry.h"
#include "app/viewer/structures.h"
#include "app/viewer/view_builder.h"

namespace voussoir::viewer {

// Fills `view` (kind Blocks) from geometry.blocks.
void build_blocks_view(const SceneGeometry& geometry, const DisplayOptions& options, ViewContents& view);

// Colour of block `block` in the blocks view: its categorical colour
// (block_palette), or the viridis colour of its quantity over the range of
// that quantity (grey when the scene has no quantity of that name).
glm::vec4 block_color(const SceneGeometry& geometry, const DisplayOptions& options, int block);

// Hover of block `block`: highlights it in the blocks view (exploded as
// drawn) and in the 3D surface view, and draws its plan footprint (the plan
// projection of its upward faces, with their outline) in the form view.
// Inputs:  overlays  kNumViews views, indexed by ViewIndex
void add_block_hover(const SceneGeometry& geometry, int block, const DisplayOptions& options,
                     std::vector<ViewContents>& overlays);

// The message of the blocks view when the scene has no blocks.
extern const char* const kNoBlocksMessage;

}  // namespace voussoir::viewer
