// The ImGui side panel of the viewer: a fixed header (scene, buttons, a
// status line and a step row whose height never changes, so a message that
// comes or goes moves no button) over a scrolling body (editing, pipeline
// steps, display, quality figures with the force-density histogram). The
// pipeline steps' controls are in viewer_pipeline_panel.cpp.

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/panel_widgets.h"
#include "app/viewer/viewer_app.h"

namespace voussoir::viewer {

namespace {

// One row per figure of a report part that has it: the label, and the value at the right edge.
template <size_t N>
void report_figures(const nlohmann::json& part, const char* const (&figures)[N][2]) {
  for (const auto& [key, label] : figures) {
    if (!part.contains(key) || !part[key].is_number()) continue;
    char value[32];
    std::snprintf(value, sizeof value, "%.4g", part[key].template get<double>());
    const float value_width = ImGui::CalcTextSize(value).x;
    const float room = ImGui::GetContentRegionAvail().x - value_width - ImGui::GetStyle().ItemSpacing.x;
    ImGui::TextUnformatted(elide_left(label, room, text_width).c_str());
    ImGui::SameLine(ImGui::GetContentRegionMax().x - value_width);
    ImGui::TextUnformatted(value);
  }
}

// A part of the report (its "pattern" in the heading), when the scene has it.
template <size_t N>
void report_part(const nlohmann::json& report, const char* key, const std::string& heading,
                 const char* const (&figures)[N][2], bool with_pattern = true) {
  if (!report.is_object() || !report.contains(key) || !report[key].is_object()) return;
  const nlohmann::json& part = report[key];
  ImGui::Separator();
  wrapped_text(with_pattern ? heading + part.value("pattern", std::string("?")) : heading);
  report_figures(part, figures);
}

// The last item's rectangle (window pixels) under `name` in `rects`.
void note_rect(nlohmann::json& rects, const char* name) {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  rects[name] = {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
}

const char* scale_name(ColorScale scale) {
  return scale == ColorScale::Log ? "log" : scale == ColorScale::Quantile ? "quantile" : "linear";
}

const ImVec4 kError(0.75f, 0.1f, 0.1f, 1);
const ImVec4 kStatus(0.1f, 0.35f, 0.6f, 1);

// Figures the last pipeline step wrote into the scene's report (best-fit:
// Panozzo Table 1's Err. and d_H; smoothing and remeshing: their residuals),
// then the form diagram's, the blocks' and the TNA steps' own parts.
void draw_report_figures(const nlohmann::json& report) {
  const char* figures[][2] = {{"hausdorff_normalized", "distance to target / diagonal (d_H)"},
                              {"max_relative_residual", "equilibrium error (report)"},
                              {"reciprocal_max_angle_deg", "force diagram angle error (deg)"},
                              {"final_relative_residual", "smoothing residual (CIMC)"},
                              {"mean_interior_force_density_before", "mean q before"},
                              {"mean_interior_force_density_after", "mean q after"},
                              {"iterations", "iterations"},
                              {"seconds", "seconds"}};
  const char* step_key = report.contains("command") ? "command" : "solved";
  if (report.is_object() && report.contains(step_key) && report[step_key].is_string()) {
    ImGui::Separator();
    wrapped_text("last step: " + report[step_key].get<std::string>());
    report_figures(report, figures);
  }
  // The form diagram's own figures (Panozzo Sec. 4.2; docs/form-diagrams.md).
  {
    const char* form_figures[][2] = {{"vertices", "form diagram vertices"},
                                     {"gamma_quad_share", "share of quads (faces of Gamma)"},
                                     {"cell_quad_share", "share of quads (cells of Gamma_+)"},
                                     {"edge_length_share_in_range", "edges 0.6-1.5 h long"},
                                     {"angle_mean_deg", "edge to field angle, mean"},
                                     {"angle_p95_deg", "edge to field angle, p95"},
                                     {"singularities", "singular points"},
                                     {"field_energy", "field smoothness (Panozzo Eq. 8-9)"},
                                     {"seconds", "seconds (T_Gamma+)"}};
    report_part(report, "form_diagram", "form diagram: ", form_figures);
  }
  // The blocks' figures (Panozzo Sec. 6, Table 1's #B and T_tess).
  {
    const char* block_figures[][2] = {{"blocks", "blocks (#B)"},
                                      {"support_blocks", "on supports"},
                                      {"sliding_chains", "strips that could slide"},
                                      {"volume_ratio", "volume / shell volume"},
                                      {"max_interface_nonplanarity", "joints out of plane"},
                                      {"seconds_tessellation", "seconds (T_tess)"}};
    report_part(report, "blocks", "blocks pattern: ", block_figures);
  }
  // The TNA steps' own figures (docs/tna.md).
  {
    const char* horizontal_figures[][2] = {{"max_angle_deg", "largest angle (deg)"},
                                           {"iterations", "iterations"},
                                           {"min_force_density", "q min"},
                                           {"max_force_density", "q max"}};
    report_part(report, "horizontal", "horizontal equilibrium", horizontal_figures, false);
    const char* vertical_figures[][2] = {{"scale", "scale of q"}, {"highest_height", "highest vertex z"}};
    report_part(report, "vertical", "vertical equilibrium", vertical_figures, false);
    const char* self_weight_figures[][2] = {{"density", "rho"},
                                            {"thickness_min", "thickness min"},
                                            {"thickness_max", "thickness max"},
                                            {"iterations", "equilibrium solves"},
                                            {"load_residual", "load residual"}};
    report_part(report, "self_weight", "self-weight", self_weight_figures, false);
  }
}

}  // namespace

void ViewerApp::draw_panels() {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(float(panel_width), io.DisplaySize.y));
  ImGui::Begin("Voussoir", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollbar |
                   ImGuiWindowFlags_NoScrollWithMouse);
  draw_scene_header();
  ImGui::Separator();
  // The body scrolls; the header above stays.
  body_top = ImGui::GetCursorScreenPos().y;
  ImGui::BeginChild("body", ImVec2(0, 0), false);
  draw_edit_panel();
  draw_pipeline_panel();
  draw_display_panel();
  draw_quality_panel();
  const float scroll = ImGui::GetScrollY();
  if (std::abs(scroll - body_scroll) >= 1.0f) {
    body_scroll = scroll;
    session.log_event({{"event", "panel_scroll"}, {"scroll", scroll}, {"scroll_max", ImGui::GetScrollMaxY()}});
  }
  ImGui::EndChild();
  ImGui::End();

  draw_path_dialogs();
  draw_questions();
  draw_help();
  draw_hover_tooltip();
}

void ViewerApp::draw_scene_header() {
  const SceneGeometry& g = session.geometry();
  const float width = ImGui::GetContentRegionAvail().x;
  // The path on one line, shortened from the left; the whole of it in the tooltip.
  const std::string name = session.path().empty() ? std::string("(no scene)") : session.path();
  const std::string mark = std::string(compas_source.empty() ? "" : "  (COMPAS)") + (session.dirty() ? "  * unsaved" : "");
  ImGui::TextUnformatted((elide_left(name, width - text_width(mark), text_width) + mark).c_str());
  item_tooltip(compas_source.empty() ? name.c_str()
                                     : (name + "\nopened from a COMPAS FormDiagram: Save writes a Voussoir scene "
                                               "beside it, Export COMPAS... a FormDiagram").c_str());
  ImGui::Text("%d vertices   %d edges", g.num_vertices(), g.num_edges());
  ImGui::Text("%d faces   %zu supports", g.num_faces(), session.scene().supports.size());
  draw_file_buttons(width);
  draw_status_line(width);
  draw_step_row();
}

// Open, Recent, Save, Save as; Screenshot, Export, Undo, Redo, help.
void ViewerApp::draw_file_buttons(float width) {
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float quarter = (width - 3 * spacing) / 4;
  if (ImGui::Button("Open...", ImVec2(quarter, 0))) {
    open_dialog = true;
    dialog_path = session.path();
  }
  item_tooltip("Open a scene (Ctrl+O); dropping a .json onto the window opens it too");
  ImGui::SameLine();
  if (ImGui::Button("Recent", ImVec2(quarter, 0))) ImGui::OpenPopup("recent scenes");
  if (ImGui::BeginPopup("recent scenes")) {
    const std::vector<std::string> scenes = recent.existing();
    if (scenes.empty()) ImGui::TextDisabled("no recent scenes");
    for (const std::string& path : scenes)
      if (ImGui::Selectable(elide_left(path, 460, text_width).c_str())) request({PendingAction::Open, path});
    ImGui::EndPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Save", ImVec2(quarter, 0))) save_or_ask();
  item_tooltip(compas_source.empty() ? "Save the scene (Ctrl+S)"
                                     : "Save the scene (Ctrl+S): as a Voussoir scene beside the COMPAS file");
  ImGui::SameLine();
  if (ImGui::Button("Save as...", ImVec2(quarter, 0))) ask_save_as();
  const float fifth = (width - 4 * spacing) / 5;
  if (ImGui::Button("Screenshot", ImVec2(fifth * 1.4f, 0))) requested_screenshot = -1;
  item_tooltip("A PNG of the window, beside the scene (F12); Shift+F12: the view under the mouse");
  ImGui::SameLine();
  if (ImGui::Button("Export", ImVec2(fifth, 0))) {
    export_dialog = true;
    dialog_path = path_beside_scene(session.path(), ".glb", "voussoir.glb");
  }
  item_tooltip("Export the views as glTF for Blender or three.js (Ctrl+E), beside the scene by default");
  ImGui::SameLine();
  ImGui::BeginDisabled(!session.can_undo());
  if (ImGui::Button("Undo", ImVec2(fifth * 0.8f, 0))) session.undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!session.can_redo());
  if (ImGui::Button("Redo", ImVec2(fifth * 0.8f, 0))) session.redo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("?", ImVec2(-1, 0))) show_help = !show_help;
  item_tooltip("Keys and mouse (F1)");
}

// The status line: three lines kept whether or not there is a message; a
// longer one loses its middle here (the tooltip has all of it).
void ViewerApp::draw_status_line(float width) {
  status_top = ImGui::GetCursorScreenPos().y;
  const int lines = 3;
  const float line = ImGui::GetTextLineHeight();
  ImGui::BeginChild("status", ImVec2(0, lines * line + ImGui::GetStyle().ItemSpacing.y), false,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  const bool recent_message =
      !message.empty() && std::chrono::steady_clock::now() - message_time < std::chrono::seconds(15);
  if (recent_message) {
    std::string shown = message;
    for (float budget = lines * width; budget > width &&
                                       ImGui::CalcTextSize(shown.c_str(), nullptr, false, width).y > lines * line + 1;
         budget *= 0.9f)
      shown = elide_middle(message, budget, text_width);
    wrapped_text(shown, message_is_error ? &kError : &kStatus);
  }
  ImGui::EndChild();
  if (recent_message) item_tooltip(message.c_str());
}

// The step row: progress and Cancel while a step runs, the same row greyed otherwise.
void ViewerApp::draw_step_row() {
  char overlay[128] = "no step running";
  float fraction = 0;
  if (job.running()) {
    const std::string stage = job.stage();
    std::snprintf(overlay, sizeof overlay, "%s%s%s  %.1f s", job.label().c_str(), stage.empty() ? "" : ": ",
                  stage.c_str(), job.seconds());
    const float p = job.progress();
    fraction = p >= 0 ? p : float(std::fmod(job.seconds() * 0.5, 1.0));
  }
  ImGui::BeginDisabled(!job.running());
  ImGui::ProgressBar(fraction, ImVec2(-80, 0), overlay);
  ImGui::SameLine();
  ImGui::BeginDisabled(job.cancelling());
  if (ImGui::Button(job.cancelling() ? "..." : "Cancel", ImVec2(-1, 0))) {
    job.cancel();
    say(job.label() + ": cancelling at the next iteration");
  }
  ImGui::EndDisabled();
  ImGui::EndDisabled();
}

void ViewerApp::draw_edit_panel() {
  const SceneGeometry& g = session.geometry();
  if (!ImGui::CollapsingHeader("Edit the surface (Liu Sec. 5)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::BeginDisabled(!g.has_weights());
  if (ImGui::RadioButton("Drag power circles (1)", mode == EditMode::Weights)) mode = EditMode::Weights;
  ImGui::EndDisabled();
  item_tooltip("Drag a circle's ring in the form view: its weight becomes the radius squared; the surface "
               "follows at once (Liu et al. 2013 Sec. 5)");
  ImGui::SameLine();
  if (ImGui::RadioButton("Supports (3)", mode == EditMode::Supports)) mode = EditMode::Supports;
  item_tooltip("Click a vertex in the form view to support it or free it");
  if (ImGui::RadioButton("Move vertices (2)", mode == EditMode::MoveVertices)) mode = EditMode::MoveVertices;
  ImGui::SameLine();
  if (ImGui::RadioButton("Inspect (4)", mode == EditMode::Inspect)) mode = EditMode::Inspect;
  float sigma_log = float(std::log10(sigma_fraction));
  const std::string spread = fitted_label("spread", 160);
  if (ImGui::SliderFloat(spread.c_str(), &sigma_log, -4.0f, 0.5f, "")) sigma_fraction = std::pow(10.0, double(sigma_log));
  if (ImGui::IsItemHovered() || ImGui::IsItemActive()) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "How far a weight change spreads to the neighbouring weights: to the right, further.\n"
                  "(Liu Sec. 5: dw(p) = exp(-|p - p*|^2 / sigma) dw(p*), sigma = %.3g x diagonal^2 = %.2g)",
                  sigma_fraction, sigma());
    ImGui::SetTooltip("%s", text);
  }
  int solver = session.live_solver == LiveSolver::MeshFromWeights ? 0 : 1;
  ImGui::SetNextItemWidth(-1);
  const char* solvers[] = {"edges may flip (regular triangulation)", "edges stay (fixed triangulation, fallback)"};
  if (ImGui::Combo("##solver", &solver, solvers, 2))
    session.live_solver = solver == 0 ? LiveSolver::MeshFromWeights : LiveSolver::FixedTriangulation;
  item_tooltip("How the surface follows a weight: re-triangulating where the power diagram changes (Liu Sec. 3), "
               "or keeping the triangles, where an edge that should flip gets no force");
  ImGui::Checkbox("Keep the triangulation (Liu Eq. 15)", &session.keep_topology);
  item_tooltip("Weight drags change the weights as little as possible while no edge flips (Liu Eq. 15: "
               "min sum (w - w_desired)^2 with every Hodge star > 0); an edit that cannot is refused");
  // A refused edit says why here, where the drag is.
  const SolveStatus& status = session.status();
  if (!status.success && !status.message.empty()) wrapped_text(status.message, &kError);
}

// What the networks are coloured by, the scale and the range (color_map.h).
bool ViewerApp::draw_color_controls() {
  ColorOptions& colors = display.colors;
  bool changed = false;
  static const std::pair<ColorQuantity, const char*> kQuantities[] = {
      {ColorQuantity::ForceDensity, "force density q"},
      {ColorQuantity::HorizontalForce, "horizontal force q x plan length"},
      {ColorQuantity::AxialForce, "axial force q x length"}};
  const std::string colour_by = fitted_label("colour by", 160);
  const char* current = kQuantities[0].second;
  for (const auto& [quantity, name] : kQuantities)
    if (quantity == colors.quantity) current = name;
  if (ImGui::BeginCombo(colour_by.c_str(), current)) {
    for (const auto& [quantity, name] : kQuantities)
      if (ImGui::Selectable(name, quantity == colors.quantity)) colors.quantity = quantity, changed = true;
    ImGui::EndCombo();
  }
  item_tooltip("Force density: force per unit of length. Horizontal force: the force's horizontal part, the "
               "length of the edge in the force diagram. Axial force: the thrust along the edge");
  int scale = static_cast<int>(colors.scale);
  changed |= ImGui::RadioButton("linear", &scale, 0);
  note_rect(display_controls, "linear");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("log", &scale, 1);
  note_rect(display_controls, "log");
  item_tooltip("Equal ratios get equal steps of colour: one large value does not darken the rest");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("quantile", &scale, 2);
  note_rect(display_controls, "quantile");
  item_tooltip("Each colour band holds about as many edges");
  colors.scale = static_cast<ColorScale>(scale);
  bool own_range = colors.range.has_value();
  if (ImGui::Checkbox("Own colour range", &own_range)) {
    changed = true;
    if (own_range) {
      const ColorMapping data = edge_color_mapping(session.geometry(), {colors.quantity, colors.scale, std::nullopt});
      colors.range = std::array<double, 2>{data.lo, data.single_value ? data.lo + 1 : data.hi};
    } else {
      colors.range.reset();
    }
  }
  item_tooltip("Values below the low end take its colour, above the high end its colour");
  if (colors.range) {
    float range[2] = {float((*colors.range)[0]), float((*colors.range)[1])};
    const std::string label = fitted_label("low, high", 160);
    if (ImGui::InputFloat2(label.c_str(), range, "%.4g")) {
      colors.range = std::array<double, 2>{range[0], range[1]};
      changed = true;
    }
  }
  return changed;
}

// The 3D view's orientation, scale, force arrows and thickness (surface_guides.h).
bool ViewerApp::draw_guide_controls() {
  const SceneGeometry& g = session.geometry();
  GuideOptions& guides = display.guides;
  bool changed = ImGui::Checkbox("Axes", &guides.axes);
  note_rect(display_controls, "axes");
  item_tooltip("The x (red), y (green) and z (blue) directions, bottom right of the 3D view");
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Grid", &guides.ground_grid);
  note_rect(display_controls, "grid");
  item_tooltip("A ground grid at the lowest support; its spacing (1, 2 or 5 x 10^k) is shown by the scale bar");
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Scale bar", &guides.scale_bar);
  note_rect(display_controls, "scale_bar");
  item_tooltip("A bar on the ground with its length in scene units and the grid's spacing");
  changed |= ImGui::Checkbox("Loads", &guides.loads);
  item_tooltip("Arrows pushing down onto the loaded vertices, as long as the load (the scale is written in the view)");
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Reactions", &guides.reactions);
  item_tooltip("Arrows pushing into the supports: the force each support gives, vertical and horizontal, from the "
               "force densities, heights and loads");
  if (!g.thickness_source.empty()) {
    changed |= ImGui::Checkbox("Thickness (intrados, extrados)", &guides.thickness);
    item_tooltip(("The shell's faces at half its thickness below and above the surface, along the normals (from " +
                  g.thickness_source + ")").c_str());
  }
  return changed;
}

// The Display section's controls where they are drawn, logged when they move,
// and each change of its options, logged in the frame that draws it.
void ViewerApp::draw_display_panel() {
  display_controls = nlohmann::json::object();
  const bool open = ImGui::CollapsingHeader("Display");
  note_rect(display_controls, "header");
  if (open) draw_display_controls();
  if (display_controls != logged_display_controls) {
    logged_display_controls = display_controls;
    session.log_event({{"event", "controls"}, {"section", "display"}, {"open", open}, {"rects", display_controls}});
  }
}

void ViewerApp::draw_display_controls() {
  const SceneGeometry& g = session.geometry();
  bool changed = false;
  changed |= draw_color_controls();
  changed |= ImGui::Checkbox("Surface coloured too", &display.surface_colored_by_force_density);
  item_tooltip("Each vertex in the colour of the mean of its edges' values (the quantity chosen above)");
  changed |= ImGui::Checkbox("Target ghost", &display.show_target_ghost);
  item_tooltip("The best-fit target surface, translucent blue");
  changed |= ImGui::Checkbox("Power diagram", &display.show_power_diagram);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Power circles", &display.show_power_circles);
  item_tooltip("One circle per weighted vertex, of radius sqrt(weight): drag them to edit");
  changed |= ImGui::Checkbox("Vertices", &display.show_vertices);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Direction field", &display.show_field);
  item_tooltip("The directions the form diagram follows (crosses), with their singular points (red: +1/4, "
               "blue: -1/4)");
  changed |= draw_guide_controls();
  const std::string width = fitted_label("edge width", 160);
  changed |= ImGui::SliderFloat(width.c_str(), &display.max_edge_width, 1.0f, 12.0f, "%.1f px");
  item_tooltip("Width of the edge with the largest force density");
  ImGui::Checkbox("Blocks view", &show_blocks_slot);
  if (show_blocks_slot && g.has_blocks()) {
    // One colour per block, or by any per-block quantity the scene has (mass, volume, ...).
    const std::vector<BlockQuantity>& quantities = g.blocks.quantities;
    std::string current = "one colour per block";
    if (display.block_coloring == BlockColoring::Quantity) current = "by " + display.block_quantity;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##block colouring", current.c_str())) {
      if (ImGui::Selectable("one colour per block", display.block_coloring == BlockColoring::PerBlock)) {
        display.block_coloring = BlockColoring::PerBlock;
        changed = true;
      }
      for (const BlockQuantity& quantity : quantities) {
        const bool selected = display.block_coloring == BlockColoring::Quantity && display.block_quantity == quantity.name;
        if (ImGui::Selectable(("by " + quantity.name).c_str(), selected)) {
          display.block_coloring = BlockColoring::Quantity;
          display.block_quantity = quantity.name;
          changed = true;
        }
      }
      ImGui::EndCombo();
    }
    changed |= ImGui::SliderFloat("explode", &display.block_explode, 0.0f, 1.5f, "%.2f");
    item_tooltip("Blocks move away from the assembly's centroid by this factor");
    changed |= ImGui::Checkbox("Block edges", &display.show_block_edges);
    if (g.stand) changed |= ImGui::Checkbox("Interface forces", &display.show_interface_forces);
  }
  if (changed) {
    shown_version = -1;
    const GuideOptions& guides = display.guides;
    session.log_event({{"event", "display"}, {"scale", scale_name(display.colors.scale)}, {"axes", guides.axes},
                       {"grid", guides.ground_grid}, {"scale_bar", guides.scale_bar}, {"loads", guides.loads},
                       {"reactions", guides.reactions}, {"thickness", guides.thickness}});
  }
  if (ImGui::Button("Fit views (F)", ImVec2(-1, 0))) fit_all();
}

void ViewerApp::draw_quality_panel() {
  if (!ImGui::CollapsingHeader("Quality", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const SceneGeometry& g = session.geometry();
  const Scene& scene = session.scene();
  const SolveStatus& status = session.status();
  wrapped_text("solver: " + status.solver);
  if (!session.live_session_unavailable().empty() && status.kind == SurfaceSolver::MeshFromWeights)
    wrapped_text("(no live session: " + session.live_session_unavailable() + ")");
  if (!status.success) wrapped_text(status.message, &kError);
  else if (!status.message.empty()) wrapped_text(status.message);
  if (g.has_residual) ImGui::Text("equilibrium error  %.2e", g.max_relative_residual);
  item_tooltip("The largest out-of-balance vertical force at a vertex, over its load (Liu Eq. 2)");
  if (g.reactions.rows() > 0 && g.total_load != 0) {
    ImGui::Text("reactions  %.4g of load %.4g", g.total_vertical_reaction, g.total_load);
    item_tooltip("The supports' vertical reactions added up, against all the loads: equal when every free vertex "
                 "is in equilibrium (Display > Reactions draws them)");
  }
  if (g.has_weights()) {
    ImGui::Text("non-regular edges  %d", g.negative_hodge_stars);
    item_tooltip("Edges the weights would flip: their Hodge star (force density) is negative");
    ImGui::Text("hidden vertices  %zu", g.hidden_vertices.size());
    item_tooltip("Vertices whose power cell is empty: in no triangle, they carry no force (Liu Sec. 3.2). They are "
                 "ringed in purple in the form and 3D views; a larger weight brings one back.");
    if (!g.hidden_vertices.empty()) {
      std::string list;
      for (int v : g.hidden_vertices) list += (list.empty() ? "" : ", ") + std::to_string(v);
      const ImVec4 hidden(0.45f, 0.10f, 0.80f, 1.0f);
      wrapped_text("  " + list, &hidden);
    }
  }
  ImGui::Text("solve %.2f ms   views %.2f ms", status.milliseconds,
              views.last_update().build_ms + views.last_update().upload_ms);
  ImGui::Text("frame %.1f ms (%.0f fps)", average_frame_ms, average_frame_ms > 0 ? 1000.0 / average_frame_ms : 0.0);
  item_tooltip("solve: the last edit's solver; views: rebuilding what the views draw after it; frame: the mean "
               "time of a frame (CPU and GPU overlap)");
  if (g.has_force_densities) {
    const Histogram histogram = force_density_histogram(g, 24);
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "force densities (%d edges)", g.num_edges());
    ImGui::PlotHistogram("##q", histogram.counts.data(), int(histogram.counts.size()), 0, overlay, 0.0f, FLT_MAX,
                         ImVec2(ImGui::GetContentRegionAvail().x, 90));
    char max_text[32];
    std::snprintf(max_text, sizeof max_text, "max %.3g", histogram.max);
    ImGui::Text("q min %.3g", histogram.min);
    ImGui::SameLine(ImGui::GetContentRegionMax().x - text_width(max_text));
    ImGui::TextUnformatted(max_text);
  }
  if (g.has_force_diagram()) wrapped_text("force diagram: " + force_diagram_source_name(g.force_diagram_source));
  draw_report_figures(scene.report);
}

}  // namespace voussoir::viewer
