#pragma once
// The scene being edited in the viewer (GL-free): edits (Liu et al. 2013
// Sec. 5 weight change with exponential falloff, moving a vertex, toggling a
// support), the live re-solve after each edit, undo/redo, saving and the
// recovery autosave, and a log of edits for tests.
//
// Weight edit at vertex i* with falloff sigma (Liu Sec. 5):
//   dw(p) = exp(-|p - p_i*|^2 / sigma) dw(p_i*),
// then the surface from the new weights: mesh_from_weights
// (core/power/mesh_from_weights.h; the triangulation may change) or, with
// the fixed-triangulation solver, the Hodge stars of the current triangles
// (Liu Eq. 4) and vertical equilibrium (Eq. 2).

#include <chrono>
#include <deque>
#include <memory>
#include <string>

#include "app/viewer/scene_geometry.h"
#include "core/scene.h"

namespace voussoir::viewer {

enum class LiveSolver {
  MeshFromWeights,     // core mesh_from_weights: regular triangulation, topology may change
  FixedTriangulation,  // local: Hodge stars on the current triangles (labelled fallback)
};

// Which solver produced the current surface.
enum class SurfaceSolver {
  AsLoaded,            // the scene as read
  SceneReplaced,       // a pipeline step, a restore or a dropped target
  KeepTopologyQp,      // Liu Eq. 15's QP edit
  LiveSession,         // the live weight edit session
  MeshFromWeights,     // mesh_from_weights (regular triangulation)
  FixedTriangulation,  // local Hodge stars on the scene's triangles
  EquilibriumOnly,     // vertical equilibrium with the scene's force densities
};

struct SolveStatus {
  bool success = true;
  std::string message;
  SurfaceSolver kind = SurfaceSolver::AsLoaded;
  std::string solver;       // kind, in words
  double milliseconds = 0;
  int non_regular_edges = 0;
};

class EditSession {
 public:
  EditSession();
  ~EditSession();

  void load(Scene scene, std::string path);
  const Scene& scene() const { return scene_; }
  const SceneGeometry& geometry() const { return geometry_; }
  const std::string& path() const { return path_; }
  void set_path(std::string path) { path_ = std::move(path); }
  // Increases whenever the scene changes (the viewer rebuilds its views).
  long version() const { return version_; }
  bool dirty() const { return dirty_; }
  const SolveStatus& status() const { return status_; }
  // Why weight drags cannot use the live WeightEditSession (they then go
  // through mesh_from_weights); empty when they can or it was not tried.
  const std::string& live_session_unavailable() const;
  LiveSolver live_solver = LiveSolver::MeshFromWeights;
  // Weight drags solve the topology-preserving QP edit (Liu Eq. 15) instead:
  // an edit that cannot keep the triangulation is refused and says why.
  bool keep_topology = false;

  // Undo / redo of whole-scene snapshots (at most 200 kept).
  void checkpoint(const std::string& label);
  bool undo();
  bool redo();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }

  // Weight dragging: begin (snapshot + base weights), update with the new
  // weight at the dragged vertex, end (logs the edit).
  void begin_weight_drag(int vertex);
  void drag_weight(double new_weight, double sigma);
  void end_weight_drag();
  int dragged_vertex() const { return drag_vertex_; }

  void begin_vertex_move(int vertex);
  void move_vertex(double x, double y);
  void end_vertex_move();

  void toggle_support(int vertex);

  // Replaces the scene (undoable): after a pipeline step run elsewhere, or by
  // recovered changes or a dropped target. made_by: what the Quality panel
  // says made the surface (empty: "<label> (pipeline step)").
  void replace_scene(Scene scene, const std::string& label, const std::string& made_by = {});

  // Re-solves the surface from the current weights (or the equilibrium with
  // the current force densities when the scene has no weights).
  void resolve();

  // Saves to `path` (atomic); throws InputError on failure, and without
  // writing when `path` is a COMPAS file (a scene never replaces one).
  void save(const std::string& path);
  // Writes the recovery file when the scene changed since the last autosave
  // or save, `period` passed and no drag is under way; returns true when it wrote.
  bool autosave(const std::string& recovery_path, std::chrono::milliseconds period);

  // JSON-lines log of edits (tests read it); empty path: no log.
  void set_log(const std::string& path);
  void log_event(const nlohmann::json& event);

 private:
  void changed();
  // Sets the weights and re-solves; a failed solve keeps the previous weights.
  void set_weights_and_resolve(const Eigen::VectorXd& weights);
  void solve_fixed_triangulation();
  void solve_equilibrium_only();
  bool solve_mesh_from_weights();

  Scene scene_;
  SceneGeometry geometry_;
  std::string path_;
  long version_ = 0;
  bool dirty_ = false, autosave_pending_ = false;
  std::chrono::steady_clock::time_point last_autosave_ = std::chrono::steady_clock::now();
  SolveStatus status_;
  std::deque<Scene> undo_, redo_;
  int drag_vertex_ = -1;
  Eigen::VectorXd drag_base_weights_;
  Eigen::VectorXd drag_base_heights_;
  Scene drag_base_scene_;
  double drag_start_weight_ = 0;
  bool live_drag_changed_ = false;  // the live session changed the scene during this drag
  std::string log_path_;
  struct Solvers;
  std::unique_ptr<Solvers> solvers_;
};

}  // namespace voussoir::viewer
