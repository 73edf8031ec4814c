#pragma once
// Registers the structures of each view from a scene's geometry (GL-free):
//   3D surface: shaded surface, edges coloured and thickened by force
//               density, supports, the target surface as a ghost;
//   form:       the plan network coloured by force density, the power
//               diagram and the power circles (radius sqrt(w)), supports,
//               rings around hidden vertices (also on the 3D surface);
//   force:      the reciprocal diagram, edges coloured by force density;
//   blocks:     the block assembly (Panozzo Sec. 6) as shaded solids, one
//               categorical colour per block (or a per-block quantity),
//               edges drawn, support blocks outlined, optionally exploded.
// Also the hover overlays that link the views: an edge and its dual edge, a
// face and its dual vertex, a vertex and its dual cell, a block and its plan
// footprint over the form diagram.

#include <string>
#include <vector>

#include "app/viewer/color_map.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/structures.h"

namespace voussoir::viewer {

// How the blocks view colours its blocks. Quantity reads the BlockGeometry
// quantity named DisplayOptions::block_quantity ("mass", "volume", and the
// stability result's "interface force" or "cannot stand").
enum class BlockColoring { PerBlock, Quantity };

// Orientation, scale and forces in the 3D surface view (surface_guides.h).
// On by default: the axes, the grid and the scale bar (faint, beside the
// model; Rhino shows them too) and the shell's thickness where the scene has
// one. Off: the force arrows (Polyscope's vector quantities start hidden),
// which cover a dense network.
struct GuideOptions {
  bool axes = true;         // x red, y green, z blue triad at the bottom right
  bool ground_grid = true;  // at the lowest support, spacing 1, 2 or 5 x 10^k
  bool scale_bar = true;    // on the ground, with its length in scene units
  bool loads = false;       // arrows pushing down onto loaded vertices
  bool reactions = false;   // arrows pushing into the supports
  bool thickness = true;    // intrados and extrados, when the scene has a thickness
};

struct DisplayOptions {
  bool surface_colored_by_force_density = false;  // by the mean of `colors.quantity` over a vertex's edges
  ColorOptions colors;          // what the networks (and the coloured surface) show, on which scale
  bool show_target_ghost = true;
  bool show_power_diagram = true;
  bool show_power_circles = true;
  bool show_vertices = true;
  bool show_field = true;       // the direction field's crosses and singularities in the form view
  float max_edge_width = 5.0f;  // pixels, for the top of the colour scale
  float pixel_scale = 1.0f;     // multiplies every width and marker radius (small pictures)
  BlockColoring block_coloring = BlockColoring::PerBlock;
  std::string block_quantity = "mass";
  float block_explode = 0.0f;   // blocks moved by this factor times (block - assembly centroid)
  bool show_block_edges = true;
  bool show_interface_forces = true;   // the `stand` result's interface resultants in the blocks view
  std::vector<BlockPose> block_poses;  // a simulation frame (empty: the blocks at rest)
  GuideOptions guides;
};

// Indices of the views returned by build_views.
enum ViewIndex { kSurfaceView = 0, kFormView = 1, kForceView = 2, kBlocksView = 3, kNumViews = 4 };

struct Hover {
  enum Kind { None, Vertex, Edge, Face, Block } kind = None;
  int index = -1;
  bool operator==(const Hover& other) const { return kind == other.kind && index == other.index; }
  bool operator!=(const Hover& other) const { return !(*this == other); }
};

// Per-edge value of `quantity` (#E): q, q x plan length or q x length.
Eigen::VectorXd edge_color_values(const SceneGeometry& geometry, ColorQuantity quantity);

// Per-vertex mean of per-edge `values` (#E) over the incident edges (#V).
Eigen::VectorXd vertex_mean_of_edges(const SceneGeometry& geometry, const Eigen::VectorXd& values);

// The mapping the views colour edges with under `options` (the data's range
// when the user's range is invalid for the scale; the note says so).
ColorMapping edge_color_mapping(const SceneGeometry& geometry, const ColorOptions& options);

std::vector<ViewContents> build_views(const SceneGeometry& geometry, const DisplayOptions& options);

// The views among `kinds` that have nothing to draw, each with its title and
// what it says instead (its empty message on one line: what to run).
struct EmptyView {
  ViewKind kind;
  std::string title, advice;
};
std::vector<EmptyView> empty_views(const SceneGeometry& geometry, const std::vector<ViewKind>& kinds);

// `render` and `export`: throws InputError naming geometry.source and
// `element` (exit 2, nothing written) when none of `kinds` has anything to
// draw, with the first view's advice as the fix; returns the empty ones.
std::vector<EmptyView> require_something_to_draw(const SceneGeometry& geometry, const std::vector<ViewKind>& kinds,
                                                 const std::string& element);

// Overlays drawn on top of build_views' structures (same view order). The
// options place a hovered block where the (exploded) blocks view draws it.
std::vector<ViewContents> build_hover_overlays(const SceneGeometry& geometry, const Hover& hover,
                                               const DisplayOptions& options = DisplayOptions());

}  // namespace voussoir::viewer
