#pragma once
// `voussoir render`: the viewer's views of a scene side by side, drawn by the
// same renderer as the window into an OSMesa context (no display needed).

#include <string>
#include <vector>

#include "app/viewer/camera.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/structures.h"
#include "app/viewer/view_builder.h"
#include "core/scene.h"

namespace voussoir::viewer {

struct OffscreenRenderOptions {
  std::vector<ViewKind> views{ViewKind::Surface3D, ViewKind::Form, ViewKind::Force};
  int width = 1440, height = 540;   // whole picture, in pixels
  DisplayOptions display;
  bool decorations = true;          // titles and legend (ImGui text)
};

struct OffscreenImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;  // rows top to bottom
  std::vector<Viewport> viewports;  // where each view was drawn
};

// The views shown when none are asked for: surface, form and force, then
// blocks when the scene has blocks (Panozzo Sec. 6).
std::vector<ViewKind> default_view_kinds(const Scene& scene);

// How large one pane is against the default picture's (480 x 540 pixels):
// the smaller of its width and height over 480. Line widths and markers
// follow it between 0.5 and 2, text between 9 and 30 pixels.
float pane_scale(const OffscreenRenderOptions& options);

// Throws std::runtime_error when no OSMesa context can be made.
OffscreenImage render_scene_offscreen(const SceneGeometry& geometry, const OffscreenRenderOptions& options);

}  // namespace voussoir::viewer
