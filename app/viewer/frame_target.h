#pragma once
// A multisampled framebuffer that the renderer draws into, resolved into a
// plain one for reading pixels or blitting to the window: the window and
// OSMesa paths draw the same picture through it. Needs a current GL context.

#include <vector>

namespace voussoir::viewer {

class FrameTarget {
 public:
  ~FrameTarget();
  // (Re)creates the buffers when the size changes; samples 4 by default, 0:
  // no multisampling (a single framebuffer, resolve() copies nothing).
  void resize(int width, int height, int samples = 4);
  void bind_for_drawing();
  // Resolves the multisampled picture; afterwards the resolved framebuffer is
  // bound for reading.
  void resolve();
  // Copies the resolved picture to framebuffer 0 (the window).
  void blit_to_default();
  // RGBA rows top to bottom of the resolved picture (call resolve() first);
  // a sub-rectangle in pixels with origin top-left when given.
  std::vector<unsigned char> read(int x = 0, int y = 0, int width = -1, int height = -1);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = 0;
  unsigned multisampled_fbo_ = 0, color_rb_ = 0, depth_rb_ = 0;
  unsigned resolved_fbo_ = 0, resolved_rb_ = 0;
};

}  // namespace voussoir::viewer
