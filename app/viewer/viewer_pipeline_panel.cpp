// The Pipeline section of the viewer's side panel: each step's parameters
// (pipeline_steps.h) and its Run button; the step itself runs on the worker
// thread. The rest of the panel is in viewer_panels.cpp.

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
#include "core/input_error.h"
#include "core/remeshing/scene_form_diagram.h"

namespace voussoir::viewer {

namespace {

// The self-weight switch of a step and its RHO (kept while the switch is
// off); true when it was just turned on.
bool self_weight_switch(const std::string& step, std::optional<double>& density, float& rho) {
  bool on = density.has_value();
  if (on) rho = float(*density);
  const bool clicked = ImGui::Checkbox(("self-weight##" + step).c_str(), &on);
  item_tooltip("Loads are the scene's fixed loads plus rho times the thickness times each vertex's share of the "
               "solved surface, iterated until loads and surface agree (Newton-Krylov; docs/tna.md). With the scene's "
               "per-vertex thickness rho is the density; without, thickness times density. Off: the scene's loads");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::InputFloat(("##rho of " + step).c_str(), &rho, 0, 0, "%.3g");
  density = on ? std::optional<double>(rho) : std::nullopt;
  return clicked && on;
}

// A weight of the form-diagram step: the panel's value once edited, else the
// file's bestfit.domain value (read by the core's parser), clamped to
// [0, largest].
void form_option(const char* label, double file_value, double largest, std::optional<double>& value) {
  double shown = value.value_or(file_value);
  const std::string text = fitted_label(label);
  if (ImGui::InputDouble(text.c_str(), &shown, 0, 0, "%.4g")) value = std::clamp(shown, 0.0, largest);
}

}  // namespace

void ViewerApp::draw_pipeline_panel() {
  if (!ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::BeginDisabled(job.running());
  draw_equilibrium_step();
  draw_tna_steps();
  draw_from_weights_steps();
  draw_form_diagram_step();
  if (ImGui::TreeNodeEx("Best-fit to a target (Panozzo Sec. 5)", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_bestfit_step();
    ImGui::TreePop();
  }
  if (ImGui::TreeNodeEx("Blocks (Panozzo Sec. 6)", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_blocks_step();
    ImGui::TreePop();
  }
  if (ImGui::TreeNodeEx("Does it stand?", ImGuiTreeNodeFlags_DefaultOpen)) draw_stand_step();
  draw_processing_steps();
  ImGui::EndDisabled();
}

// Heights for the scene's force densities and loads (`voussoir equilibrium`).
void ViewerApp::draw_equilibrium_step() {
  PipelineParameters& p = parameters;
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
}

// Liu's power-diagram steps: a surface from the weights, and weights fitted to a surface.
void ViewerApp::draw_from_weights_steps() {
  const SceneGeometry& g = session.geometry();
  const Scene& scene = session.scene();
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
}

// The force-flow form diagram of the best-fit target (`voussoir form-diagram`).
void ViewerApp::draw_form_diagram_step() {
  const Scene& scene = session.scene();
  PipelineParameters& p = parameters;
  if (ImGui::TreeNodeEx("Form diagram (Panozzo Sec. 4)", ImGuiTreeNodeFlags_DefaultOpen)) {
    const bool has_target = scene.extra.contains("bestfit");
    ImGui::BeginDisabled(!has_target);
    int pattern = p.form_pattern == FormDiagramPattern::Lattice ? 1 : 0;
    if (ImGui::RadioButton("follows the force flow", &pattern, 0)) p.form_pattern = FormDiagramPattern::ForceFlow;
    ImGui::SameLine();
    if (ImGui::RadioButton("lattice", &pattern, 1)) p.form_pattern = FormDiagramPattern::Lattice;
    const char* heuristics[] = {"no constraints", "along open edges", "open edges, saddles, creases"};
    const FieldHeuristics heuristic_kinds[] = {FieldHeuristics::None, FieldHeuristics::OpenEdges, FieldHeuristics::All};
    int heuristic = 2;
    for (int k = 0; k < 3; ++k)
      if (p.form_heuristics == heuristic_kinds[k]) heuristic = k;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::Combo("##heuristics", &heuristic, heuristics, 3)) p.form_heuristics = heuristic_kinds[heuristic];
    item_tooltip("What the edges must follow: open boundaries, the direction of least curvature where the target "
                 "is saddle-shaped, sharp creases (Panozzo Sec. 4.1, the cross field)");
    if (p.form_heuristics == FieldHeuristics::All) {
      FormDiagramSpec file;
      try {
        if (has_target) file = read_form_diagram_spec(scene.extra.at("bestfit"), "scene");
      } catch (const InputError&) {
      }
      form_option("supported-edge weight", file.supported_edge_weight, 1e6, p.form_supported_edge_weight);
      item_tooltip("How strongly the field meets supported edges square (0: not at all, as Panozzo Sec. 4.1; 1 lifts "
                   "the share of quads and fits worse on some targets; docs/fields.md)");
      form_option("anticlastic threshold", file.anticlastic_threshold, 1, p.form_anticlastic_threshold);
      item_tooltip("Saddle-shaped parts steer the field only where K < -T (largest curvature)^2 (0.0001; 0.03 with "
                   "weight 1 gives 90 % quads on eight of the nine examples; docs/form-diagrams.md)");
    }
    const std::string vertices_label = fitted_label("about this many vertices");
    ImGui::InputInt(vertices_label.c_str(), &p.form_target_vertices);
    if (ImGui::Button("Make form diagram", ImVec2(-1, 0))) run_step(PipelineStep::FormDiagram);
    ImGui::EndDisabled();
    ImGui::TreePop();
  }
}

// Liu Sec. 4: CIMC smoothing and stress-potential remeshing.
void ViewerApp::draw_processing_steps() {
  const SceneGeometry& g = session.geometry();
  PipelineParameters& p = parameters;
  if (ImGui::TreeNodeEx("Smoothing and remeshing (Liu Sec. 4)", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(!g.has_weights() || g.num_faces() == 0);
    const std::string iterations = fitted_label("smoothing iterations");
    ImGui::InputInt(iterations.c_str(), &p.smoothing_iterations);
    if (ImGui::Button("Smooth the surface (Liu Sec. 4.2)", ImVec2(-1, 0))) run_step(PipelineStep::Smoothing);
    item_tooltip("Evens out the curvature while it stays self-supporting (Liu Sec. 4.2, CIMC smoothing)");
    const std::string remeshing = fitted_label("remeshing iterations");
    ImGui::InputInt(remeshing.c_str(), &p.remeshing_iterations);
    const std::string levels = fitted_label("refinement levels");
    ImGui::SliderInt(levels.c_str(), &p.subdivision_levels, 1, 3);
    item_tooltip("How finely the surface is refined before remeshing (Liu Sec. 4.3: the stress potential Phi_0 "
                 "subdivided this many times by butterfly steps)");
    if (ImGui::Button("Remesh along the stresses (Liu Sec. 4.3)", ImVec2(-1, 0))) run_step(PipelineStep::Remeshing);
    item_tooltip("New edges along the principal directions of the stress potential (Liu Sec. 4.3)");
    ImGui::EndDisabled();
    ImGui::TreePop();
  }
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
  int staggered = p.block_pattern == BlockPatternKind::Quads ? 1 : 0;
  if (ImGui::RadioButton("staggered", &staggered, 0)) p.block_pattern = BlockPatternKind::Staggered;
  item_tooltip("Bricks offset row by row, so no strip of blocks can slide off an open edge");
  ImGui::SameLine();
  if (ImGui::RadioButton("plain quads", &staggered, 1)) p.block_pattern = BlockPatternKind::Quads;
  if (ImGui::Button("Cut into blocks", ImVec2(-1, 0))) run_step(PipelineStep::Blocks);
  ImGui::EndDisabled();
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
