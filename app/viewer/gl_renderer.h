#pragma once
// The one renderer (OpenGL 3.3 core through glad) behind the window and the
// OSMesa offscreen path: it uploads the structures of a view (structures.h)
// into GPU buffers and draws them into a viewport with the view's camera.
// Requires a current GL context whose functions glad has loaded.

#include <memory>
#include <string>
#include <vector>

#include "app/viewer/camera.h"
#include "app/viewer/structures.h"

namespace voussoir::viewer {

// The camera of one view: 2D pan/zoom for diagrams, orbit for 3D.
struct ViewCamera {
  bool is_3d = false;
  Camera2D plane;
  CameraOrbit orbit;

  void fit(const ViewContents& contents, int width, int height);
  glm::mat4 view_projection(int width, int height) const;
  glm::mat4 view() const;
};

glm::vec3 view_background(ViewKind kind);

class Renderer {
 public:
  Renderer();
  ~Renderer();
  // Compiles the shaders; returns false and sets `error` on failure.
  bool initialize(std::string* error);
  // Replaces what view slot `slot` draws (main structures or overlay). The
  // renderer keeps `contents` and fills GPU buffers from it when first drawn
  // (lines and circles) or now (meshes), reusing the slot's GL objects.
  void upload(int slot, std::shared_ptr<const ViewContents> contents, bool overlay = false);
  // Draws slot `slot` (structures, then overlay) into `viewport` (window
  // pixels, origin top-left) of a framebuffer `framebuffer_height` tall.
  // `width_scale` thins lines and markers where edges are only a few pixels
  // long (dense networks), which keeps them legible and cheap to fill.
  void draw(int slot, const Viewport& viewport, const ViewCamera& camera, int framebuffer_height,
            float width_scale = 1.0f, float edge_pixels = 1e9f);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reads the RGBA pixels of the current read framebuffer, rows top to bottom.
std::vector<unsigned char> read_pixels_top_down(int x, int y_bottom, int width, int height);

}  // namespace voussoir::viewer
