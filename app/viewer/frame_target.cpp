#include "app/viewer/frame_target.h"

#include <glad/gl.h>

#include <stdexcept>

#include "app/viewer/gl_renderer.h"

namespace voussoir::viewer {

FrameTarget::~FrameTarget() { release(); }

void FrameTarget::release() {
  if (multisampled_fbo_) glDeleteFramebuffers(1, &multisampled_fbo_);
  if (resolved_fbo_) glDeleteFramebuffers(1, &resolved_fbo_);
  GLuint buffers[3] = {color_rb_, depth_rb_, resolved_rb_};
  for (GLuint b : buffers)
    if (b) glDeleteRenderbuffers(1, &b);
  multisampled_fbo_ = resolved_fbo_ = color_rb_ = depth_rb_ = resolved_rb_ = 0;
}

void FrameTarget::resize(int width, int height, int samples) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  if (width == width_ && height == height_ && samples == samples_ && multisampled_fbo_) return;
  release();
  width_ = width;
  height_ = height;
  samples_ = samples;
  glGenFramebuffers(1, &multisampled_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled_fbo_);
  glGenRenderbuffers(1, &color_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_rb_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  glGenRenderbuffers(1, &depth_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("multisampled framebuffer incomplete");
  glGenFramebuffers(1, &resolved_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_);
  glGenRenderbuffers(1, &resolved_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, resolved_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_rb_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("resolve framebuffer incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void FrameTarget::bind_for_drawing() {
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled_fbo_);
  glViewport(0, 0, width_, height_);
}

void FrameTarget::resolve() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, multisampled_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
}

void FrameTarget::blit_to_default() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<unsigned char> FrameTarget::read(int x, int y, int width, int height) {
  if (width < 0) width = width_;
  if (height < 0) height = height_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_);
  auto pixels = read_pixels_top_down(x, height_ - y - height, width, height);
  for (size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 255;  // opaque PNGs
  return pixels;
}

}  // namespace voussoir::viewer
