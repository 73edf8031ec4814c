#pragma once
// Polyscope-like structures: each view holds registered structures (surface
// meshes, curve networks, circle/point sets) and each structure carries its
// quantities (per-vertex colours, per-edge colours and widths, radii).
// Drawing (gl_renderer.h) and export (gltf_export.h) read these; they never
// look at the scene. GL-free.

#include <glm/glm.hpp>

#include "app/viewer/color_map.h"
#include <string>
#include <vector>

namespace voussoir::viewer {

struct SurfaceMesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  std::vector<glm::vec3> normals;        // per vertex (computed by compute_normals)
  std::vector<glm::vec4> vertex_colors;  // quantity: per-vertex colour (RGBA)
  bool shaded = true;
  bool depth_write = true;               // false for translucent ghosts

  SurfaceMesh& add_vertex_color_quantity(std::vector<glm::vec4> colors);
  SurfaceMesh& set_uniform_color(glm::vec4 color);
  void compute_normals();
};

struct CurveNetwork {
  std::string name;
  std::vector<glm::vec3> nodes;
  std::vector<glm::ivec2> edges;
  std::vector<glm::vec4> edge_colors;    // quantity: per-edge colour
  std::vector<float> edge_widths;        // quantity: per-edge width in pixels
  std::vector<int> source_edges;         // per edge: the scene edge it draws or is dual to (empty: none)
  // Level of detail: not drawn while the view's edges are shorter than this on screen.
  float hide_below_edge_pixels = 0;

  CurveNetwork& add_edge_color_quantity(std::vector<glm::vec4> colors);
  CurveNetwork& add_edge_width_quantity(std::vector<float> widths);
  CurveNetwork& set_uniform(glm::vec4 color, float width);
};

// Circles with a radius in world units plus a radius in pixels (0 world
// radius: screen-space markers). ring_width 0 draws filled discs.
struct CircleSet {
  std::string name;
  std::vector<glm::vec3> centers;
  std::vector<float> world_radii;        // quantity: radius in world units
  std::vector<glm::vec4> colors;
  float pixel_radius = 0;
  float ring_width = 0;
  // Level of detail: not drawn while the view's edges are shorter than this
  // on screen (thousands of one-pixel circles say nothing and cost much).
  float hide_below_edge_pixels = 0;

  CircleSet& add_radius_quantity(std::vector<float> radii);
  CircleSet& set_uniform_color(glm::vec4 color);
};

enum class ViewKind { Surface3D, Form, Force, Blocks };
// Views with an orbit camera (the others are plan diagrams).
inline bool is_3d_view(ViewKind kind) { return kind == ViewKind::Surface3D || kind == ViewKind::Blocks; }

// Text at a point of the world (the scale bar's length), drawn to the right of its projection.
struct ViewLabel {
  glm::vec3 position{0};
  std::string text;
};

struct ViewContents {
  ViewKind kind = ViewKind::Form;
  std::string title;
  std::vector<SurfaceMesh> meshes;       // drawn first
  std::vector<CurveNetwork> networks;    // then lines
  std::vector<CircleSet> circles;        // then circles and markers
  glm::vec3 lo{0}, hi{1};                // bounds of what the view shows
  std::string empty_message;             // shown when there is nothing to draw
  std::string note;                      // shown under the title (what is missing, what to run)
  float typical_edge_length = 0;         // mean length of the main network's edges (world units)
  // Legend of the quantity the view colours by (viridis under `legend`); empty label: none.
  std::string legend_label;
  ColorMapping legend;
  // Orientation and scale (3D views): the axes triad in the bottom right
  // corner, labels at world points, and lines of text over the triad (the
  // arrows' scales).
  bool show_axes = false;
  std::vector<ViewLabel> labels;
  std::vector<std::string> scale_notes;

  SurfaceMesh& register_surface_mesh(std::string name, std::vector<glm::vec3> positions,
                                     std::vector<glm::uvec3> triangles);
  CurveNetwork& register_curve_network(std::string name, std::vector<glm::vec3> nodes, std::vector<glm::ivec2> edges);
  CircleSet& register_circle_set(std::string name, std::vector<glm::vec3> centers, float pixel_radius,
                                 float ring_width);
  // Nothing to draw: no triangle, no edge, no circle (registered structures may be empty).
  bool empty() const;
};

}  // namespace voussoir::viewer
