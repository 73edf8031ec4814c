#pragma once
// Self-supporting surface editing through the power weights (Liu et al. 2013,
// Sec. 5): a weight change with exponential falloff, the topology-preserving
// edit of Liu Eq. 15 (a QP solved with Ceres), boundary segment tuples moved by
// the user with their offsets h_k as variables (Fig. 10), and sharp features
// along a polyline (Liu Fig. 11). Plain functions on a Scene, for the CLI and the
// viewer. Every edit either succeeds and rewrites the scene (faces, edges,
// force_densities, heights, weights, "force_diagram", "segments", report) or
// leaves the scene unchanged and says why (a vertex would be hidden, the
// topology cannot be kept, the solve failed).
//
// Scene: vertices (#V by 3, z read at supports), weights (#V), supports, loads
// (#V), faces: the current regular triangulation (triangles; the start of the
// flips), optional "segments" / "boundary" extras (docs/power-diagrams.md).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/scene.h"

namespace voussoir {

struct MeshFromWeightsWorkspace;
class WeightEditSession;

// Liu Sec. 5: dw(p) = exp(-|p - p*|^2 / sigma) dw(p*) at every vertex. V #V by 2 (or 3). Returns #V.
Eigen::VectorXd falloff_weight_change(const Eigen::MatrixXd& V, int center_vertex, double center_change, double sigma);

// The largest |weight change| an edit takes: 1e3 D^2, D the diagonal of the plan
// bounding box of V (#V by 2 or 3). Power weights are squared plan lengths (Liu
// Sec. 3): beyond D^2 one vertex's power cell covers the whole plan, and from
// about 5e4 D^2 double precision no longer resolves the power diagram (measured
// on examples/processing/edit_grid.json: negative Hodge stars, failed
// factorisations), so larger changes are bad input rather than unsolved edits.
double weight_change_limit(const Eigen::MatrixXd& V);

struct WeightEditOptions {
  // Unconstrained edits only: state kept between calls (symbolic factorisation reuse).
  MeshFromWeightsWorkspace* workspace = nullptr;
  // Unconstrained edits only: when set, edit_weights goes through this session
  // (core/processing/weight_edit_session.h: flips, stars, preconditioned CG; < 16 ms
  // at 10k vertices) instead of mesh_from_weights. The session must have been made
  // from this scene and every later edit of it must go through it (the scene's
  // triangulation is the session's). It stores weights, faces, edges,
  // force_densities and heights and removes the then stale "force_diagram" (the
  // viewer recomputes it from the weights; mesh_from_weights writes it again).
  // Sessions need a fully supported boundary: for scenes with unsupported boundary
  // segments leave this null.
  WeightEditSession* session = nullptr;
  // Liu Eq. 15: each interior edge must keep star >= margin x (mean interior star of the current mesh).
  double relative_star_margin = 1e-3;
  int max_penalty_rounds = 8;
  double initial_penalty = 100;  // mu of the first penalty round (x100 per round)
  std::string source = "scene";
};

struct WeightEditResult {
  bool success = false;                // the scene was changed
  std::string message;                 // why not, when not
  Eigen::VectorXd weights;             // #V weights applied (or that would have been)
  std::vector<int> hidden_vertices;    // vertices the edit would newly hide (rejected); hidden ones stay hidden
  int edge_flips = 0;                  // flips from the previous triangulation
  bool topology_kept = false;          // the triangles are those before the edit
  double min_interior_star = 0;        // after the edit
  double objective = 0;                // Liu Eq. 15 objective at the solution (QP edits)
  double max_segment_plane_misfit = 0;
  int penalty_rounds = 0;
  double seconds = 0;
};

// Unconstrained edit (Liu Sec. 5 "Manipulating weights"): new weights, then the
// regular triangulation from the current one, force densities, heights.
WeightEditResult edit_weights(Scene& scene, const Eigen::VectorXd& weights, const WeightEditOptions& options = {});

// The falloff edit at one vertex, unconstrained.
WeightEditResult edit_weight_with_falloff(Scene& scene, int vertex, double change, double sigma,
                                          const WeightEditOptions& options = {});

// Liu Eq. 15: argmin sum_i (w_i - desired_i)^2 subject to star_e(w) > 0 on every
// interior edge of the current triangulation (with the margin) and the
// segment planes of "segments" (weights of segment vertices follow their
// tuples). fixed: #V flags of weights held at desired (sharp features), may be empty.
WeightEditResult edit_weights_keep_topology(Scene& scene, const Eigen::VectorXd& desired_weights,
                                            const std::vector<bool>& fixed = {},
                                            const WeightEditOptions& options = {});

// Liu Fig. 10: segment k's point (a_k, b_k) moves to new_points[k] (rows with NaN
// keep theirs); its offset h_k becomes a variable penalised by (h_k - h_k_hat)^2,
// the other weights stay as close as possible to theirs (Liu Eq. 15), topology kept.
WeightEditResult edit_segments_keep_topology(Scene& scene, const Eigen::MatrixX2d& new_points,
                                             const WeightEditOptions& options = {});

// Liu Fig. 11: the same change at every vertex within `width` of the plan polyline
// (rows: points), those weights fixed, Liu Eq. 15 for the rest. width <= 0: half the mean edge length.
WeightEditResult create_sharp_feature(Scene& scene, const Eigen::MatrixX2d& polyline, double change, double width = 0,
                                      const WeightEditOptions& options = {});

// The vertices create_sharp_feature changes. V #V by 2 (or 3).
std::vector<int> vertices_near_polyline(const Eigen::MatrixXd& V, const Eigen::MatrixX2d& polyline, double width);

}  // namespace voussoir
