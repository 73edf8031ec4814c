#include "app/viewer/edit_session.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/viewer/power_geometry.h"
#include "core/compas/scene_file.h"
#include "core/input_error.h"
#include "core/network.h"
#include "core/scene_io.h"
#include "core/scene_triangles.h"
#include "core/vertical_equilibrium_cache.h"
#include "core/power/hidden_vertex_heights.h"
#include "core/power/mesh_from_weights.h"
#include "core/processing/weight_edit_session.h"
#include "core/processing/weight_editing.h"

namespace voussoir::viewer {

struct EditSession::Solvers {
  CachedVerticalEquilibriumSolver solver;
  MeshFromWeightsWorkspace workspace;
  // Live drags of a scene with a supported boundary: flips from the previous
  // triangulation, stars and a warm-started equilibrium (Liu Sec. 5-6), kept
  // between drags while the scene is unchanged otherwise.
  std::unique_ptr<WeightEditSession> live;
  long live_version = -1;  // EditSession version the live session matches
  std::string live_unavailable;  // why the scene cannot use it (the Quality panel shows it)
  long unavailable_version = -1;  // the scene version that could not: not retried until it changes
};

namespace {
constexpr size_t kMaxUndo = 200;

double elapsed_ms(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

EditSession::EditSession() : solvers_(std::make_unique<Solvers>()) {}
EditSession::~EditSession() = default;


void EditSession::load(Scene scene, std::string path) {
  scene_ = std::move(scene);
  path_ = std::move(path);
  undo_.clear();
  redo_.clear();
  if (scene_.edges.rows() == 0 && !scene_.faces.empty()) scene_.edges = edges_from_faces(scene_.faces);
  status_ = {};
  status_.kind = SurfaceSolver::AsLoaded;
  status_.solver = "as loaded";
  update_scene_geometry(scene_, geometry_, path_);
  ++version_;
  dirty_ = false;
  autosave_pending_ = false;
}

void EditSession::changed() {
  update_scene_geometry(scene_, geometry_, path_);
  ++version_;
  dirty_ = true;
  autosave_pending_ = true;
}

void EditSession::checkpoint(const std::string& label) {
  undo_.push_back(scene_);
  undo_.back().report["viewer_undo_label"] = label;
  if (undo_.size() > kMaxUndo) undo_.pop_front();
  redo_.clear();
}

bool EditSession::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(std::move(scene_));
  scene_ = std::move(undo_.back());
  undo_.pop_back();
  scene_.report.erase("viewer_undo_label");
  changed();
  log_event({{"event", "undo"}});
  return true;
}

bool EditSession::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(std::move(scene_));
  scene_ = std::move(redo_.back());
  redo_.pop_back();
  changed();
  log_event({{"event", "redo"}});
  return true;
}

void EditSession::begin_weight_drag(int vertex) {
  if (vertex < 0 || vertex >= scene_.num_vertices() || scene_.weights.size() != scene_.num_vertices()) return;
  checkpoint("weight edit");
  drag_vertex_ = vertex;
  drag_base_weights_ = scene_.weights;
  drag_base_heights_ = scene_.vertices.col(2);
  drag_start_weight_ = scene_.weights[vertex];
  drag_base_scene_ = scene_;
  live_drag_changed_ = false;
  if (!keep_topology && live_solver == LiveSolver::MeshFromWeights && scene_faces_are_triangles(scene_) &&
      (!solvers_->live || solvers_->live_version != version_) && solvers_->unavailable_version != version_) {
    solvers_->live.reset();
    if (!geometry_.hidden_vertices.empty()) {
      // Flips cannot bring a hidden vertex back; the regular triangulation can.
      solvers_->live_unavailable = std::to_string(geometry_.hidden_vertices.size()) +
                                   " hidden vertices: every edit re-triangulates, so they can come back";
      solvers_->unavailable_version = version_;
    } else {
      try {
        solvers_->live = std::make_unique<WeightEditSession>(scene_, path_.empty() ? "scene" : path_);
        solvers_->live_version = version_;
        solvers_->live_unavailable.clear();
      } catch (const std::exception& error) {
        solvers_->live_unavailable = error.what();  // e.g. unsupported boundary segments: mesh_from_weights instead
        solvers_->unavailable_version = version_;
      }
    }
  }
}

void EditSession::drag_weight(double new_weight, double sigma) {
  if (drag_vertex_ < 0) return;
  const double delta = new_weight - drag_base_weights_[drag_vertex_];
  const Eigen::VectorXd desired =
      drag_base_weights_ + falloff_weight_change(scene_.vertices, drag_vertex_, delta, std::max(sigma, 1e-300));
  if (keep_topology) {
    // Liu Eq. 15 from the scene at the start of the drag, so the QP never drifts.
    const auto start = std::chrono::steady_clock::now();
    Scene edited = drag_base_scene_;
    try {
      const WeightEditResult result = edit_weights_keep_topology(edited, desired);
      status_.kind = SurfaceSolver::KeepTopologyQp;
      status_.solver = "keep topology: QP edit (Liu Eq. 15)";
      status_.milliseconds = elapsed_ms(start);
      status_.success = result.success;
      status_.message = result.success ? "" : "edit refused: " + result.message;
      if (result.success) {
        scene_ = std::move(edited);
        changed();
      }
    } catch (const std::exception& error) {
      status_.success = false;
      status_.message = error.what();
    }
    return;
  }
  if (!keep_topology && live_solver == LiveSolver::MeshFromWeights && solvers_->live &&
      solvers_->live_version == version_) {
    const auto start = std::chrono::steady_clock::now();
    const WeightEditResult result = solvers_->live->set_weights(desired);
    status_.kind = SurfaceSolver::LiveSession;
    status_.solver = "live weight edit session (edge flips + Hodge stars + warm-started equilibrium)";
    status_.milliseconds = elapsed_ms(start);
    status_.success = result.success;
    status_.non_regular_edges = 0;
    status_.message = result.success ? "" : "edit refused: " + result.message;
    if (!result.success && !result.hidden_vertices.empty()) {
      // The edit hides a vertex, which flips alone cannot do: from here on the
      // drag re-triangulates (mesh_from_weights) and the vertex is shown hidden.
      solvers_->live.reset();
      solvers_->live_unavailable = "an edit hid a vertex: every edit re-triangulates";
      set_weights_and_resolve(desired);
      return;
    }
    if (result.success) {
      live_drag_changed_ = true;
      solvers_->live->store(scene_);
      // The stored force diagram and report belong to the previous weights;
      // end_weight_drag rewrites them (the views use the rotated power diagram meanwhile).
      scene_.force_diagram.reset();
      changed();
      solvers_->live_version = version_;
    }
    return;
  }
  set_weights_and_resolve(desired);
}

void EditSession::set_weights_and_resolve(const Eigen::VectorXd& weights) {
  const Eigen::VectorXd previous = scene_.weights;
  scene_.weights = weights;
  resolve();
  if (status_.success) return;
  // Weights and heights stay consistent: a failed solve keeps the previous weights.
  scene_.weights = previous;
  status_.message = "edit refused: " + status_.message + "; kept the previous state";
  changed();
}

void EditSession::end_weight_drag() {
  if (drag_vertex_ < 0) return;
  if (live_drag_changed_ && solvers_->live && solvers_->live_version == version_) {
    // One full solve so the scene's derived fields (force diagram, segments,
    // report) match the final weights, as `voussoir from-weights` writes them.
    const double live_ms = status_.milliseconds;
    const std::string live_solver_name = status_.solver;
    const SurfaceSolver live_kind = status_.kind;
    resolve();
    solvers_->live_version = version_;  // same triangulation and heights: the session stays valid
    status_.kind = live_kind;
    status_.solver = live_solver_name;
    status_.milliseconds = live_ms;
  }
  const double max_dz = (scene_.vertices.col(2) - drag_base_heights_).cwiseAbs().maxCoeff();
  log_event({{"event", "weight_drag"},
             {"vertex", drag_vertex_},
             {"weight_before", drag_start_weight_},
             {"weight_after", scene_.weights[drag_vertex_]},
             {"max_height_change", max_dz},
             {"solver", status_.solver},
             {"solve_ms", status_.milliseconds}});
  drag_vertex_ = -1;
}

void EditSession::begin_vertex_move(int vertex) {
  if (vertex < 0 || vertex >= scene_.num_vertices()) return;
  checkpoint("move vertex");
  drag_vertex_ = vertex;
  drag_base_heights_ = scene_.vertices.col(2);
}

void EditSession::move_vertex(double x, double y) {
  if (drag_vertex_ < 0) return;
  scene_.vertices(drag_vertex_, 0) = x;
  scene_.vertices(drag_vertex_, 1) = y;
  resolve();
}

void EditSession::end_vertex_move() {
  if (drag_vertex_ < 0) return;
  log_event({{"event", "move_vertex"},
             {"vertex", drag_vertex_},
             {"x", scene_.vertices(drag_vertex_, 0)},
             {"y", scene_.vertices(drag_vertex_, 1)}});
  drag_vertex_ = -1;
}

void EditSession::toggle_support(int vertex) {
  if (vertex < 0 || vertex >= scene_.num_vertices()) return;
  checkpoint("toggle support");
  auto it = std::find(scene_.supports.begin(), scene_.supports.end(), vertex);
  const bool now_supported = it == scene_.supports.end();
  if (now_supported) scene_.supports.push_back(vertex);
  else scene_.supports.erase(it);
  std::sort(scene_.supports.begin(), scene_.supports.end());
  resolve();
  log_event({{"event", "toggle_support"}, {"vertex", vertex}, {"supported", now_supported}});
}

void EditSession::replace_scene(Scene scene, const std::string& label, const std::string& made_by) {
  checkpoint(label);
  scene_ = std::move(scene);
  if (scene_.edges.rows() == 0 && !scene_.faces.empty()) scene_.edges = edges_from_faces(scene_.faces);
  status_ = {};
  status_.kind = SurfaceSolver::SceneReplaced;
  status_.solver = made_by.empty() ? label + " (pipeline step)" : made_by;
  changed();
  log_event({{"event", "replace_scene"}, {"label", label}});
}

bool EditSession::solve_mesh_from_weights() {
  const auto start = std::chrono::steady_clock::now();
  MeshFromWeightsOptions options;
  // Flips from the current triangles never bring a hidden vertex back: with
  // hidden vertices the triangulation is made from scratch.
  if (scene_faces_are_triangles(scene_) && geometry_.hidden_vertices.empty()) {
    options.initial_triangles_field = "faces";
    options.initial_triangles = scene_triangles(scene_, path_, "", "");
  }
  options.workspace = &solvers_->workspace;
  try {
    const MeshFromWeightsResult result = mesh_from_weights(scene_, options);
    status_.milliseconds = elapsed_ms(start);
    status_.kind = SurfaceSolver::MeshFromWeights;
    status_.solver = "mesh_from_weights (regular triangulation, topology may change)";
    if (!result.success) {
      status_.success = false;
      status_.message = result.message;
      return true;
    }
    store_mesh_from_weights(result, scene_);
    status_.success = true;
    status_.message.clear();
    status_.non_regular_edges = static_cast<int>(result.non_regular_edges.size());
  } catch (const std::exception& error) {
    status_.milliseconds = elapsed_ms(start);
    status_.success = false;
    status_.message = error.what();
  }
  return true;
}

void EditSession::solve_fixed_triangulation() {
  const auto start = std::chrono::steady_clock::now();
  status_.kind = SurfaceSolver::FixedTriangulation;
  status_.solver = "fixed triangulation: local Hodge stars + vertical equilibrium (fallback, no edge flips)";
  const int n = scene_.num_vertices();
  const Eigen::MatrixX2d plan = scene_.vertices.leftCols(2);
  const Eigen::MatrixX2i edges = scene_.edges.rows() ? scene_.edges : edges_from_faces(scene_.faces);
  const Eigen::MatrixX2d centres = weighted_circumcenters(plan, scene_.faces, scene_.weights);
  const Eigen::VectorXd stars = hodge_stars(plan, edges, edge_adjacent_faces(scene_.faces, edges), centres);
  double largest = 0;
  for (int e = 0; e < stars.size(); ++e)
    if (std::isfinite(stars[e])) largest = std::max(largest, stars[e]);
  Eigen::VectorXd q(edges.rows());
  int negative = 0;
  for (int e = 0; e < stars.size(); ++e) {
    if (!std::isfinite(stars[e])) {
      // Boundary edge: no dual edge; keep the scene's force density.
      q[e] = scene_.force_densities.size() == edges.rows() ? scene_.force_densities[e] : 0.0;
    } else if (stars[e] < 0) {
      ++negative;
      q[e] = 0;  // not regular here: the core solver would flip this edge
    } else {
      q[e] = stars[e];
    }
  }
  scene_.edges = edges;
  scene_.force_densities = q;
  if (scene_.loads.size() != n) scene_.loads = Eigen::VectorXd::Zero(n);
  // Hidden vertices have no edge: held like supports, then put on the surface.
  const std::vector<bool> supported = scene_.supported_mask();
  std::vector<bool> held = supported;
  for (int v : geometry_.hidden_vertices) held[static_cast<size_t>(v)] = true;
  solvers_->solver.analyze_if_changed(n, edges, held);
  const VerticalEquilibriumResult result = solvers_->solver.solve(q, scene_.loads, scene_.vertices.col(2));
  status_.milliseconds = elapsed_ms(start);
  status_.non_regular_edges = negative;
  status_.success = result.success;
  status_.message = result.success ? (negative ? std::to_string(negative) + " edges not regular (q set to 0)" : "")
                                   : result.message;
  if (!result.success) return;
  Eigen::VectorXd heights = result.heights;
  set_hidden_vertex_heights(plan, geometry_.triangles, geometry_.hidden_vertices, {}, supported, heights);
  scene_.vertices.col(2) = heights;
}

void EditSession::solve_equilibrium_only() {
  const auto start = std::chrono::steady_clock::now();
  status_.kind = SurfaceSolver::EquilibriumOnly;
  status_.solver = "vertical equilibrium with the current force densities (no weights)";
  const int n = scene_.num_vertices();
  if (scene_.edges.rows() == 0) scene_.edges = edges_from_faces(scene_.faces);
  if (scene_.force_densities.size() != scene_.edges.rows() || scene_.loads.size() != n) {
    status_.success = false;
    status_.message = "the scene needs force_densities and loads to solve";
    return;
  }
  solvers_->solver.analyze_if_changed(n, scene_.edges, scene_.supported_mask());
  const VerticalEquilibriumResult result =
      solvers_->solver.solve(scene_.force_densities, scene_.loads, scene_.vertices.col(2));
  status_.milliseconds = elapsed_ms(start);
  status_.success = result.success;
  status_.message = result.message;
  if (result.success) scene_.vertices.col(2) = result.heights;
}

void EditSession::resolve() {
  const bool has_weights = scene_.weights.size() == scene_.num_vertices() && scene_.num_vertices() > 0;
  try {
    if (!has_weights) solve_equilibrium_only();
    else if (live_solver == LiveSolver::FixedTriangulation || !solve_mesh_from_weights()) {
      if (scene_faces_are_triangles(scene_)) solve_fixed_triangulation();
      else solve_equilibrium_only();
    }
  } catch (const std::exception& error) {
    status_.success = false;
    status_.message = error.what();
  }
  changed();
}

const std::string& EditSession::live_session_unavailable() const { return solvers_->live_unavailable; }

void EditSession::save(const std::string& path) {
  if (is_compas_file(path))
    throw InputError(path, "", "is a COMPAS file; saving the scene there would replace it",
                     "save as " + std::filesystem::path(path).stem().string() +
                         ".voussoir.json, or write COMPAS with Export COMPAS...");
  write_scene(scene_, path);
  path_ = path;
  dirty_ = false;
  autosave_pending_ = false;
  log_event({{"event", "save"}, {"path", path}});
}

bool EditSession::autosave(const std::string& recovery_path, std::chrono::milliseconds period) {
  if (!autosave_pending_ || recovery_path.empty() || drag_vertex_ >= 0) return false;
  if (std::chrono::steady_clock::now() - last_autosave_ < period) return false;
  try {
    const std::filesystem::path folder = std::filesystem::path(recovery_path).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder);
    write_scene(scene_, recovery_path);
  } catch (const std::exception&) {
    return false;  // a failed autosave must never stop editing
  }
  last_autosave_ = std::chrono::steady_clock::now();
  autosave_pending_ = false;
  return true;
}

void EditSession::set_log(const std::string& path) { log_path_ = path; }

void EditSession::log_event(const nlohmann::json& event) {
  if (log_path_.empty()) return;
  std::ofstream log(log_path_, std::ios::app);
  log << event.dump() << "\n";
}

}  // namespace voussoir::viewer
