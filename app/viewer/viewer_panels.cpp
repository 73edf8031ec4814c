// The ImGui side panel of the viewer: a fixed header (scene, buttons, a
// status line and a step row whose height never changes, so a message that
// comes or goes moves no button) over a scrolling body (editing, pipeline
// steps, display, quality figures with the force-density histogram).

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

// The self-weight switch of a step and its RHO (kept while the switch is
// off); true when it was just turned on.
bool self_weight_switch(const std::string& step, std::optional<double>& density, float& rho) {
  bool on = density.has_value();
  if (on) rho = float(*density);
  const bool clicked = ImGui::Checkbox(("self-weight##" + step).c_str(), &on);
  item_tooltip("Loads are the scene's plus rho (thickness times density) times each vertex's share of the solved "
               "surface, iterated until loads and surface agree (Newton-Krylov; docs/tna.md); off: the scene's loads");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::InputFloat(("##rho of " + step).c_str(), &rho, 0, 0, "%.3g");
  density = on ? std::optional<double>(rho) : std::nullopt;
  return clicked && on;
}

const ImVec4 kError(0.75f, 0.1f, 0.1f, 1);
const ImVec4 kStatus(0.1f, 0.35f, 0.6f, 1);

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
  if (ImGui::Button("Screenshot", ImVec2(fifth * 1.4f, 0))) screenshot(-1);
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

  // The status line: three lines kept whether or not there is a message; a
  // longer one loses its middle here (the tooltip has all of it).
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
    wrapped_text(shown, message.rfind("could not", 0) == 0 ? &kError : &kStatus);
  }
  ImGui::EndChild();
  if (recent_message) item_tooltip(message.c_str());

  // The step row: progress and Cancel while a step runs, the same row greyed otherwise.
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
  ImGui::Checkbox("Keep the triangulation (Eq. 15)", &session.keep_topology);
  item_tooltip("Weight drags change the weights as little as possible while no edge flips (Liu Eq. 15: "
               "min sum (w - w_desired)^2 with every Hodge star > 0); an edit that cannot is refused");
  // A refused edit says why here, where the drag is.
  const SolveStatus& status = session.status();
  if (!status.success && !status.message.empty()) wrapped_text(status.message, &kError);
}

void ViewerApp::draw_pipeline_panel() {
  if (!ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const SceneGeometry& g = session.geometry();
  const Scene& scene = session.scene();
  PipelineParameters& p = parameters;
  ImGui::BeginDisabled(job.running());
  if (ImGui::TreeNodeEx("Equilibrium", ImGuiTreeNodeFlags_DefaultOpen)) {
    static float uniform_q = 1.0f, load_density = 1.0f;
    static bool use_uniform_q = false, use_load_density = false;
    ImGui::Checkbox("same force density q", &use_uniform_q);
    item_tooltip("Every edge gets this force density q (force per length) instead of the scene's");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::InputFloat("##q", &uniform_q, 0, 0, "%.3g");
    static float self_weight = 1.0f;
    if (ImGui::Checkbox("load per area", &use_load_density) && use_load_density) p.equilibrium_self_weight.reset();
    item_tooltip("Loads from this weight per unit of area (rho) instead of the scene's loads");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::InputFloat("##rho", &load_density, 0, 0, "%.3g");
    if (self_weight_switch("equilibrium", p.equilibrium_self_weight, self_weight)) use_load_density = false;
    p.uniform_force_density = use_uniform_q ? std::optional<double>(uniform_q) : std::nullopt;
    p.load_density = use_load_density ? std::optional<double>(load_density) : std::nullopt;
    if (ImGui::Button("Solve equilibrium", ImVec2(-1, 0))) run_step(PipelineStep::Equilibrium);
    item_tooltip("Heights that balance the loads with these force densities (Panozzo Eq. 4, 7)");
    ImGui::TreePop();
  }
  draw_tna_steps();
  if (ImGui::TreeNodeEx("From weights", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(!g.has_weights());
    if (ImGui::Button("Surface from the weights", ImVec2(-1, 0))) run_step(PipelineStep::FromWeights);
    ImGui::EndDisabled();
    item_tooltip("Triangulate the weighted points, then force densities and heights (Liu Sec. 3.2-3.4: the "
                 "regular triangulation and its Hodge stars)");
    const bool triangles = !scene.faces.empty() && std::all_of(scene.faces.begin(), scene.faces.end(),
                                                               [](const std::vector<int>& f) { return f.size() == 3; });
    ImGui::BeginDisabled(!triangles || scene.loads.size() != scene.num_vertices());
    if (ImGui::Button("Fit weights to this surface", ImVec2(-1, 0))) run_step(PipelineStep::FitWeights);
    ImGui::EndDisabled();
    item_tooltip("Weights whose power diagram reproduces this surface (a best-fit result, for instance), so its "
                 "power circles can be dragged (Liu Sec. 3.4, Eq. 15); needs a triangle mesh with loads");
    ImGui::TreePop();
  }
  if (ImGui::TreeNodeEx("Form diagram (Panozzo Sec. 4)", ImGuiTreeNodeFlags_DefaultOpen)) {
    const bool has_target = scene.extra.contains("bestfit");
    ImGui::BeginDisabled(!has_target);
    int pattern = p.form_pattern == "lattice" ? 1 : 0;
    if (ImGui::RadioButton("follows the force flow", &pattern, 0)) p.form_pattern = "force-flow";
    ImGui::SameLine();
    if (ImGui::RadioButton("lattice", &pattern, 1)) p.form_pattern = "lattice";
    const char* heuristics[] = {"no constraints", "along open edges", "open edges, saddles, creases"};
    const char* heuristic_names[] = {"none", "open-edges", "all"};
    int heuristic = 2;
    for (int k = 0; k < 3; ++k)
      if (p.form_heuristics == heuristic_names[k]) heuristic = k;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::Combo("##heuristics", &heuristic, heuristics, 3)) p.form_heuristics = heuristic_names[heuristic];
    item_tooltip("What the edges must follow: open boundaries, the direction of least curvature where the target "
                 "is saddle-shaped, sharp creases (Panozzo Sec. 4.1, the cross field)");
    const std::string vertices_label = fitted_label("about this many vertices");
    ImGui::InputInt(vertices_label.c_str(), &p.form_target_vertices);
    if (ImGui::Button("Make form diagram", ImVec2(-1, 0))) run_step(PipelineStep::FormDiagram);
    ImGui::EndDisabled();
    ImGui::TreePop();
  }
  if (ImGui::TreeNodeEx("Best-fit to a target (Panozzo Sec. 5)", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_bestfit_step();
    ImGui::TreePop();
  }
  if (ImGui::TreeNodeEx("Blocks (Panozzo Sec. 6)", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_blocks_step();
    ImGui::TreePop();
  }
  if (ImGui::TreeNodeEx("Does it stand?", ImGuiTreeNodeFlags_DefaultOpen)) draw_stand_step();
  if (ImGui::TreeNodeEx("Smoothing and remeshing (Liu Sec. 4)", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(!g.has_weights() || g.num_faces() == 0);
    const std::string iterations = fitted_label("smoothing iterations");
    ImGui::InputInt(iterations.c_str(), &p.smoothing_iterations);
    if (ImGui::Button("Smooth the surface (Sec. 4.2)", ImVec2(-1, 0))) run_step(PipelineStep::Smoothing);
    item_tooltip("Evens out the curvature while it stays self-supporting (Liu Sec. 4.2, CIMC smoothing)");
    const std::string remeshing = fitted_label("remeshing iterations");
    ImGui::InputInt(remeshing.c_str(), &p.remeshing_iterations);
    const std::string levels = fitted_label("refinement levels");
    ImGui::SliderInt(levels.c_str(), &p.subdivision_levels, 1, 3);
    item_tooltip("How finely the surface is refined before remeshing (Liu Sec. 4.3: the stress potential Phi_0 "
                 "subdivided this many times by butterfly steps)");
    if (ImGui::Button("Remesh along the stresses (Sec. 4.3)", ImVec2(-1, 0))) run_step(PipelineStep::Remeshing);
    item_tooltip("New edges along the principal directions of the stress potential (Liu Sec. 4.3)");
    ImGui::EndDisabled();
    ImGui::TreePop();
  }
  ImGui::EndDisabled();
}

// The TNA steps as RhinoVAULT and COMPAS TNA take them (docs/tna.md): the
// force diagram of the form diagram, then the heights to a chosen zmax, with
// fixed loads or self-weight. The same scene jobs as `voussoir horizontal` and
// `voussoir vertical`.
void ViewerApp::draw_tna_steps() {
  const SceneGeometry& g = session.geometry();
  const Scene& scene = session.scene();
  PipelineParameters& p = parameters;
  if (ImGui::TreeNodeEx("Horizontal equilibrium (TNA)", ImGuiTreeNodeFlags_DefaultOpen)) {
    const bool ready = g.num_faces() > 0 && !scene.supports.empty();
    if (!ready) wrapped_text("Needs a form diagram with faces and supports (e.g. a COMPAS FormDiagram).");
    ImGui::BeginDisabled(!ready);
    float alpha = float(p.horizontal_alpha), tolerance = float(p.horizontal_tolerance_deg);
    const std::string alpha_label = fitted_label("alpha");
    if (ImGui::SliderFloat(alpha_label.c_str(), &alpha, 0.0f, 100.0f, "%.0f")) p.horizontal_alpha = alpha;
    item_tooltip("As COMPAS's horizontal_nodal: 100 takes the form diagram's edge directions as targets, so it "
                 "barely moves; 0 takes the force diagram's (Panozzo Eq. 11 with beta = 1 - alpha/100)");
    const std::string tolerance_label = fitted_label("tolerance (deg)");
    if (ImGui::InputFloat(tolerance_label.c_str(), &tolerance, 0, 0, "%.3g"))
      p.horizontal_tolerance_deg = std::max(1e-9f, tolerance);
    item_tooltip("Stop when every edge is parallel to its force-diagram edge within this angle");
    const std::string iterations_label = fitted_label("max iterations");
    if (ImGui::InputInt(iterations_label.c_str(), &p.horizontal_max_iterations))
      p.horizontal_max_iterations = std::max(1, p.horizontal_max_iterations);
    float sag = float(p.relax_openings_sag);
    ImGui::Checkbox("relax openings, sag", &p.relax_openings);
    item_tooltip("First let every unsupported boundary opening sag inward by this fraction of its chord, as "
                 "COMPAS's relax_boundary_openings");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputFloat("##sag", &sag, 0, 0, "%.3g")) p.relax_openings_sag = std::max(1e-6f, sag);
    if (ImGui::Button("Horizontal equilibrium", ImVec2(-1, 0))) run_step(PipelineStep::Horizontal);
    item_tooltip("The force diagram by least-squares parallelisation (Panozzo Sec. 5.1, Eq. 11-13); supports keep "
                 "their plan position; writes the force densities |e*|/|e|");
    ImGui::EndDisabled();
    ImGui::TreePop();
  }
  if (ImGui::TreeNodeEx("Vertical to a height (TNA)", ImGuiTreeNodeFlags_DefaultOpen)) {
    const bool ready = g.has_force_densities && !scene.supports.empty();
    if (!ready) wrapped_text("Needs force densities: run horizontal equilibrium first.");
    ImGui::BeginDisabled(!ready);
    int mode = p.vertical_to_zmax ? 0 : 1;
    if (ImGui::RadioButton("to zmax", &mode, 0)) p.vertical_to_zmax = true;
    item_tooltip("The scale of the force densities that puts the highest unsupported vertex at zmax (found exactly)");
    ImGui::SameLine();
    if (ImGui::RadioButton("scale q by", &mode, 1)) p.vertical_to_zmax = false;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    float value = float(p.vertical_to_zmax ? p.vertical_zmax : p.vertical_scale);
    if (ImGui::InputFloat("##zmax or scale", &value, 0, 0, "%.4g")) {
      if (p.vertical_to_zmax) p.vertical_zmax = value;
      else p.vertical_scale = std::max(1e-9f, value);
    }
    static float rho = 1.0f;
    self_weight_switch("vertical", p.vertical_self_weight, rho);
    if (ImGui::Button("Vertical equilibrium", ImVec2(-1, 0))) run_step(PipelineStep::Vertical);
    item_tooltip("Heights for the force densities times the scale (Panozzo Eq. 4, 7); writes the scaled force "
                 "densities and the loads");
    ImGui::EndDisabled();
    ImGui::TreePop();
  }
  if (ImGui::Button("Export COMPAS...", ImVec2(-1, 0))) {
    export_compas_dialog = true;
    dialog_path = compas_export_path(session.path());
  }
  item_tooltip("Write the scene as a COMPAS FormDiagram JSON for compas_tna or RhinoVAULT (Ctrl+Shift+E; "
               "docs/compas.md): q, pz, is_support, and the keys and attributes of a file it came from");
}

void ViewerApp::draw_bestfit_step() {
  const Scene& scene = session.scene();
  PipelineParameters& p = parameters;
  const bool has_target = scene.extra.contains("bestfit");
  if (!has_target)
    wrapped_text("Open a best-fit input (a scene with a \"bestfit\" block: target, supports, loads; "
                 "examples/bestfit/*.json, docs/bestfit.md), or drop a height-field mesh (.obj, .ply, .off) onto "
                 "the window, to fit it.");
  ImGui::BeginDisabled(!has_target);
  // First entry: whatever the file's "bestfit" block says (auto when it says nothing).
  const char* methods[] = {"method as in the file", "L-BFGS + Gauss-Newton polish", "Gauss-Newton",
                           "gradient descent (paper)", "Ceres line search", "plan moving (quad diagrams)"};
  const char* method_names[] = {"", "lbfgs", "gauss-newton", "gradient-descent", "ceres", "moving-plan"};
  int method = 0;
  for (int k = 1; k < 6; ++k)
    if (p.bestfit_method == method_names[k]) method = k;
  ImGui::SetNextItemWidth(-1);
  if (ImGui::Combo("##method", &method, methods, 6)) p.bestfit_method = method_names[method];
  const std::string iterations = fitted_label("iterations (0: file)");
  ImGui::InputInt(iterations.c_str(), &p.bestfit_max_iterations);
  float spacing = float(p.bestfit_spacing);
  const std::string spacing_label = fitted_label("spacing (0: file)");
  if (ImGui::InputFloat(spacing_label.c_str(), &spacing, 0, 0, "%.3g")) p.bestfit_spacing = std::max(0.0f, spacing);
  item_tooltip("Edge length of the generated form diagram, in plan");
  int measure = p.bestfit_measure == "surface" ? 1 : p.bestfit_measure == "plan" ? 2 : 0;
  ImGui::TextUnformatted("loads:");
  ImGui::SameLine();
  if (ImGui::RadioButton("file", &measure, 0)) p.bestfit_measure.clear();
  ImGui::SameLine();
  if (ImGui::RadioButton("surface", &measure, 1)) p.bestfit_measure = "surface";
  item_tooltip("Each vertex carries the weight of its share of the surface's area");
  ImGui::SameLine();
  if (ImGui::RadioButton("plan", &measure, 2)) p.bestfit_measure = "plan";
  item_tooltip("Each vertex carries the weight of its share of the area in plan");
  if (ImGui::Button("Run best-fit", ImVec2(-1, 0))) run_step(PipelineStep::BestFit);
  item_tooltip("The self-supporting surface closest to the target (Panozzo Sec. 5)");
  ImGui::EndDisabled();
}

void ViewerApp::draw_blocks_step() {
  const SceneGeometry& g = session.geometry();
  PipelineParameters& p = parameters;
  const bool solved = g.num_faces() > 0 && !session.scene().supports.empty() &&
                      g.vertices.col(2).maxCoeff() > g.vertices.col(2).minCoeff();
  if (!solved) wrapped_text("Find a self-supporting surface first (best-fit, equilibrium or weights).");
  ImGui::BeginDisabled(!solved);
  float thickness = float(p.block_thickness), size = float(p.block_size), density = float(p.block_density);
  const std::string thickness_label = fitted_label("thickness");
  if (ImGui::InputFloat(thickness_label.c_str(), &thickness, 0, 0, "%.3g")) p.block_thickness = std::max(1e-6f, thickness);
  const std::string size_label = fitted_label("block size");
  if (ImGui::InputFloat(size_label.c_str(), &size, 0, 0, "%.3g")) p.block_size = std::max(0.0f, size);
  item_tooltip("Edge length of the quad mesh the blocks are cut from, in plan; 0: about 250 blocks");
  const std::string density_label = fitted_label("density");
  if (ImGui::InputFloat(density_label.c_str(), &density, 0, 0, "%.3g")) p.block_density = std::max(0.0f, density);
  item_tooltip("Mass per unit of volume of the stone");
  int staggered = p.block_pattern == "quads" ? 1 : 0;
  if (ImGui::RadioButton("staggered", &staggered, 0)) p.block_pattern = "staggered";
  item_tooltip("Bricks offset row by row, so no strip of blocks can slide off an open edge");
  ImGui::SameLine();
  if (ImGui::RadioButton("plain quads", &staggered, 1)) p.block_pattern = "quads";
  if (ImGui::Button("Cut into blocks", ImVec2(-1, 0))) run_step(PipelineStep::Blocks);
  ImGui::EndDisabled();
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
  ImGui::SameLine();
  changed |= ImGui::RadioButton("log", &scale, 1);
  item_tooltip("Equal ratios get equal steps of colour: one large value no longer darkens the rest");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("quantile", &scale, 2);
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

void ViewerApp::draw_display_panel() {
  if (!ImGui::CollapsingHeader("Display")) return;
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
  if (changed) shown_version = -1;
  if (ImGui::Button("Fit views (F)", ImVec2(-1, 0))) fit_all();
}

void ViewerApp::draw_quality_panel() {
  if (!ImGui::CollapsingHeader("Quality", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const SceneGeometry& g = session.geometry();
  const Scene& scene = session.scene();
  const SolveStatus& status = session.status();
  wrapped_text("solver: " + status.solver);
  if (!session.live_session_unavailable().empty() && status.solver.rfind("mesh_from_weights", 0) == 0)
    wrapped_text("(no live session: " + session.live_session_unavailable() + ")");
  if (!status.success) wrapped_text(status.message, &kError);
  else if (!status.message.empty()) wrapped_text(status.message);
  if (g.has_residual) ImGui::Text("equilibrium error  %.2e", g.max_relative_residual);
  item_tooltip("The largest out-of-balance vertical force at a vertex, over its load (Liu Eq. 2)");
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
  if (g.has_force_diagram()) wrapped_text("force diagram: " + g.force_diagram_source);
  // Figures the last pipeline step wrote into the scene's report (best-fit:
  // Panozzo Table 1's Err. and d_H; smoothing and remeshing: their residuals).
  const char* figures[][2] = {{"hausdorff_normalized", "distance to target / diagonal (d_H)"},
                              {"max_relative_residual", "equilibrium error (report)"},
                              {"reciprocal_max_angle_deg", "force diagram angle error (deg)"},
                              {"final_relative_residual", "smoothing residual (CIMC)"},
                              {"mean_interior_force_density_before", "mean q before"},
                              {"mean_interior_force_density_after", "mean q after"},
                              {"iterations", "iterations"},
                              {"seconds", "seconds"}};
  const char* step_key = scene.report.contains("command") ? "command" : "solved";
  if (scene.report.is_object() && scene.report.contains(step_key) && scene.report[step_key].is_string()) {
    ImGui::Separator();
    wrapped_text("last step: " + scene.report[step_key].get<std::string>());
    report_figures(scene.report, figures);
  }
  // The form diagram's own figures (Panozzo Sec. 4.2; docs/form-diagrams.md).
  {
    const char* form_figures[][2] = {{"vertices", "form diagram vertices"},
                                     {"quad_share", "share of quads"},
                                     {"angle_mean_deg", "edge to field angle, mean"},
                                     {"angle_p95_deg", "edge to field angle, p95"},
                                     {"singularities", "singular points"},
                                     {"field_energy", "field smoothness (Eq. 8-9)"},
                                     {"seconds", "seconds (T_Gamma+)"}};
    report_part(scene.report, "form_diagram", "form diagram: ", form_figures);
  }
  // The blocks' figures (Panozzo Sec. 6, Table 1's #B and T_tess).
  {
    const char* block_figures[][2] = {{"blocks", "blocks (#B)"},
                                      {"support_blocks", "on supports"},
                                      {"sliding_chains", "strips that could slide"},
                                      {"volume_ratio", "volume / shell volume"},
                                      {"max_interface_nonplanarity", "joints out of plane"},
                                      {"seconds_tessellation", "seconds (T_tess)"}};
    report_part(scene.report, "blocks", "blocks pattern: ", block_figures);
  }
  // The TNA steps' own figures (docs/tna.md).
  {
    const char* horizontal_figures[][2] = {{"max_angle_deg", "largest angle (deg)"},
                                           {"iterations", "iterations"},
                                           {"min_force_density", "q min"},
                                           {"max_force_density", "q max"}};
    report_part(scene.report, "horizontal", "horizontal equilibrium", horizontal_figures, false);
    const char* vertical_figures[][2] = {{"scale", "scale of q"}, {"highest_height", "highest vertex z"}};
    report_part(scene.report, "vertical", "vertical equilibrium", vertical_figures, false);
    const char* self_weight_figures[][2] = {{"density", "rho"},
                                            {"iterations", "equilibrium solves"},
                                            {"load_residual", "load residual"}};
    report_part(scene.report, "self_weight", "self-weight", self_weight_figures, false);
  }
}

// The "Does it stand?" step (core/stability): the rigid-block LP with its
// margins, a point load on a clicked block, and the rigid-body simulation
// played back in the blocks view.
void ViewerApp::draw_stand_step() {
  const SceneGeometry& g = session.geometry();
  PipelineParameters& p = parameters;
  if (!g.has_blocks()) wrapped_text("Cut the surface into blocks first.");
  ImGui::BeginDisabled(!g.has_blocks());
  float friction = float(p.stand_friction), load = float(p.stand_load_weights), seconds = float(p.simulate_seconds);
  const std::string friction_label = fitted_label("friction (mu)");
  if (ImGui::InputFloat(friction_label.c_str(), &friction, 0, 0, "%.3g")) p.stand_friction = std::max(1e-3f, friction);
  item_tooltip("How well the joints between blocks grip: the Coulomb friction coefficient mu of every joint");
  ImGui::Checkbox("click a block to load it", &click_loads_block);
  item_tooltip("A click on a block in the blocks view puts a point load on it and checks again");
  const std::string load_label = fitted_label("load (block weights)");
  if (ImGui::InputFloat(load_label.c_str(), &load, 0, 0, "%.3g")) p.stand_load_weights = std::max(0.0f, load);
  if (p.stand_load_block >= 0) {
    ImGui::Text("load on %s", block_name(p.stand_load_block).c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) p.stand_load_block = -1;
  }
  if (ImGui::Button("Check equilibrium (LP)", ImVec2(-1, 0))) run_step(PipelineStep::Stand);
  item_tooltip("Whether the blocks stand by friction and contact alone, and by what margin (a linear program over "
               "the forces at the joints)");
  if (g.stand) {
    const StandAnalysis& stand = *g.stand;
    if (stand.stands) ImGui::TextColored(ImVec4(0.2f, 0.7f, 0.3f, 1), "stands with mu = %.3g", stand.friction);
    else ImGui::TextColored(ImVec4(0.9f, 0.3f, 0.2f, 1), "does not stand: %zu blocks fail", stand.failing_blocks.size());
    if (stand.smallest_friction >= 0) ImGui::Text("stands down to mu = %.3g", stand.smallest_friction);
    if (stand.load_block >= 0) {
      char text[160];
      std::snprintf(text, sizeof text, "load on %s: factor %.3g (", block_name(stand.load_block).c_str(), stand.load_factor);
      wrapped_text(text + stand.load_status + ")");
    }
  }
  const std::string seconds_label = fitted_label("simulated seconds");
  if (ImGui::InputFloat(seconds_label.c_str(), &seconds, 0, 0, "%.3g")) p.simulate_seconds = std::clamp(seconds, 0.1f, 60.0f);
  if (ImGui::Button("Simulate (Bullet)", ImVec2(-1, 0))) run_step(PipelineStep::Simulate);
  item_tooltip("Let the blocks move under gravity and play it back in the blocks view (rigid bodies, Bullet)");
  if (motion && !motion->times.empty()) {
    ImGui::Text("%s, %d blocks moved", motion->stands ? "stands" : "falls", motion->moved_blocks);
    if (ImGui::Button(motion_playing ? "Pause" : "Play")) {
      if (!motion_playing && motion_time >= motion->times.back()) motion_time = 0;
      motion_playing = !motion_playing;
    }
    ImGui::SameLine();
    float t = float(motion_time);
    ImGui::SetNextItemWidth(-60);
    if (ImGui::SliderFloat("##time", &t, 0.0f, float(motion->times.back()), "%.2f s")) {
      motion_time = t;
      motion_playing = false;
      show_motion_frame();
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("rest")) {
      motion_playing = false;
      display.block_poses.clear();
      shown_version = -1;
    }
  }
  ImGui::EndDisabled();
  ImGui::TreePop();
}

}  // namespace voussoir::viewer
