#pragma once
// Cameras of the viewer's views: a 2D pan/zoom camera for the form and force
// diagrams and an orbit camera for the 3D surface. GL-free (glm matrices in
// OpenGL conventions: column-major, clip space z in [-1, 1]).
//
// Screen coordinates are pixels inside a view's viewport, origin top-left,
// y down (as mouse events arrive); world 2D coordinates have y up.

#include <glm/glm.hpp>

namespace voussoir::viewer {

struct Viewport {
  int x = 0, y = 0;          // top-left corner in window pixels (y down)
  int width = 1, height = 1;
  bool contains(double px, double py) const {
    return px >= x && py >= y && px < x + width && py < y + height;
  }
};

struct Camera2D {
  glm::dvec2 center{0, 0};
  double pixels_per_unit = 100;

  // Centres the box [lo, hi] with `margin` (fraction) around it.
  void fit(glm::dvec2 lo, glm::dvec2 hi, int width, int height, double margin = 0.08);
  // World -> clip space for a viewport of this size.
  glm::mat4 view_projection(int width, int height) const;
  // Pixel (origin top-left of the viewport) <-> world.
  glm::dvec2 screen_to_world(glm::dvec2 pixel, int width, int height) const;
  glm::dvec2 world_to_screen(glm::dvec2 world, int width, int height) const;
  // Moves the picture by a pixel offset.
  void pan(glm::dvec2 pixel_delta);
  // Zooms by `factor` keeping the world point under `pixel` fixed.
  void zoom_at(glm::dvec2 pixel, double factor, int width, int height);
};

struct CameraOrbit {
  glm::dvec3 target{0, 0, 0};
  double distance = 3;
  double yaw = 0.6;      // radians about +z
  double pitch = 0.55;   // radians above the xy plane
  double fov_y = 0.7;    // radians

  // Looks at the centre of the box from a distance that shows all of it.
  void fit(glm::dvec3 lo, glm::dvec3 hi, double aspect);
  glm::dvec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(double aspect) const;
  // Orbit by a pixel drag (0.01 rad per pixel); pitch stays in (-89, 89) degrees.
  void orbit(glm::dvec2 pixel_delta);
  // Moves the target in the view plane by a pixel drag.
  void pan(glm::dvec2 pixel_delta, int height);
  void zoom(double factor);
  // World -> pixel (origin top-left of the viewport); z of the result is the
  // NDC depth, and it is < -1 or > 1 when the point is clipped.
  glm::dvec3 world_to_screen(glm::dvec3 world, int width, int height) const;
};

// Rows of a viewport the picture must leave free: `top` pixels under its top
// edge (a title) and `bottom` above its bottom edge (a legend).
struct ReservedRows {
  double top = 0, bottom = 0;
};

// After a fit: moves the picture of the box [lo, hi] up or down so that it lies
// between the reserved rows, and shrinks it first when it is taller than the
// rows between them. A picture already clear of them is left as it is.
void keep_clear_of_rows(Camera2D& camera, glm::dvec2 lo, glm::dvec2 hi, int width, int height, ReservedRows rows);
// The same for the box's eight corners as the orbit camera projects them.
void keep_clear_of_rows(CameraOrbit& camera, glm::dvec3 lo, glm::dvec3 hi, int width, int height, ReservedRows rows);

}  // namespace voussoir::viewer
