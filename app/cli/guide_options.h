#pragma once
// The 3D view's guides as options of `render` and `view`: the axes triad,
// the ground grid, the scale bar, force arrows and the shell's thickness
// (app/viewer/surface_guides.h, docs/viewer.md "Orientation and scale").

#include <CLI/CLI.hpp>

#include "app/viewer/view_builder.h"

namespace voussoir::cli {

// Adds --no-axes, --no-grid, --no-scale-bar, --loads, --reactions and
// --no-thickness; `guides` must outlive the command.
inline void add_guide_options(CLI::App* command, viewer::GuideOptions& guides) {
  viewer::GuideOptions* g = &guides;
  command->add_flag_callback("--no-axes", [g] { g->axes = false; },
                             "3D view: leave out the x/y/z axes triad (red, green, blue)");
  command->add_flag_callback("--no-grid", [g] { g->ground_grid = false; },
                             "3D view: leave out the ground grid (at the lowest support; spacing 1, 2 or 5 x 10^k)");
  command->add_flag_callback("--no-scale-bar", [g] { g->scale_bar = false; },
                             "3D view: leave out the scale bar (its length and the grid's spacing in scene units)");
  command->add_flag("--loads", guides.loads,
                    "3D view: draw the loads as arrows pushing down onto their vertices, scaled by magnitude");
  command->add_flag("--reactions", guides.reactions,
                    "3D view: draw the support reactions (vertical and horizontal) as arrows into the supports");
  command->add_flag_callback("--no-thickness", [g] { g->thickness = false; },
                             "3D view: leave out the intrados and extrados (drawn when the scene has a thickness)");
}

}  // namespace voussoir::cli
