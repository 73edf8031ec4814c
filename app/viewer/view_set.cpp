#include "app/viewer/view_set.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>

#include "app/viewer/color_map.h"

namespace voussoir::viewer {

int view_slot(ViewKind kind) {
  switch (kind) {
    case ViewKind::Surface3D: return kSurfaceView;
    case ViewKind::Form: return kFormView;
    case ViewKind::Force: return kForceView;
    case ViewKind::Blocks: return kBlocksView;
    default: return kFormView;
  }
}

void ViewSet::set_geometry(const SceneGeometry& geometry, const DisplayOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  geometry_ = geometry;  // assigned in place: same-sized buffers are reused
  options_ = options;
  std::vector<ViewContents> built = build_views(geometry_, options);
  views_.resize(built.size());
  for (size_t k = 0; k < built.size(); ++k) views_[k] = std::make_shared<const ViewContents>(std::move(built[k]));
  const auto built_at = Clock::now();
  for (int slot = 0; slot < static_cast<int>(views_.size()); ++slot) renderer_.upload(slot, views_[slot]);
  const Hover hover = hover_;
  hover_ = {};
  set_hover(hover);
  timings_.build_ms = std::chrono::duration<double, std::milli>(built_at - start).count();
  timings_.upload_ms = std::chrono::duration<double, std::milli>(Clock::now() - built_at).count();
}

void ViewSet::set_hover(const Hover& hover) {
  if (hover == hover_) return;
  hover_ = hover;
  std::vector<ViewContents> overlays = build_hover_overlays(geometry_, hover_, options_);
  for (int slot = 0; slot < kNumViews; ++slot)
    renderer_.upload(slot, std::make_shared<const ViewContents>(std::move(overlays[slot])), true);
}

const ViewContents& ViewSet::contents(ViewKind kind) const { return *views_.at(view_slot(kind)); }

void ViewSet::fit(ViewPane& pane) const {
  pane.camera.fit(contents(pane.kind), pane.viewport.width, pane.viewport.height);
  pane.camera.is_3d = is_3d_view(pane.kind);
  pane.fitted = true;
}

void ViewSet::draw(std::vector<ViewPane>& panes, int framebuffer_height, ImDrawList* draw_list, bool labels) {
  for (ViewPane& pane : panes) {
    if (!pane.fitted) fit(pane);
    // Edge length on screen: exact for 2D views, from the box for the 3D view.
    const ViewContents& view = contents(pane.kind);
    double edge_pixels = 1e9;
    if (view.typical_edge_length > 0) {
      if (pane.camera.is_3d)
        edge_pixels = view.typical_edge_length / std::max(1e-30f, glm::length(view.hi - view.lo)) *
                      std::min(pane.viewport.width, pane.viewport.height);
      else
        edge_pixels = view.typical_edge_length * pane.camera.plane.pixels_per_unit;
    }
    const float width_scale = float(std::clamp(edge_pixels / 14.0, 0.3, 1.0));
    renderer_.draw(view_slot(pane.kind), pane.viewport, pane.camera, framebuffer_height, width_scale,
                   float(edge_pixels));
    if (!draw_list) continue;
    draw_view_guides(draw_list, pane.viewport, contents(pane.kind), pane.camera);
    if (labels) draw_view_decorations(draw_list, pane.viewport, contents(pane.kind), geometry_);
  }
}

namespace {

const ImU32 kInk = IM_COL32(40, 42, 48, 255), kFaint = IM_COL32(110, 112, 120, 255);

// Text wrapped at `wrap` pixels in the current font, at `size` pixels.
ImVec2 text_size(float size, const std::string& text, float wrap) {
  return ImGui::GetFont()->CalcTextSizeA(size, 1e9f, wrap, text.c_str());
}

ImU32 to_imgui(const Rgb& c) { return IM_COL32(int(c[0] * 255), int(c[1] * 255), int(c[2] * 255), 255); }

// The legend at the bottom left of a view: its label (wrapped) over a
// viridis bar with the low and high values under its ends and, on a log or
// quantile scale, the middle value under its centre; when every value is the
// same, one swatch and that value (no gradient that means nothing). Every
// size follows the font size `f`, and all of it stays inside the view.
void draw_viridis_legend(ImDrawList* draw_list, ImVec2 origin, ImVec2 corner, float f, const std::string& label,
                         const ColorMapping& mapping) {
  ImFont* font = ImGui::GetFont();
  const float margin = 0.6f * f, text = 0.9f * f;
  const float width = std::min(10.5f * f, corner.x - origin.x - 2 * margin), height = 0.6f * f;
  std::string title = label;
  if (!mapping.note.empty()) title += " (" + mapping.note + ")";
  const ImVec2 title_size = text_size(text, title, width);
  char low[48], middle[48], high[48];
  std::snprintf(low, sizeof low, "%.3g", mapping.value_at(0));
  std::snprintf(middle, sizeof middle, "%.3g", mapping.value_at(0.5));
  std::snprintf(high, sizeof high, "%.3g", mapping.value_at(1));
  if (mapping.single_value) {
    std::snprintf(low, sizeof low, "all %.3g", mapping.lo);
    const ImVec2 value_size = text_size(text, low, 0);
    const ImVec2 swatch(origin.x + margin, corner.y - margin - std::max(value_size.y, height));
    draw_list->AddText(font, text, ImVec2(swatch.x, swatch.y - title_size.y - 2), kFaint, title.c_str(), nullptr, width);
    draw_list->AddRectFilled(swatch, ImVec2(swatch.x + height * 1.6f, swatch.y + height), to_imgui(viridis(0.5)));
    draw_list->AddText(font, text, ImVec2(swatch.x + height * 1.6f + 0.4f * f, swatch.y), kFaint, low);
    return;
  }
  const ImVec2 low_size = text_size(text, low, 0), high_size = text_size(text, high, 0);
  const bool show_middle = mapping.scale != ColorScale::Linear;
  const float middle_width = show_middle ? text_size(text, middle, 0).x + 0.5f * f : 0;
  const bool stacked = low_size.x + high_size.x + middle_width + 0.5f * f > width;
  const float labels = stacked ? low_size.y + high_size.y : std::max(low_size.y, high_size.y);
  const ImVec2 bar(origin.x + margin, corner.y - margin - labels - 2 - height);
  draw_list->AddText(font, text, ImVec2(bar.x, bar.y - title_size.y - 2), kFaint, title.c_str(), nullptr, width);
  const int steps = 16;
  for (int k = 0; k < steps; ++k) {
    const ImU32 ca = to_imgui(viridis(double(k) / steps)), cb = to_imgui(viridis(double(k + 1) / steps));
    draw_list->AddRectFilledMultiColor(ImVec2(bar.x + width * k / steps, bar.y),
                                       ImVec2(bar.x + width * (k + 1) / steps, bar.y + height), ca, cb, cb, ca);
  }
  draw_list->AddRect(bar, ImVec2(bar.x + width, bar.y + height), IM_COL32(60, 60, 60, 160));
  const float below = bar.y + height + 2;
  draw_list->AddText(font, text, ImVec2(bar.x, below), kFaint, low);
  draw_list->AddText(font, text, ImVec2(bar.x + width - high_size.x, stacked ? below + low_size.y : below), kFaint, high);
  if (show_middle && !stacked)
    draw_list->AddText(font, text, ImVec2(bar.x + 0.5f * (width - middle_width + 0.5f * f), below), kFaint, middle);
}

// Lines of text at the bottom right, right-aligned, ending `bottom` pixels up.
void draw_scale_notes(ImDrawList* draw_list, ImVec2 origin, ImVec2 corner, float f, float bottom,
                      const std::vector<std::string>& notes) {
  const float text = 0.85f * f, wrap = std::max(1.0f, 0.7f * (corner.x - origin.x));
  float y = corner.y - bottom;
  for (auto note = notes.rbegin(); note != notes.rend(); ++note) {
    const ImVec2 size = text_size(text, *note, wrap);
    y -= size.y;
    const ImVec2 at(corner.x - 0.6f * f - size.x, y);
    // On a light backing: the notes often sit over the model.
    draw_list->AddRectFilled(ImVec2(at.x - 2, at.y), ImVec2(at.x + size.x + 2, at.y + size.y), IM_COL32(255, 255, 255, 170));
    draw_list->AddText(ImGui::GetFont(), text, at, kInk, note->c_str(), nullptr, wrap);
  }
}

// The triad's arm length: 1.7 text heights, within a tenth of the pane.
float triad_radius(float f, ImVec2 origin, ImVec2 corner) {
  return std::min(1.7f * f, 0.1f * std::min(corner.x - origin.x, corner.y - origin.y));
}

void draw_axes_triad(ImDrawList* draw_list, ImVec2 origin, ImVec2 corner, float f, const glm::mat4& view) {
  const float radius = triad_radius(f, origin, corner), letter = 0.8f * f;
  // Room for an arm and its letter in every direction, inside the margin.
  const float inset = 0.6f * f + 1.25f * radius + 0.6f * letter;
  const ImVec2 centre(corner.x - inset, corner.y - inset);
  struct Axis {
    glm::vec3 direction;
    ImU32 color;
    const char* name;
  };
  const Axis axes[3] = {{{1, 0, 0}, IM_COL32(214, 39, 40, 255), "x"},
                        {{0, 1, 0}, IM_COL32(44, 160, 44, 255), "y"},
                        {{0, 0, 1}, IM_COL32(31, 90, 220, 255), "z"}};
  // Farthest first, so the arm towards the viewer is on top.
  int order[3] = {0, 1, 2};
  glm::vec3 eye_space[3];
  for (int k = 0; k < 3; ++k) eye_space[k] = glm::mat3(view) * axes[k].direction;
  std::sort(order, order + 3, [&](int a, int b) { return eye_space[a].z < eye_space[b].z; });
  for (int k : order) {
    const ImVec2 arm(eye_space[k].x * radius, -eye_space[k].y * radius);
    const ImVec2 end(centre.x + arm.x, centre.y + arm.y);
    draw_list->AddLine(centre, end, axes[k].color, std::max(1.5f, 0.14f * f));
    const ImVec2 size = text_size(letter, axes[k].name, 0);
    const ImVec2 at(centre.x + 1.25f * arm.x - 0.5f * size.x, centre.y + 1.25f * arm.y - 0.5f * size.y);
    draw_list->AddText(ImGui::GetFont(), letter, at, axes[k].color, axes[k].name);
  }
}

}  // namespace

void draw_view_guides(ImDrawList* draw_list, const Viewport& viewport, const ViewContents& contents,
                      const ViewCamera& camera) {
  if (contents.empty()) return;
  const ImVec2 origin(float(viewport.x), float(viewport.y));
  const ImVec2 corner(float(viewport.x + viewport.width), float(viewport.y + viewport.height));
  const float f = ImGui::GetFontSize();
  draw_list->PushClipRect(origin, corner, true);
  if (contents.show_axes && camera.is_3d) draw_axes_triad(draw_list, origin, corner, f, camera.view());
  for (const ViewLabel& label : contents.labels) {
    glm::dvec3 at;
    if (camera.is_3d) {
      at = camera.orbit.world_to_screen(glm::dvec3(label.position), viewport.width, viewport.height);
      if (at.z < -1 || at.z > 1) continue;
    } else {
      const glm::dvec2 p = camera.plane.world_to_screen(glm::dvec2(label.position), viewport.width, viewport.height);
      at = {p.x, p.y, 0};
    }
    const ImVec2 size = text_size(0.85f * f, label.text, 0);
    const ImVec2 corner_at(origin.x + float(at.x) + 0.4f * f, origin.y + float(at.y) - 0.5f * size.y);
    draw_list->AddRectFilled(ImVec2(corner_at.x - 2, corner_at.y), ImVec2(corner_at.x + size.x + 2, corner_at.y + size.y),
                             IM_COL32(255, 255, 255, 170), 2.0f);
    draw_list->AddText(ImGui::GetFont(), 0.85f * f, corner_at, kInk, label.text.c_str());
  }
  draw_list->PopClipRect();
}

void draw_view_decorations(ImDrawList* draw_list, const Viewport& viewport, const ViewContents& contents,
                           const SceneGeometry& /*geometry*/) {
  const ImVec2 origin(float(viewport.x), float(viewport.y));
  const ImVec2 corner(float(viewport.x + viewport.width), float(viewport.y + viewport.height));
  const float f = ImGui::GetFontSize(), margin = 0.6f * f, wrap = std::max(1.0f, corner.x - origin.x - 2 * margin);
  draw_list->PushClipRect(origin, corner, true);
  ImFont* font = ImGui::GetFont();
  // Title and note wrap at the view's width instead of running past its edge.
  draw_list->AddText(font, f, ImVec2(origin.x + margin, origin.y + margin), kInk, contents.title.c_str(), nullptr, wrap);
  float top = origin.y + margin + text_size(f, contents.title, wrap).y;
  if (!contents.note.empty()) {
    draw_list->AddText(font, 0.9f * f, ImVec2(origin.x + margin, top + 0.25f * f), kFaint, contents.note.c_str(), nullptr,
                       wrap);
    top += 0.25f * f + text_size(0.9f * f, contents.note, wrap).y;
  }
  if (contents.empty() && !contents.empty_message.empty()) {
    const ImVec2 size = text_size(f, contents.empty_message, wrap);
    const float y = std::max(top + 0.5f * f, 0.5f * (origin.y + corner.y - size.y));
    draw_list->AddText(font, f, ImVec2(0.5f * (origin.x + corner.x - size.x), y), kFaint,
                       contents.empty_message.c_str(), nullptr, wrap);
  }
  // Legend of what the view is coloured by (view_builder.h sets it).
  if (!contents.empty() && !contents.legend_label.empty())
    draw_viridis_legend(draw_list, origin, corner, f, contents.legend_label, contents.legend);
  // The arrows' scales, over the axes triad.
  if (!contents.empty() && !contents.scale_notes.empty()) {
    const float triad = contents.show_axes ? 2.5f * triad_radius(f, origin, corner) + 0.96f * f : 0;
    draw_scale_notes(draw_list, origin, corner, f, margin + triad, contents.scale_notes);
  }
  draw_list->AddRect(origin, corner, IM_COL32(170, 172, 178, 255));
  draw_list->PopClipRect();
}

void load_ui_font(float size_pixels) {
  ImGuiIO& io = ImGui::GetIO();
  const char* path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (std::ifstream(path).good()) {
    ImFontConfig config;
    config.OversampleH = 2;
    if (io.Fonts->AddFontFromFileTTF(path, size_pixels, &config)) return;
  }
  io.Fonts->AddFontDefault();
}

}  // namespace voussoir::viewer
