#pragma once
// The views of one scene as the window and the offscreen path both draw
// them: the structures of each view (view_builder.h) uploaded to the
// renderer, a camera per view, hover overlays, and the 2D decorations
// (titles, force-density legend) drawn with ImGui's draw lists.
// Needs a current GL context and an ImGui context with the OpenGL3 backend.

#include <memory>
#include <vector>

#include "app/viewer/gl_renderer.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/view_builder.h"

struct ImDrawList;

namespace voussoir::viewer {

struct ViewPane {
  ViewKind kind = ViewKind::Form;
  Viewport viewport;
  ViewCamera camera;
  bool fitted = false;
  // Rows a fit leaves free for the title and the legend (framebuffer pixels;
  // reserved_rows below gives them).
  ReservedRows rows;
};

class ViewSet {
 public:
  bool initialize(std::string* error) { return renderer_.initialize(error); }
  // Rebuilds every view's structures from the geometry (after any edit).
  void set_geometry(const SceneGeometry& geometry, const DisplayOptions& options);
  // What the last set_geometry cost: building the views' structures, and
  // handing them to the renderer (meshes uploaded; lines and circles when drawn).
  struct Timings {
    double build_ms = 0, upload_ms = 0;
  };
  const Timings& last_update() const { return timings_; }
  void set_hover(const Hover& hover);
  const SceneGeometry& geometry() const { return geometry_; }
  const ViewContents& contents(ViewKind kind) const;
  // Fits a pane's camera to its view's contents.
  void fit(ViewPane& pane) const;
  // Draws the panes into the currently bound framebuffer (height in pixels),
  // and into `draw_list` when given the guides (axes triad, scale bar label)
  // and, with `labels`, the decorations (titles, legends).
  void draw(std::vector<ViewPane>& panes, int framebuffer_height, ImDrawList* draw_list, bool labels = true);

 private:
  Renderer renderer_;
  SceneGeometry geometry_;
  std::vector<std::shared_ptr<const ViewContents>> views_;  // indexed by ViewIndex
  Timings timings_;
  Hover hover_;
  DisplayOptions options_;
};

int view_slot(ViewKind kind);

// What of a view's title, note and legend its pane has room for, and the rows
// they take. A title that would wrap in a pane under 20 text lines tall gives
// way to the view's short name ("Form"); the note goes when the rows at the top
// would pass a third of the pane, the legend when it would pass a quarter.
// Needs an ImGui frame (text sizes in the current font, `font_size` pixels).
struct DecorationLayout {
  std::string title;
  bool note = true, legend = true;
  ReservedRows rows;  // taken at the top (title, note) and at the bottom (legend), in the viewport's pixels
};
DecorationLayout layout_decorations(const Viewport& viewport, const ViewContents& contents, float font_size);

// The rows a fit of this pane leaves free when its decorations are drawn, in
// framebuffer pixels (`pixel_ratio` framebuffer pixels per window pixel).
ReservedRows reserved_rows(const Viewport& window_viewport, const ViewContents& contents, double pixel_ratio);

// Title, legend and message of one view, as layout_decorations places them.
void draw_view_decorations(ImDrawList* draw_list, const Viewport& viewport, const ViewContents& contents,
                           const SceneGeometry& geometry);

// The axes triad (x red, y green, z blue, turning with the camera) in the
// bottom right corner of a 3D view that shows it, and the view's labels at
// their world points (the scale bar's length). Not titles or legends: drawn
// with --no-labels too.
void draw_view_guides(ImDrawList* draw_list, const Viewport& viewport, const ViewContents& contents,
                      const ViewCamera& camera);

// Loads a readable UI font (DejaVu Sans when installed) into the current ImGui context.
void load_ui_font(float size_pixels);

}  // namespace voussoir::viewer
