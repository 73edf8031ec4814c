// The ImGui panel of the viewer: scene, pipeline steps, editing, display,
// quality figures with the force-density histogram, the background job.

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/viewer/viewer_app.h"

namespace voussoir::viewer {

namespace {

// One line per figure of a report part that has it: "label  value".
template <size_t N>
void report_figures(const nlohmann::json& part, const char* const (&figures)[N][2]) {
  for (const auto& [key, label] : figures)
    if (part.contains(key) && part[key].is_number()) ImGui::Text("%-24s %.4g", label, part[key].template get<double>());
}

}  // namespace
namespace {

bool path_dialog(const char* id, const char* action, bool& open, std::string& path) {
  if (open) {
    ImGui::OpenPopup(id);
    open = false;
  }
  bool accepted = false;
  ImGui::SetNextWindowSize(ImVec2(520, 0), ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal(id, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Path:");
    ImGui::SetNextItemWidth(480);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("##path", &path, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button(action) || enter) {
      accepted = !path.empty();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  return accepted;
}

}  // namespace

void ViewerApp::draw_panels() {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(float(panel_width), io.DisplaySize.y));
  ImGui::Begin("Voussoir", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  const SceneGeometry& g = session.geometry();
  const Scene& scene = session.scene();

  // Scene.
  ImGui::TextWrapped("%s%s", session.path().empty() ? "(no scene)" : session.path().c_str(), session.dirty() ? "  *" : "");
  if (!message.empty() && std::chrono::steady_clock::now() - message_time < std::chrono::seconds(10))
  {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.1f, 0.35f, 0.6f, 1));
    ImGui::TextWrapped("%s", message.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::Text("%d vertices  %d edges  %d faces  %zu supports", g.num_vertices(), g.num_edges(), g.num_faces(),
              scene.supports.size());
  const float third = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3;
  if (ImGui::Button("Open...", ImVec2(third, 0))) { open_dialog = true; dialog_path = session.path(); }
  ImGui::SameLine();
  if (ImGui::Button("Save", ImVec2(third, 0))) {
    if (session.path().empty()) { save_dialog = true; dialog_path = "scene.json"; }
    else save(session.path());
  }
  ImGui::SameLine();
  if (ImGui::Button("Save as...", ImVec2(third, 0))) { save_dialog = true; dialog_path = session.path(); }
  if (ImGui::Button("Screenshot", ImVec2(third, 0))) screenshot(-1);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("PNG of the window (F12); Shift+F12: the view under the mouse");
  ImGui::SameLine();
  if (ImGui::Button("Export glTF", ImVec2(third, 0))) { export_dialog = true; dialog_path = "voussoir.glb"; }
  ImGui::SameLine();
  ImGui::BeginDisabled(!session.can_undo());
  if (ImGui::Button("Undo", ImVec2(third * 0.5f - 2, 0))) session.undo();
  ImGui::EndDisabled();
  ImGui::SameLine(0, 4);
  ImGui::BeginDisabled(!session.can_redo());
  if (ImGui::Button("Redo", ImVec2(-1, 0))) session.redo();
  ImGui::EndDisabled();

  // Pipeline (app/viewer/pipeline_steps.h runs the steps).
  if (ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) {
    PipelineParameters& p = parameters;
    ImGui::BeginDisabled(job.running());
    if (ImGui::TreeNodeEx("Supports", ImGuiTreeNodeFlags_DefaultOpen)) {
      if (ImGui::RadioButton("Click vertices to toggle supports (3)", mode == EditMode::Supports)) mode = EditMode::Supports;
      ImGui::TreePop();
    }
    if (ImGui::TreeNodeEx("Equilibrium", ImGuiTreeNodeFlags_DefaultOpen)) {
      static float uniform_q = 1.0f, load_density = 1.0f;
      static bool use_uniform_q = false, use_load_density = false;
      ImGui::Checkbox("uniform q", &use_uniform_q);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(90);
      ImGui::InputFloat("##q", &uniform_q, 0, 0, "%.3g");
      ImGui::Checkbox("load density", &use_load_density);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(90);
      ImGui::InputFloat("##rho", &load_density, 0, 0, "%.3g");
      p.uniform_force_density = use_uniform_q ? std::optional<double>(uniform_q) : std::nullopt;
      p.load_density = use_load_density ? std::optional<double>(load_density) : std::nullopt;
      if (ImGui::Button("Solve equilibrium", ImVec2(-1, 0))) run_step(PipelineStep::Equilibrium);
      ImGui::TreePop();
    }
    if (ImGui::TreeNodeEx("From weights", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::BeginDisabled(!g.has_weights());
      if (ImGui::Button("Mesh from weights (regular triangulation)", ImVec2(-1, 0))) run_step(PipelineStep::FromWeights);
      ImGui::EndDisabled();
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
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("What the cross field must follow (Panozzo Sec. 4.1): edges along open boundaries,\n"
                          "the direction of least curvature where the target is saddle-shaped, sharp creases");
      ImGui::SetNextItemWidth(120);
      ImGui::InputInt("about this many vertices", &p.form_target_vertices);
      if (ImGui::Button("Make form diagram", ImVec2(-1, 0))) run_step(PipelineStep::FormDiagram);
      ImGui::EndDisabled();
      ImGui::TreePop();
    }
    if (ImGui::TreeNodeEx("Best-fit to a target (Panozzo Sec. 5)", ImGuiTreeNodeFlags_DefaultOpen)) {
      const bool has_target = scene.extra.contains("bestfit");
      if (!has_target)
        ImGui::TextWrapped("Open a best-fit input (a scene with a \"bestfit\" block: target, supports, loads; "
                           "examples/bestfit/*.json, docs/bestfit.md) to fit it.");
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
      ImGui::SetNextItemWidth(120);
      ImGui::InputInt("iterations (0: file)", &p.bestfit_max_iterations);
      float spacing = float(p.bestfit_spacing);
      ImGui::SetNextItemWidth(120);
      if (ImGui::InputFloat("spacing (0: file)", &spacing, 0, 0, "%.3g")) p.bestfit_spacing = std::max(0.0f, spacing);
      int measure = p.bestfit_measure == "surface" ? 1 : p.bestfit_measure == "plan" ? 2 : 0;
      ImGui::TextUnformatted("loads:");
      ImGui::SameLine();
      if (ImGui::RadioButton("file", &measure, 0)) p.bestfit_measure.clear();
      ImGui::SameLine();
      if (ImGui::RadioButton("surface", &measure, 1)) p.bestfit_measure = "surface";
      ImGui::SameLine();
      if (ImGui::RadioButton("plan", &measure, 2)) p.bestfit_measure = "plan";
      if (ImGui::Button("Run best-fit", ImVec2(-1, 0))) run_step(PipelineStep::BestFit);
      ImGui::EndDisabled();
      ImGui::TreePop();
    }
    if (ImGui::TreeNodeEx("Blocks (Panozzo Sec. 6)", ImGuiTreeNodeFlags_DefaultOpen)) {
      const bool solved = g.num_faces() > 0 && !scene.supports.empty() &&
                          g.vertices.col(2).maxCoeff() > g.vertices.col(2).minCoeff();
      if (!solved) ImGui::TextWrapped("Find a self-supporting surface first (best-fit, equilibrium or weights).");
      ImGui::BeginDisabled(!solved);
      float thickness = float(p.block_thickness), size = float(p.block_size), density = float(p.block_density);
      ImGui::SetNextItemWidth(120);
      if (ImGui::InputFloat("thickness", &thickness, 0, 0, "%.3g")) p.block_thickness = std::max(1e-6f, thickness);
      ImGui::SetNextItemWidth(120);
      if (ImGui::InputFloat("block size (0: ~250 blocks)", &size, 0, 0, "%.3g")) p.block_size = std::max(0.0f, size);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Edge length of the quad mesh the blocks are cut from, in plan");
      ImGui::SetNextItemWidth(120);
      if (ImGui::InputFloat("density", &density, 0, 0, "%.3g")) p.block_density = std::max(0.0f, density);
      int staggered = p.block_pattern == "quads" ? 1 : 0;
      if (ImGui::RadioButton("staggered", &staggered, 0)) p.block_pattern = "staggered";
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Bricks offset row by row, so no strip of blocks can slide off an open edge");
      ImGui::SameLine();
      if (ImGui::RadioButton("plain quads", &staggered, 1)) p.block_pattern = "quads";
      if (ImGui::Button("Cut into blocks", ImVec2(-1, 0))) run_step(PipelineStep::Blocks);
      ImGui::EndDisabled();
      ImGui::TreePop();
    }
    if (ImGui::TreeNodeEx("Does it stand?", ImGuiTreeNodeFlags_DefaultOpen)) draw_stand_step();
    if (ImGui::TreeNodeEx("Smoothing and remeshing (Liu Sec. 4)", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::BeginDisabled(!g.has_weights() || g.num_faces() == 0);
      ImGui::SetNextItemWidth(120);
      ImGui::InputInt("iterations", &p.smoothing_iterations);
      if (ImGui::Button("CIMC smoothing (Sec. 4.2)", ImVec2(-1, 0))) run_step(PipelineStep::Smoothing);
      ImGui::SetNextItemWidth(120);
      ImGui::InputInt("remeshing iterations", &p.remeshing_iterations);
      ImGui::SetNextItemWidth(120);
      ImGui::SliderInt("butterfly levels", &p.subdivision_levels, 1, 3);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Phi_0: the stress potential subdivided this many times (Sec. 4.3)");
      if (ImGui::Button("Stress-potential remeshing (Sec. 4.3)", ImVec2(-1, 0))) run_step(PipelineStep::Remeshing);
      ImGui::EndDisabled();
      ImGui::TreePop();
    }
    ImGui::EndDisabled();
  }

  // Background job.
  if (job.running()) {
    char overlay[96];
    const std::string stage = job.stage();
    std::snprintf(overlay, sizeof overlay, "%s%s%s  %.1f s", job.label().c_str(), stage.empty() ? "" : ": ",
                  stage.c_str(), job.seconds());
    const float p = job.progress();
    ImGui::ProgressBar(p >= 0 ? p : float(std::fmod(job.seconds() * 0.5, 1.0)), ImVec2(-80, 0), overlay);
    ImGui::SameLine();
    ImGui::BeginDisabled(job.cancelling());
    if (ImGui::Button(job.cancelling() ? "..." : "Cancel", ImVec2(-1, 0))) {
      job.cancel();
      say(job.label() + ": cancelling at the next iteration");
    }
    ImGui::EndDisabled();
  }

  // Editing.
  if (ImGui::CollapsingHeader("Edit (Liu Sec. 5)", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(!g.has_weights());
    if (ImGui::RadioButton("Drag power circles (1)", mode == EditMode::Weights)) mode = EditMode::Weights;
    ImGui::EndDisabled();
    if (ImGui::RadioButton("Move vertices (2)", mode == EditMode::MoveVertices)) mode = EditMode::MoveVertices;
    ImGui::SameLine();
    if (ImGui::RadioButton("Inspect (4)", mode == EditMode::Inspect)) mode = EditMode::Inspect;
    float sigma_log = float(std::log10(sigma_fraction));
    ImGui::SetNextItemWidth(-90);
    if (ImGui::SliderFloat("falloff", &sigma_log, -4.0f, 0.5f, "")) sigma_fraction = std::pow(10.0, double(sigma_log));
    ImGui::SameLine();
    ImGui::Text("s=%.2g", sigma());
    if (ImGui::IsItemHovered() || ImGui::IsItemActive())
      ImGui::SetTooltip("dw(p) = exp(-|p - p*|^2 / sigma) dw(p*); sigma = %.3g diag^2", sigma_fraction);
    int solver = session.live_solver == LiveSolver::MeshFromWeights ? 0 : 1;
    ImGui::SetNextItemWidth(-1);
    const char* solvers[] = {"regular triangulation (may flip edges)", "fixed triangulation (fallback)"};
    if (ImGui::Combo("##solver", &solver, solvers, 2))
      session.live_solver = solver == 0 ? LiveSolver::MeshFromWeights : LiveSolver::FixedTriangulation;
    ImGui::Checkbox("Keep topology (QP edit, Eq. 15)", &session.keep_topology);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("weight drags solve min sum (w - w_desired)^2 with every Hodge star > 0: no edge flips");
  }

  // Display.
  if (ImGui::CollapsingHeader("Display")) {
    bool changed = false;
    changed |= ImGui::Checkbox("Surface coloured by force density", &display.surface_colored_by_force_density);
    changed |= ImGui::Checkbox("Target ghost", &display.show_target_ghost);
    changed |= ImGui::Checkbox("Power diagram", &display.show_power_diagram);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("Power circles", &display.show_power_circles);
    changed |= ImGui::Checkbox("Vertices", &display.show_vertices);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("Direction field", &display.show_field);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("The cross field the form diagram follows (crosses), with its singular points (red: +1/4, blue: -1/4)");
    changed |= ImGui::SliderFloat("edge width", &display.max_edge_width, 1.0f, 12.0f, "%.1f px");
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
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("blocks move away from the assembly's centroid by this factor");
      changed |= ImGui::Checkbox("Block edges", &display.show_block_edges);
      if (g.stand) changed |= ImGui::Checkbox("Interface forces", &display.show_interface_forces);
    }
    if (changed) shown_version = -1;
    if (ImGui::Button("Fit views (F)", ImVec2(-1, 0))) fit_all();
  }

  // Quality.
  if (ImGui::CollapsingHeader("Quality", ImGuiTreeNodeFlags_DefaultOpen)) {
    const SolveStatus& status = session.status();
    ImGui::TextWrapped("solver: %s", status.solver.c_str());
    if (!session.live_session_unavailable().empty() && status.solver.rfind("mesh_from_weights", 0) == 0)
      ImGui::TextWrapped("(no live session: %s)", session.live_session_unavailable().c_str());
    if (!status.success) ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "%s", status.message.c_str());
    else if (!status.message.empty()) ImGui::TextWrapped("%s", status.message.c_str());
    if (g.has_residual) ImGui::Text("max relative residual  %.2e", g.max_relative_residual);
    if (g.has_weights()) ImGui::Text("non-regular edges  %d   hidden  %zu", g.negative_hodge_stars, g.hidden_vertices.size());
    ImGui::Text("solve %.2f ms   views %.2f ms   frame %.1f ms (%.0f fps)", status.milliseconds,
                views.last_update().build_ms + views.last_update().upload_ms, average_frame_ms,
                average_frame_ms > 0 ? 1000.0 / average_frame_ms : 0.0);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("solve: the last edit's solver; views: rebuilding what the views draw after it;\n"
                        "frame: the mean time of a frame (CPU and GPU overlap)");
    if (g.has_force_densities) {
      const Histogram histogram = force_density_histogram(g, 24);
      char overlay[64];
      std::snprintf(overlay, sizeof overlay, "force densities (%d edges)", g.num_edges());
      ImGui::PlotHistogram("##q", histogram.counts.data(), int(histogram.counts.size()), 0, overlay, 0.0f, FLT_MAX,
                           ImVec2(ImGui::GetContentRegionAvail().x, 90));
      ImGui::Text("q min %.3g", histogram.min);
      ImGui::SameLine(ImGui::GetContentRegionAvail().x - 70);
      ImGui::Text("max %.3g", histogram.max);
    }
    if (g.has_force_diagram()) ImGui::TextWrapped("force diagram: %s", g.force_diagram_source.c_str());
    // Figures the last pipeline step wrote into the scene's report (best-fit:
    // Panozzo Table 1's Err. and d_H; smoothing and remeshing: their residuals).
    const char* figures[][2] = {{"hausdorff_normalized", "d_H / diagonal"},
                                {"max_relative_residual", "report residual"},
                                {"reciprocal_max_angle_deg", "reciprocal angle (deg)"},
                                {"final_relative_residual", "CIMC residual"},
                                {"mean_interior_force_density_before", "mean q before"},
                                {"mean_interior_force_density_after", "mean q after"},
                                {"iterations", "iterations"},
                                {"seconds", "seconds"}};
    const char* step_key = scene.report.contains("command") ? "command" : "solved";
    if (scene.report.is_object() && scene.report.contains(step_key) && scene.report[step_key].is_string()) {
      ImGui::Separator();
      ImGui::Text("last step: %s", scene.report[step_key].get<std::string>().c_str());
      report_figures(scene.report, figures);
    }
    // The form diagram's own figures (Panozzo Sec. 4.2; docs/form-diagrams.md).
    if (scene.report.is_object() && scene.report.contains("form_diagram") && scene.report["form_diagram"].is_object()) {
      const nlohmann::json& form = scene.report["form_diagram"];
      const char* form_figures[][2] = {{"vertices", "form diagram vertices"},
                                       {"quad_share", "share of quads"},
                                       {"angle_mean_deg", "edge-field angle mean"},
                                       {"angle_p95_deg", "edge-field angle p95"},
                                       {"singularities", "singularities"},
                                       {"field_energy", "field energy (Eq. 8-9)"},
                                       {"seconds", "seconds (T_Gamma+)"}};
      ImGui::Separator();
      ImGui::Text("form diagram: %s", form.value("pattern", std::string("?")).c_str());
      report_figures(form, form_figures);
    }
    // The blocks' figures (Panozzo Sec. 6, Table 1's #B and T_tess).
    if (scene.report.is_object() && scene.report.contains("blocks") && scene.report["blocks"].is_object()) {
      const nlohmann::json& blocks = scene.report["blocks"];
      const char* block_figures[][2] = {{"blocks", "blocks (#B)"},
                                        {"support_blocks", "on supports"},
                                        {"sliding_chains", "strips that could slide"},
                                        {"volume_ratio", "volume / shell volume"},
                                        {"max_interface_nonplanarity", "interface non-planarity"},
                                        {"seconds_tessellation", "seconds (T_tess)"}};
      ImGui::Separator();
      ImGui::Text("blocks: %s pattern", blocks.value("pattern", std::string("?")).c_str());
      report_figures(blocks, block_figures);
    }
  }

  // Hover read-out.
  if (hover.kind != Hover::None) {
    ImGui::Separator();
    if (hover.kind == Hover::Vertex && hover.index < g.num_vertices()) {
      ImGui::Text("vertex %d  z %.4g%s", hover.index, g.vertices(hover.index, 2), g.supported[hover.index] ? "  supported" : "");
      if (g.has_weights()) ImGui::Text("weight %.4g", g.weights[hover.index]);
    } else if (hover.kind == Hover::Edge && hover.index < g.num_edges()) {
      ImGui::Text("edge %d (%d-%d)  q %.4g", hover.index, g.edges(hover.index, 0), g.edges(hover.index, 1),
                  g.force_densities[hover.index]);
    } else if (hover.kind == Hover::Face) {
      ImGui::Text("face %d  <->  dual vertex %d", hover.index, hover.index);
    } else if (hover.kind == Hover::Block && hover.index < g.blocks.num_blocks()) {
      const auto& block = g.blocks.blocks[hover.index];
      ImGui::Text("%s%s  volume %.4g  mass %.4g", block_name(hover.index).c_str(), block.support ? " (support)" : "",
                  block.volume, block.mass);
      std::string neighbours;
      for (int other : block.neighbours) neighbours += (neighbours.empty() ? "" : ", ") + std::to_string(other + 1);
      ImGui::TextWrapped("neighbours: %s", neighbours.empty() ? "none" : neighbours.c_str());
    }
  }

  ImGui::End();

  if (path_dialog("Open scene", "Open", open_dialog, dialog_path)) load(dialog_path);
  if (path_dialog("Save scene", "Save", save_dialog, dialog_path)) save(dialog_path);
  if (path_dialog("Export glTF (.glb or .gltf)", "Export", export_dialog, dialog_path)) export_gltf(dialog_path);
}

// The "Does it stand?" step (core/stability): the rigid-block LP with its
// margins, a point load on a clicked block, and the rigid-body simulation
// played back in the blocks view.
void ViewerApp::draw_stand_step() {
  const SceneGeometry& g = session.geometry();
  PipelineParameters& p = parameters;
  if (!g.has_blocks()) ImGui::TextWrapped("Cut the surface into blocks first.");
  ImGui::BeginDisabled(!g.has_blocks());
  float friction = float(p.stand_friction), load = float(p.stand_load_weights), seconds = float(p.simulate_seconds);
  ImGui::SetNextItemWidth(120);
  if (ImGui::InputFloat("friction mu", &friction, 0, 0, "%.3g")) p.stand_friction = std::max(1e-3f, friction);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Coulomb friction coefficient of every joint between blocks");
  ImGui::Checkbox("click a block to load it", &click_loads_block);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A click on a block in the blocks view puts a point load on it and checks again");
  ImGui::SetNextItemWidth(120);
  if (ImGui::InputFloat("load (block weights)", &load, 0, 0, "%.3g")) p.stand_load_weights = std::max(0.0f, load);
  if (p.stand_load_block >= 0) {
    ImGui::Text("load on %s", block_name(p.stand_load_block).c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) p.stand_load_block = -1;
  }
  if (ImGui::Button("Check equilibrium (LP)", ImVec2(-1, 0))) run_step(PipelineStep::Stand);
  if (g.stand) {
    const StandAnalysis& stand = *g.stand;
    if (stand.stands) ImGui::TextColored(ImVec4(0.2f, 0.7f, 0.3f, 1), "stands with mu = %.3g", stand.friction);
    else ImGui::TextColored(ImVec4(0.9f, 0.3f, 0.2f, 1), "does not stand: %zu blocks fail", stand.failing_blocks.size());
    if (stand.smallest_friction >= 0) ImGui::Text("stands down to mu = %.3g", stand.smallest_friction);
    if (stand.load_block >= 0)
      ImGui::TextWrapped("load on %s: factor %.3g (%s)", block_name(stand.load_block).c_str(), stand.load_factor,
                         stand.load_status.c_str());
  }
  ImGui::SetNextItemWidth(120);
  if (ImGui::InputFloat("simulated seconds", &seconds, 0, 0, "%.3g")) p.simulate_seconds = std::clamp(seconds, 0.1f, 60.0f);
  if (ImGui::Button("Simulate (Bullet)", ImVec2(-1, 0))) run_step(PipelineStep::Simulate);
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
