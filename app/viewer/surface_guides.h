#pragma once
// Orientation, scale, forces and thickness in the 3D surface view (GL-free),
// registered as the view's structures (Polyscope style):
//   "ground grid"      thin lines at the lowest support (view_guides.h);
//   "scale bar"        a bar on the ground with its length as a label;
//   "loads"            arrows pushing down onto the loaded vertices, their
//                      length proportional to the load (core/vertex_loads.h);
//   "reactions"        arrows pushing into the supports along the reaction
//                      R_i (core/support_reactions.h): up and inward for a vault;
//   "intrados", "extrados"  the shell's faces at -+ t/2 along the normals,
//                      translucent (core/blocks/shell_offsets.h);
// and the view's axes triad flag. The arrows' scales are the view's
// scale_notes ("Loads: an arrow 0.5 long = 0.2", the bar's length).

#include "app/viewer/scene_geometry.h"
#include "app/viewer/structures.h"
#include "app/viewer/view_builder.h"

namespace voussoir::viewer {

// Adds the guides `options.guides` asks for to `surface` (kind Surface3D)
// when it has something to draw; its bounds (lo, hi) are the model's and
// stay as they are, so the camera frames the model, not the grid.
void add_surface_guides(const SceneGeometry& geometry, const DisplayOptions& options, ViewContents& surface);

}  // namespace voussoir::viewer
