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
  const ViewContents& view = contents(pane.kind);
  const int width = pane.viewport.width, height = pane.viewport.height;
  pane.camera.fit(view, width, height);
  pane.camera.is_3d = is_3d_view(pane.kind);
  if (pane.camera.is_3d)
    keep_clear_of_rows(pane.camera.orbit, glm::dvec3(view.lo), glm::dvec3(view.hi), width, height, pane.rows);
  else
    keep_clear_of_rows(pane.camera.plane, glm::dvec2(view.lo), glm::dvec2(view.hi), width, height, pane.rows);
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

// The legend's texts and sizes (font size `f`, `room` pixels wide inside the view).
struct LegendLayout {
  std::string title;
  char low[48], middle[48], high[48];
  float margin, text, width, height;  // margins, text size, the bar's width and height
  ImVec2 title_size, low_size, high_size;
  bool show_middle, stacked;
  float middle_width;
  float total;  // rows from the view's bottom edge to the top of the title
};

LegendLayout legend_layout(float f, float room, const std::string& label, const ColorMapping& mapping) {
  LegendLayout l;
  l.margin = 0.6f * f;
  l.text = 0.9f * f;
  l.width = std::min(10.5f * f, room - 2 * l.margin);
  l.height = 0.6f * f;
  l.title = label;
  if (!mapping.note.empty()) l.title += " (" + mapping.note + ")";
  l.title_size = text_size(l.text, l.title, l.width);
  std::snprintf(l.low, sizeof l.low, "%.3g", mapping.value_at(0));
  std::snprintf(l.middle, sizeof l.middle, "%.3g", mapping.value_at(0.5));
  std::snprintf(l.high, sizeof l.high, "%.3g", mapping.value_at(1));
  if (mapping.single_value) std::snprintf(l.low, sizeof l.low, "all %.3g", mapping.lo);
  l.low_size = text_size(l.text, l.low, 0);
  l.high_size = text_size(l.text, l.high, 0);
  l.show_middle = mapping.scale != ColorScale::Linear;
  l.middle_width = l.show_middle ? text_size(l.text, l.middle, 0).x + 0.5f * f : 0;
  l.stacked = l.low_size.x + l.high_size.x + l.middle_width + 0.5f * f > l.width;
  const float labels = l.stacked ? l.low_size.y + l.high_size.y : std::max(l.low_size.y, l.high_size.y);
  l.total = mapping.single_value ? l.margin + std::max(l.low_size.y, l.height) + 2 + l.title_size.y
                                 : l.margin + labels + 2 + l.height + 2 + l.title_size.y;
  return l;
}

// The legend at the bottom left of a view: its label (wrapped) over a
// viridis bar with the low and high values under its ends and, on a log or
// quantile scale, the middle value under its centre; when every value is the
// same, one swatch and that value (no gradient that means nothing). Every
// size follows the font size `f`, and all of it stays inside the view.
void draw_viridis_legend(ImDrawList* draw_list, ImVec2 origin, ImVec2 corner, float f, const std::string& label,
                         const ColorMapping& mapping) {
  ImFont* font = ImGui::GetFont();
  const LegendLayout l = legend_layout(f, corner.x - origin.x, label, mapping);
  if (mapping.single_value) {
    const ImVec2 swatch(origin.x + l.margin, corner.y - l.margin - std::max(l.low_size.y, l.height));
    draw_list->AddText(font, l.text, ImVec2(swatch.x, swatch.y - l.title_size.y - 2), kFaint, l.title.c_str(), nullptr,
                       l.width);
    draw_list->AddRectFilled(swatch, ImVec2(swatch.x + l.height * 1.6f, swatch.y + l.height), to_imgui(viridis(0.5)));
    draw_list->AddText(font, l.text, ImVec2(swatch.x + l.height * 1.6f + 0.4f * f, swatch.y), kFaint, l.low);
    return;
  }
  const float labels = l.stacked ? l.low_size.y + l.high_size.y : std::max(l.low_size.y, l.high_size.y);
  const ImVec2 bar(origin.x + l.margin, corner.y - l.margin - labels - 2 - l.height);
  draw_list->AddText(font, l.text, ImVec2(bar.x, bar.y - l.title_size.y - 2), kFaint, l.title.c_str(), nullptr, l.width);
  const int steps = 16;
  for (int k = 0; k < steps; ++k) {
    const ImU32 ca = to_imgui(viridis(double(k) / steps)), cb = to_imgui(viridis(double(k + 1) / steps));
    draw_list->AddRectFilledMultiColor(ImVec2(bar.x + l.width * k / steps, bar.y),
                                       ImVec2(bar.x + l.width * (k + 1) / steps, bar.y + l.height), ca, cb, cb, ca);
  }
  draw_list->AddRect(bar, ImVec2(bar.x + l.width, bar.y + l.height), IM_COL32(60, 60, 60, 160));
  const float below = bar.y + l.height + 2;
  draw_list->AddText(font, l.text, ImVec2(bar.x, below), kFaint, l.low);
  draw_list->AddText(font, l.text, ImVec2(bar.x + l.width - l.high_size.x, l.stacked ? below + l.low_size.y : below),
                     kFaint, l.high);
  if (l.show_middle && !l.stacked)
    draw_list->AddText(font, l.text, ImVec2(bar.x + 0.5f * (l.width - l.middle_width + 0.5f * f), below), kFaint,
                       l.middle);
}

// A view's name in a pane too small for its title.
const char* short_title(ViewKind kind) {
  switch (kind) {
    case ViewKind::Surface3D: return "3D";
    case ViewKind::Force: return "Force";
    case ViewKind::Blocks: return "Blocks";
    default: return "Form";
  }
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

DecorationLayout layout_decorations(const Viewport& viewport, const ViewContents& contents, float f) {
  DecorationLayout layout;
  const float margin = 0.6f * f, wrap = std::max(1.0f, float(viewport.width) - 2 * margin);
  const float height = float(viewport.height);
  layout.title = contents.title;
  if (text_size(f, layout.title, wrap).y > 1.5f * f && height < 20 * f)
    layout.title = short_title(contents.kind);
  float top = margin + text_size(f, layout.title, wrap).y;
  const float with_note = top + 0.25f * f + text_size(0.9f * f, contents.note, wrap).y;
  layout.note = !contents.note.empty() && with_note <= height / 3;
  if (layout.note) top = with_note;
  layout.rows.top = top + 0.25f * f;
  layout.legend = !contents.empty() && !contents.legend_label.empty();
  if (layout.legend) {
    const float legend = legend_layout(f, float(viewport.width), contents.legend_label, contents.legend).total;
    layout.legend = legend <= height / 4;
    if (layout.legend) layout.rows.bottom = legend;
  }
  return layout;
}

ReservedRows reserved_rows(const Viewport& window_viewport, const ViewContents& contents, double pixel_ratio) {
  const ReservedRows rows = layout_decorations(window_viewport, contents, ImGui::GetFontSize()).rows;
  return {rows.top * pixel_ratio, rows.bottom * pixel_ratio};
}

void draw_view_decorations(ImDrawList* draw_list, const Viewport& viewport, const ViewContents& contents,
                           const SceneGeometry& /*geometry*/) {
  const ImVec2 origin(float(viewport.x), float(viewport.y));
  const ImVec2 corner(float(viewport.x + viewport.width), float(viewport.y + viewport.height));
  const float f = ImGui::GetFontSize(), margin = 0.6f * f, wrap = std::max(1.0f, corner.x - origin.x - 2 * margin);
  const DecorationLayout layout = layout_decorations(viewport, contents, f);
  draw_list->PushClipRect(origin, corner, true);
  ImFont* font = ImGui::GetFont();
  // Title and note wrap at the view's width instead of running past its edge.
  draw_list->AddText(font, f, ImVec2(origin.x + margin, origin.y + margin), kInk, layout.title.c_str(), nullptr, wrap);
  float top = origin.y + margin + text_size(f, layout.title, wrap).y;
  if (layout.note) {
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
  if (layout.legend) draw_viridis_legend(draw_list, origin, corner, f, contents.legend_label, contents.legend);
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
