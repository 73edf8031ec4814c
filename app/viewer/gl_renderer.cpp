#include "app/viewer/gl_renderer.h"

#include <glad/gl.h>

#include <glm/gtc/type_ptr.hpp>
#include <cstdlib>
#include <algorithm>
#include <initializer_list>
#include <map>
#include <memory>
#include <stdexcept>

#include "app/viewer/shader_library.h"

namespace voussoir::viewer {
namespace {
// Below this on-screen edge length a curve network is drawn with thin lines.
constexpr float kThinLinesBelowEdgePixels = 6.0f;
}  // namespace

void ViewCamera::fit(const ViewContents& contents, int width, int height) {
  is_3d = is_3d_view(contents.kind);
  if (is_3d)
    orbit.fit(glm::dvec3(contents.lo), glm::dvec3(contents.hi), double(width) / std::max(height, 1));
  else
    plane.fit(glm::dvec2(contents.lo), glm::dvec2(contents.hi), width, height);
}

glm::mat4 ViewCamera::view_projection(int width, int height) const {
  if (is_3d) return orbit.projection(double(width) / std::max(height, 1)) * orbit.view();
  return plane.view_projection(width, height);
}

glm::mat4 ViewCamera::view() const { return is_3d ? orbit.view() : glm::mat4(1.0f); }

glm::vec3 view_background(ViewKind kind) {
  switch (kind) {
    case ViewKind::Surface3D: return {0.93f, 0.94f, 0.95f};
    case ViewKind::Force: return {0.975f, 0.97f, 0.96f};
    case ViewKind::Blocks: return {0.90f, 0.90f, 0.90f};
    default: return {0.985f, 0.985f, 0.98f};
  }
}

namespace {

GLuint compile(GLenum type, const std::string& name) {
  const std::string source = shader_source(name);
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error("shader " + name + ": " + log);
  }
  return shader;
}

GLuint link_program(const std::string& stem, bool geometry) {
  const GLuint program = glCreateProgram();
  std::vector<GLuint> shaders{compile(GL_VERTEX_SHADER, stem + ".vert.glsl"),
                              compile(GL_FRAGMENT_SHADER, stem + ".frag.glsl")};
  if (geometry) shaders.push_back(compile(GL_GEOMETRY_SHADER, stem + ".geom.glsl"));
  for (GLuint s : shaders) glAttachShader(program, s);
  glLinkProgram(program);
  for (GLuint s : shaders) glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    throw std::runtime_error("program " + stem + ": " + log);
  }
  return program;
}

struct GpuBatch {
  enum Kind { Mesh, Lines, Circles } kind = Mesh;
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
  bool shaded = true, depth_write = true;
  float pixel_radius = 0, ring_width = 0, hide_below_edge_pixels = 0;
  // Lines and circles point into the slot's contents (kept alive by the slot)
  // and are turned into vertex data on first use, so a dense view never
  // fills buffers it will not draw. Lines become screen-space quads or thin GL_LINES.
  const CurveNetwork* network = nullptr;
  const CircleSet* circles = nullptr;
  bool filled = false, thin_filled = false;  // vertex data matches the structure
  float max_width = 0;
  GLuint thin_vao = 0, thin_vbo = 0;
  GLsizei thin_count = 0;
  void release() {
    if (ebo) glDeleteBuffers(1, &ebo);
    if (vbo) glDeleteBuffers(1, &vbo);
    if (vao) glDeleteVertexArrays(1, &vao);
    if (thin_vbo) glDeleteBuffers(1, &thin_vbo);
    if (thin_vao) glDeleteVertexArrays(1, &thin_vao);
    vao = vbo = ebo = thin_vao = thin_vbo = 0;
  }
  // Takes over the GL objects of a batch of the same kind (same vertex layout):
  // an edit that changes positions refills buffers instead of recreating them.
  void adopt_objects(GpuBatch& old) {
    std::swap(vao, old.vao), std::swap(vbo, old.vbo), std::swap(ebo, old.ebo);
    std::swap(thin_vao, old.thin_vao), std::swap(thin_vbo, old.thin_vbo);
  }
};


// Appends values to a float array through a cursor (no per-vertex vector growth).
struct FloatWriter {
  float* cursor;
  FloatWriter& operator<<(float value) { *cursor++ = value; return *this; }
  FloatWriter& operator<<(const glm::vec3& v) { *this << v.x << v.y << v.z; return *this; }
  FloatWriter& operator<<(const glm::vec4& v) { *this << v.r << v.g << v.b << v.a; return *this; }
};

// Fills a vertex array over interleaved floats: attribute k (location k)
// has sizes[k] floats, in order. Creates the array and its buffer when `vao`
// is 0, otherwise refills the buffer (the layout is the same). The array
// stays bound for the caller to add an index buffer.
void fill_vertex_array(const std::vector<float>& data, std::initializer_list<int> sizes, GLuint& vao, GLuint& vbo) {
  if (vao) {
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(float), data.data(), GL_DYNAMIC_DRAW);
    return;
  }
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(float), data.data(), GL_DYNAMIC_DRAW);
  int stride = 0;
  for (int size : sizes) stride += size;
  GLuint location = 0;
  int offset = 0;
  for (int size : sizes) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location++, size, GL_FLOAT, GL_FALSE, stride * sizeof(float),
                          reinterpret_cast<void*>(offset * sizeof(float)));
    offset += size;
  }
}

void upload_mesh(const SurfaceMesh& mesh, GpuBatch& batch) {
  batch.kind = GpuBatch::Mesh;
  batch.shaded = mesh.shaded;
  batch.depth_write = mesh.depth_write;
  std::vector<float> data(mesh.positions.size() * 10);
  FloatWriter out{data.data()};
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    out << mesh.positions[i] << (i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0, 0, 1))
        << (i < mesh.vertex_colors.size() ? mesh.vertex_colors[i] : glm::vec4(0.8f));
  fill_vertex_array(data, {3, 3, 4}, batch.vao, batch.vbo);  // position, normal, colour
  if (!batch.ebo) glGenBuffers(1, &batch.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, batch.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.triangles.size() * sizeof(glm::uvec3), mesh.triangles.data(), GL_DYNAMIC_DRAW);
  batch.count = GLsizei(mesh.triangles.size() * 3);
  glBindVertexArray(0);
}

// Quads as indexed triangles (corners 4k..4k+3 of quad k), one buffer shared
// by every batch and grown on demand: the pattern never changes.
class QuadIndices {
 public:
  void bind(size_t quads) {
    if (!ebo_) glGenBuffers(1, &ebo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    if (quads <= capacity_) return;
    capacity_ = std::max(quads, 2 * capacity_);
    std::vector<unsigned> indices(capacity_ * 6);
    for (unsigned k = 0; k < capacity_; ++k) {
      unsigned* q = &indices[6 * size_t(k)];
      q[0] = 4 * k, q[1] = 4 * k + 1, q[2] = 4 * k + 2, q[3] = 4 * k + 1, q[4] = 4 * k + 3, q[5] = 4 * k + 2;
    }
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(unsigned), indices.data(), GL_STATIC_DRAW);
  }
  void release() {
    if (ebo_) glDeleteBuffers(1, &ebo_);
    ebo_ = 0;
    capacity_ = 0;
  }

 private:
  GLuint ebo_ = 0;
  size_t capacity_ = 0;
};

void prepare_lines(const CurveNetwork& network, GpuBatch& batch) {
  batch.kind = GpuBatch::Lines;
  batch.network = &network;
  batch.max_width = 0;
  for (float w : network.edge_widths) batch.max_width = std::max(batch.max_width, w);
  batch.hide_below_edge_pixels = network.hide_below_edge_pixels;
}

void upload_thick_lines(GpuBatch& batch, QuadIndices& quads) {
  const CurveNetwork& network = *batch.network;
  std::vector<float> data(network.edges.size() * 4 * 13);
  FloatWriter out{data.data()};
  for (size_t e = 0; e < network.edges.size(); ++e) {
    const glm::vec4 c = network.edge_colors[e];
    const float w = network.edge_widths[e];
    const glm::vec3 a = network.nodes[network.edges[e][0]], b = network.nodes[network.edges[e][1]];
    for (int end = 0; end < 2; ++end)
      for (int side = -1; side <= 1; side += 2)
        out << (end == 0 ? a : b) << (end == 0 ? b : a) << c << w << float(side) << float(end);
  }
  // position, other end, colour, width, (side, end): shaders/line.vert.glsl
  fill_vertex_array(data, {3, 3, 4, 1, 2}, batch.vao, batch.vbo);
  quads.bind(network.edges.size());
  batch.count = GLsizei(network.edges.size() * 6);
  batch.filled = true;
  glBindVertexArray(0);
}

void upload_thin_lines(GpuBatch& batch) {
  const CurveNetwork& network = *batch.network;
  std::vector<float> data(network.edges.size() * 2 * 7);
  FloatWriter out{data.data()};
  for (size_t e = 0; e < network.edges.size(); ++e)
    for (int end = 0; end < 2; ++end) out << network.nodes[network.edges[e][end]] << network.edge_colors[e];
  fill_vertex_array(data, {3, 4}, batch.thin_vao, batch.thin_vbo);  // position, colour
  batch.thin_count = GLsizei(network.edges.size() * 2);
  batch.thin_filled = true;
  glBindVertexArray(0);
}

void prepare_circles(const CircleSet& set, GpuBatch& batch) {
  batch.kind = GpuBatch::Circles;
  batch.circles = &set;
  batch.pixel_radius = set.pixel_radius;
  batch.ring_width = set.ring_width;
  batch.hide_below_edge_pixels = set.hide_below_edge_pixels;
  batch.count = GLsizei(set.centers.size() * 6);
}

void upload_circles(GpuBatch& batch, QuadIndices& quads) {
  const CircleSet& set = *batch.circles;
  std::vector<float> data(set.centers.size() * 4 * 10);
  FloatWriter out{data.data()};
  const float corners[4][2] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
  for (size_t i = 0; i < set.centers.size(); ++i)
    for (const auto& corner : corners)
      out << set.centers[i] << set.world_radii[i] << set.colors[i] << corner[0] << corner[1];
  // centre, world radius, colour, corner: shaders/circle.vert.glsl
  fill_vertex_array(data, {3, 1, 4, 2}, batch.vao, batch.vbo);
  quads.bind(set.centers.size());
  batch.filled = true;
  glBindVertexArray(0);
}

}  // namespace

struct Renderer::Impl {
  GLuint mesh_program = 0, line_program = 0, thin_line_program = 0, circle_program = 0;
  QuadIndices quads;
  struct Slot {
    ViewKind kind = ViewKind::Form;
    std::vector<GpuBatch> main, overlay;
    std::shared_ptr<const ViewContents> main_contents, overlay_contents;  // what the batches point into
  };
  std::map<int, Slot> slots;

  ~Impl() {
    for (auto& [id, slot] : slots) {
      for (auto& b : slot.main) b.release();
      for (auto& b : slot.overlay) b.release();
    }
    if (mesh_program) glDeleteProgram(mesh_program);
    if (line_program) glDeleteProgram(line_program);
    if (thin_line_program) glDeleteProgram(thin_line_program);
    quads.release();
    if (circle_program) glDeleteProgram(circle_program);
  }

  void draw_batches(std::vector<GpuBatch>& batches, const glm::mat4& view_projection, const glm::mat4& view,
                    const Viewport& viewport, double pixels_per_unit, bool is_3d, float width_scale,
                    float edge_pixels) {
    const glm::vec2 size(viewport.width, viewport.height);
    // Meshes: opaque ones first, then those that write no depth (ghosts, overlays).
    for (int pass = 0; pass < 2; ++pass)
      for (const GpuBatch& b : batches) {
        if (b.kind != GpuBatch::Mesh || b.depth_write != (pass == 0) || b.count == 0) continue;
        glUseProgram(mesh_program);
        glUniformMatrix4fv(glGetUniformLocation(mesh_program, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
        glUniformMatrix4fv(glGetUniformLocation(mesh_program, "u_view"), 1, GL_FALSE, glm::value_ptr(view));
        glUniform1i(glGetUniformLocation(mesh_program, "u_shaded"), b.shaded ? 1 : 0);
        glDepthMask(b.depth_write ? GL_TRUE : GL_FALSE);
        glBindVertexArray(b.vao);
        glDrawElements(GL_TRIANGLES, b.count, GL_UNSIGNED_INT, nullptr);
      }
    glDepthMask(GL_TRUE);
    for (GpuBatch& b : batches) {
      if (b.kind != GpuBatch::Lines) continue;
      if (b.network->edges.empty() || edge_pixels < b.hide_below_edge_pixels) continue;
      // Level of detail: where edges are a few pixels long, or every line is
      // about a pixel wide anyway, one-pixel lines say the same for a quarter of the vertices.
      const bool thin = edge_pixels < kThinLinesBelowEdgePixels || b.max_width * width_scale <= 1.25f;
      if (thin) {
        if (!b.thin_filled) upload_thin_lines(b);
        glUseProgram(thin_line_program);
        glUniformMatrix4fv(glGetUniformLocation(thin_line_program, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
        glUniform1f(glGetUniformLocation(thin_line_program, "u_depth_bias"), is_3d ? 2e-4f : 0.f);
        glBindVertexArray(b.thin_vao);
        glDrawArrays(GL_LINES, 0, b.thin_count);
        continue;
      }
      if (!b.filled) upload_thick_lines(b, quads);
      glUseProgram(line_program);
      glUniformMatrix4fv(glGetUniformLocation(line_program, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
      glUniform2fv(glGetUniformLocation(line_program, "u_viewport_size"), 1, glm::value_ptr(size));
      glUniform1f(glGetUniformLocation(line_program, "u_depth_bias"), is_3d ? 2e-4f : 0.f);
      glUniform1f(glGetUniformLocation(line_program, "u_width_scale"), width_scale);
      glBindVertexArray(b.vao);
      glDrawElements(GL_TRIANGLES, b.count, GL_UNSIGNED_INT, nullptr);
    }
    for (GpuBatch& b : batches) {
      if (b.kind != GpuBatch::Circles || b.count == 0) continue;
      if (edge_pixels < b.hide_below_edge_pixels) continue;
      if (!b.filled) upload_circles(b, quads);
      glUseProgram(circle_program);
      glUniformMatrix4fv(glGetUniformLocation(circle_program, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
      glUniform2fv(glGetUniformLocation(circle_program, "u_viewport_size"), 1, glm::value_ptr(size));
      glUniform1f(glGetUniformLocation(circle_program, "u_pixels_per_unit"), float(pixels_per_unit));
      glUniform1f(glGetUniformLocation(circle_program, "u_pixel_radius"), b.pixel_radius * std::max(width_scale, 0.5f));
      glUniform1f(glGetUniformLocation(circle_program, "u_ring_width"), b.ring_width * std::max(width_scale, 0.67f));
      glUniform1f(glGetUniformLocation(circle_program, "u_depth_bias"), is_3d ? 4e-4f : 0.f);
      glBindVertexArray(b.vao);
      glDrawElements(GL_TRIANGLES, b.count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

bool Renderer::initialize(std::string* error) {
  try {
    impl_->mesh_program = link_program("mesh", false);
    impl_->line_program = link_program("line", false);
    impl_->thin_line_program = link_program("thin_line", false);
    impl_->circle_program = link_program("circle", false);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
  return true;
}

void Renderer::upload(int slot_id, std::shared_ptr<const ViewContents> contents, bool overlay) {
  Impl::Slot& slot = impl_->slots[slot_id];
  std::vector<GpuBatch>& batches = overlay ? slot.overlay : slot.main;
  std::vector<GpuBatch> previous = std::move(batches);
  batches.clear();
  if (!overlay) slot.kind = contents->kind;
  // Batch k reuses the GL objects of the previous batch k when both are of the same kind.
  auto next = [&](GpuBatch::Kind kind) -> GpuBatch& {
    GpuBatch& batch = batches.emplace_back();
    batch.kind = kind;
    const size_t k = batches.size() - 1;
    if (k < previous.size() && previous[k].kind == kind) batch.adopt_objects(previous[k]);
    return batch;
  };
  for (const auto& mesh : contents->meshes) upload_mesh(mesh, next(GpuBatch::Mesh));
  for (const auto& network : contents->networks) prepare_lines(network, next(GpuBatch::Lines));
  for (const auto& set : contents->circles) prepare_circles(set, next(GpuBatch::Circles));
  for (auto& b : previous) b.release();
  (overlay ? slot.overlay_contents : slot.main_contents) = std::move(contents);
}

void Renderer::draw(int slot_id, const Viewport& viewport, const ViewCamera& camera, int framebuffer_height,
                    float width_scale, float edge_pixels) {
  Impl::Slot& slot = impl_->slots[slot_id];
  const int gl_y = framebuffer_height - viewport.y - viewport.height;
  glViewport(viewport.x, gl_y, viewport.width, viewport.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(viewport.x, gl_y, viewport.width, viewport.height);
  const glm::vec3 background = view_background(slot.kind);
  glClearColor(background.r, background.g, background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  if (camera.is_3d) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  const glm::mat4 view_projection = camera.view_projection(viewport.width, viewport.height);
  const double ppu = camera.is_3d ? 0.0 : camera.plane.pixels_per_unit;
  impl_->draw_batches(slot.main, view_projection, camera.view(), viewport, ppu, camera.is_3d, width_scale, edge_pixels);
  glDisable(GL_DEPTH_TEST);  // hover overlays always on top
  impl_->draw_batches(slot.overlay, view_projection, camera.view(), viewport, ppu, camera.is_3d, 1.0f, 1e9f);
  glDisable(GL_SCISSOR_TEST);
}

std::vector<unsigned char> read_pixels_top_down(int x, int y_bottom, int width, int height) {
  std::vector<unsigned char> pixels(size_t(width) * height * 4), flipped(pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y_bottom, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  const size_t row = size_t(width) * 4;
  for (int r = 0; r < height; ++r)
    std::copy(pixels.begin() + r * row, pixels.begin() + (r + 1) * row, flipped.begin() + (height - 1 - r) * row);
  return flipped;
}

}  // namespace voussoir::viewer
