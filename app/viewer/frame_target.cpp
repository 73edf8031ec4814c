#include "app/viewer/frame_target.h"

#include <glad/gl.h>

#include <stdexcept>
#include <string>

#include "app/viewer/gl_renderer.h"

namespace voussoir::viewer {

FrameTarget::~FrameTarget() { release(); }

void FrameTarget::release() {
  if (multisampled_fbo_) glDeleteFramebuffers(1, &multisampled_fbo_);
  if (resolved_fbo_ && resolved_fbo_ != multisampled_fbo_) glDeleteFramebuffers(1, &resolved_fbo_);
  GLuint buffers[3] = {color_rb_, depth_rb_, resolved_rb_};
  for (GLuint b : buffers)
    if (b) glDeleteRenderbuffers(1, &b);
  multisampled_fbo_ = resolved_fbo_ = color_rb_ = depth_rb_ = resolved_rb_ = 0;
}

namespace {

// A renderbuffer of `format` (multisampled when samples > 0) attached to the
// bound framebuffer.
unsigned attach_renderbuffer(GLenum attachment, GLenum format, int samples, int width, int height) {
  GLuint renderbuffer = 0;
  glGenRenderbuffers(1, &renderbuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
  if (samples > 0) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, renderbuffer);
  return renderbuffer;
}

unsigned bound_framebuffer() {
  GLuint framebuffer = 0;
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  return framebuffer;
}

void check_complete(const char* what) {
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string(what) + " framebuffer incomplete");
}

}  // namespace

void FrameTarget::resize(int width, int height, int samples) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  if (width == width_ && height == height_ && samples == samples_ && multisampled_fbo_) return;
  release();
  width_ = width;
  height_ = height;
  samples_ = samples;
  if (samples <= 0) {
    // No multisampling: one framebuffer is drawn into and read, and resolve()
    // copies nothing (a full-frame copy less per frame on a software rasteriser).
    multisampled_fbo_ = resolved_fbo_ = bound_framebuffer();
    resolved_rb_ = attach_renderbuffer(GL_COLOR_ATTACHMENT0, GL_RGBA8, 0, width, height);
    depth_rb_ = attach_renderbuffer(GL_DEPTH_ATTACHMENT, GL_DEPTH_COMPONENT24, 0, width, height);
    check_complete("single-sample");
  } else {
    multisampled_fbo_ = bound_framebuffer();
    color_rb_ = attach_renderbuffer(GL_COLOR_ATTACHMENT0, GL_RGBA8, samples, width, height);
    depth_rb_ = attach_renderbuffer(GL_DEPTH_ATTACHMENT, GL_DEPTH_COMPONENT24, samples, width, height);
    check_complete("multisampled");
    resolved_fbo_ = bound_framebuffer();
    resolved_rb_ = attach_renderbuffer(GL_COLOR_ATTACHMENT0, GL_RGBA8, 0, width, height);
    check_complete("resolve");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void FrameTarget::bind_for_drawing() {
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled_fbo_);
  glViewport(0, 0, width_, height_);
}

void FrameTarget::resolve() {
  if (resolved_fbo_ == multisampled_fbo_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    return;
  }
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
