// The ImGui panel of the viewer: scene, pipeline steps, editing, display,
// quality figures with the force-density histogram, the background job.

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>
#include <stdexcept>

#include "app/viewer/viewer_app.h"
#include "core/bestfit/scene_bestfit.h"
#include "core/scene_equilibrium.h"
#if VOUSSOIR_HAVE_MESH_FROM_WEIGHTS
#include "core/power/mesh_from_weights.h"
#endif
#if VOUSSOIR_HAVE_PROCESSING_SCENE
#include "core/processing/processing_scene.h"
#endif

namespace voussoir::viewer {
namespace {

void unavailable(const char* label, const char* why) {
  ImGui::BeginDisabled();
  ImGui::Button(label, ImVec2(-1, 0));
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", why);
}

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

  // Pipeline.
  if (ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(job.running());
    static float uniform_q = 1.0f, load_density = 1.0f;
    static bool use_uniform_q = false, use_load_density = false;
    if (ImGui::TreeNodeEx("Supports", ImGuiTreeNodeFlags_DefaultOpen)) {
      if (ImGui::RadioButton("Click vertices to toggle supports (3)", mode == EditMode::Supports)) mode = EditMode::Supports;
      ImGui::TreePop();
    }
    if (ImGui::TreeNodeEx("Equilibrium", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::Checkbox("uniform q", &use_uniform_q);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(90);
      ImGui::InputFloat("##q", &uniform_q, 0, 0, "%.3g");
      ImGui::Checkbox("load density", &use_load_density);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(90);
      ImGui::InputFloat("##rho", &load_density, 0, 0, "%.3g");
      if (ImGui::Button("Solve equilibrium", ImVec2(-1, 0))) {
        SceneEquilibriumOptions eq;
        if (use_uniform_q) eq.uniform_force_density = uniform_q;
        if (use_load_density) eq.load_density = load_density;
        run_job("equilibrium", [eq](const Scene& input, BackgroundJob::State&) {
          Scene out = input;
          solve_scene_equilibrium(out, "viewer", eq);
          return out;
        });
      }
      ImGui::TreePop();
    }
    if (ImGui::TreeNodeEx("From weights", ImGuiTreeNodeFlags_DefaultOpen)) {
#if VOUSSOIR_HAVE_MESH_FROM_WEIGHTS
      ImGui::BeginDisabled(!g.has_weights());
      if (ImGui::Button("Mesh from weights (regular triangulation)", ImVec2(-1, 0))) {
        run_job("from-weights", [](const Scene& input, BackgroundJob::State&) {
          Scene out = input;
          const MeshFromWeightsResult result = mesh_from_weights(out);
          if (!result.success) throw std::runtime_error(result.message);
          store_mesh_from_weights(result, out);
          return out;
        });
      }
      ImGui::EndDisabled();
#else
      unavailable("Mesh from weights", "core/power/mesh_from_weights is not in this build");
#endif
      ImGui::TreePop();
    }
    if (ImGui::TreeNodeEx("Best-fit to a target (Panozzo Sec. 5)", ImGuiTreeNodeFlags_DefaultOpen)) {
      static int method = 0, max_iterations = 0, measure = 0;
      static float spacing = 0.0f;
      const bool has_target = scene.extra.contains("bestfit");
      if (!has_target)
        ImGui::TextWrapped("Open a best-fit input (a scene with a \"bestfit\" block: target, supports, loads; "
                           "examples/bestfit/*.json, docs/bestfit.md) to fit it.");
      ImGui::BeginDisabled(!has_target);
      const char* methods[] = {"L-BFGS + Gauss-Newton polish (default)", "Gauss-Newton", "gradient descent (paper)"};
      ImGui::SetNextItemWidth(-1);
      ImGui::Combo("##method", &method, methods, 3);
      ImGui::SetNextItemWidth(120);
      ImGui::InputInt("iterations (0: file)", &max_iterations);
      ImGui::SetNextItemWidth(120);
      ImGui::InputFloat("spacing (0: file)", &spacing, 0, 0, "%.3g");
      ImGui::RadioButton("surface loads", &measure, 0);
      ImGui::SameLine();
      ImGui::RadioButton("plan loads", &measure, 1);
      if (ImGui::Button("Run best-fit", ImVec2(-1, 0))) {
        SceneBestFitOverrides overrides;
        const char* method_names[] = {"lbfgs", "gauss-newton", "gradient-descent"};
        overrides.method = method_names[method];
        if (max_iterations > 0) overrides.max_iterations = max_iterations;
        if (spacing > 0) overrides.spacing = spacing;
        overrides.measure = measure == 0 ? "surface" : "plan";
        const std::string source = session.path().empty() ? "viewer" : session.path();
        run_job("best-fit", [overrides, source](const Scene& input, BackgroundJob::State& state) {
          Scene out = input;
          SceneBestFitOverrides with_progress = overrides;
          with_progress.progress = state.callback();
          const BestFitResult result = solve_scene_bestfit(out, source, with_progress);
          if (!result.success) throw std::runtime_error(result.message);
          return out;
        });
      }
      ImGui::EndDisabled();
      ImGui::TreePop();
    }
#if VOUSSOIR_HAVE_PROCESSING_SCENE
    if (ImGui::TreeNodeEx("Smoothing and remeshing (Liu Sec. 4)", ImGuiTreeNodeFlags_DefaultOpen)) {
      static int smoothing_iterations = 35;
      ImGui::SetNextItemWidth(120);
      ImGui::InputInt("iterations", &smoothing_iterations);
      ImGui::BeginDisabled(!g.has_weights() || g.num_faces() == 0);
      if (ImGui::Button("CIMC smoothing (Sec. 4.2)", ImVec2(-1, 0))) {
        const int iterations = std::max(1, smoothing_iterations);
        run_job("smoothing", [iterations](const Scene& input, BackgroundJob::State& state) {
          Scene out = input;
          CimcSmoothingOptions smoothing;
          smoothing.max_iterations = iterations;
          smoothing.progress = state.callback();
          smooth_scene(out, smoothing, false, "viewer");
          return out;
        });
      }
      if (ImGui::Button("Stress-potential remeshing (Sec. 4.3)", ImVec2(-1, 0))) {
        run_job("remeshing", [](const Scene& input, BackgroundJob::State& state) {
          Scene out = input;
          StressPotentialRemeshingOptions remeshing;
          remeshing.progress = state.callback();
          remesh_scene(out, remeshing, "viewer");
          return out;
        });
      }
      ImGui::EndDisabled();
      ImGui::TreePop();
    }
#else
    unavailable("CIMC smoothing (Liu Sec. 4.2)", "core/processing smoothing is not in this build");
    unavailable("Remeshing (Liu Sec. 4.3)", "core/processing remeshing is not in this build");
#endif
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
    const char* solvers[] = {EditSession::mesh_from_weights_available() ? "mesh_from_weights (may flip edges)"
                                                                         : "mesh_from_weights (not in this build)",
                             "fixed triangulation (fallback)"};
    if (ImGui::Combo("##solver", &solver, solvers, 2))
      session.live_solver = solver == 0 ? LiveSolver::MeshFromWeights : LiveSolver::FixedTriangulation;
    ImGui::BeginDisabled(!EditSession::keep_topology_available());
    ImGui::Checkbox("Keep topology (QP edit, Eq. 15)", &session.keep_topology);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip(EditSession::keep_topology_available()
                            ? "weight drags solve min sum (w - w_desired)^2 with every Hodge star > 0: no edge flips"
                            : "needs core/processing/weight_editing.h, not in this build");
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
    changed |= ImGui::SliderFloat("edge width", &display.max_edge_width, 1.0f, 12.0f, "%.1f px");
    ImGui::Checkbox("Blocks view slot", &show_blocks_slot);
    if (changed) shown_version = -1;
    if (ImGui::Button("Fit views (F)", ImVec2(-1, 0))) fit_all();
  }

  // Quality.
  if (ImGui::CollapsingHeader("Quality", ImGuiTreeNodeFlags_DefaultOpen)) {
    const SolveStatus& status = session.status();
    ImGui::TextWrapped("solver: %s", status.solver.c_str());
    if (!status.success) ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "%s", status.message.c_str());
    else if (!status.message.empty()) ImGui::TextWrapped("%s", status.message.c_str());
    if (g.has_residual) ImGui::Text("max relative residual  %.2e", g.max_relative_residual);
    if (g.has_weights()) ImGui::Text("non-regular edges  %d   hidden  %d", g.negative_hodge_stars, status.hidden_vertices);
    ImGui::Text("solve %.2f ms   draw %.1f ms (%.0f fps)", status.milliseconds, average_frame_ms,
                average_frame_ms > 0 ? 1000.0 / average_frame_ms : 0.0);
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
    }
  }

  ImGui::End();

  if (path_dialog("Open scene", "Open", open_dialog, dialog_path)) load(dialog_path);
  if (path_dialog("Save scene", "Save", save_dialog, dialog_path)) save(dialog_path);
  if (path_dialog("Export glTF (.glb or .gltf)", "Export", export_dialog, dialog_path)) export_gltf(dialog_path);
}

}  // namespace voussoir::viewer
