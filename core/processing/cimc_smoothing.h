#pragma once
// Self-supporting shape smoothing towards constant isotropic mean curvature
// (CIMC) with respect to the stress potential (Liu et al. 2013, Sec. 4.2,
// Liu Eq. 6-8), plus the plain weight averaging of Fig. 5f for comparison.
//
// CIMC at vertex i (Liu Eq. 6): 2 F_i = A_i H, with A_i the power-cell area
// (Liu Eq. 7). Plan positions stay fixed; the weights of interior, unsupported
// vertices are updated by a damped Newton step on g_i(w) = 4 A_i(w) - 8 F_i / H:
//   - NewtonUpdate::Eq8Diagonal: Liu Eq. 8 literally, every vertex
//     updated with its own derivative d(4 A_i)/d w_i (Jacobi-like);
//   - NewtonUpdate::Eq8Sequential: Liu Eq. 8 applied vertex by vertex (a
//     Gauss-Seidel sweep: each update uses the neighbours' already-updated
//     weights; A_i and its derivative from the vertex's own triangles), the
//     triangulation made regular after each sweep. About twice as fast as
//     Eq8Diagonal, still linear: ~150 sweeps to 1e-6 on Liu Fig. 5's setting;
//   - NewtonUpdate::Full: the same Newton iteration with the full sparse
//     Jacobian d(4 A_i)/d w_m on the current triangulation (Liu Eq. 8 is its
//     diagonal), which converges quadratically.
// Boundary (and supported) weights are fixed. After each step the
// triangulation is made regular again by edge flips; a step that would hide
// a vertex is halved (the vertex is kept) or, with reset_hidden_vertices, the
// hidden vertex is reset onto its lifted triangle (Liu Sec. 4.2); with
// keep_topology the damping lambda is halved until no edge flips. Heights follow from vertical
// equilibrium with the given loads (Liu Eq. 2).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/progress.h"

namespace voussoir {

enum class NewtonUpdate { Full, Eq8Diagonal, Eq8Sequential };

struct CimcSmoothingOptions {
  double mean_curvature = 0;           // H; <= 0: median of 2 F_i / A_i over the free vertices
  int max_iterations = 35;
  double tolerance = 1e-6;             // stop when max_i |2 F_i - A_i H| / (A_i H) is below
  double damping = 1.0;                // lambda, the initial step of every iteration
  int max_halvings = 30;
  bool keep_topology = false;          // halve lambda until no edge flips
  NewtonUpdate update = NewtonUpdate::Full;
  // false: a step that would hide a vertex is halved (the vertex never hides).
  // true: the paper's handling: the step is taken, the regular triangulation
  // (with hidden-vertex removal, core/power/locally_regular_triangulation.h) is
  // built, and every hidden vertex is reset onto its lifted triangle (its weight
  // set so that its lifted point lies on that triangle's plane) and inserted
  // back by splitting the triangle (or the two triangles of the edge it lies on).
  // Exactly on the plane its power cell is a single point, where the cell area
  // grows only quadratically with its weight (dA_i/dw_i = 0), so the next Newton /
  // Liu Eq. 8 step is huge and hides the neighbours (what we measure, bench_processing
  // reset-hidden: every one of the 37 resetting cases out of 296 random 10 x 10
  // cases cascaded and stopped). So the reset weight is raised by reset_lift x
  // (mean squared edge length of that triangle), which opens the cell: with 0.1
  // all 296 converge, but at 20 x 20 cells 4 of 87 still stop (the halving
  // default, reset_hidden_vertices = false, converges on all of them).
  bool reset_hidden_vertices = false;
  double reset_lift = 0.1;  // 0: exactly the paper's reset (cascades, see above)
  ProgressCallback progress;  // after every iteration; returning false cancels (core/progress.h)
};

struct SmoothingIteration {
  double max_relative_residual = 0;    // max_i |2 F_i - A_i H| / (A_i H) over free vertices
  double area_relative_std = 0;        // std / mean of the free vertices' power-cell areas
  double area_min_over_max = 0;        // smallest over largest free power-cell area
  double damping = 0;                  // lambda used in the step that produced this state (0 for the input)
  int flips = 0;                       // edge flips of that step
  int hidden_reset = 0;                // hidden vertices reset onto their lifted triangle in that step
};

// Why the iterations ended; the message says the same for people.
enum class SmoothingStop {
  Converged,             // residual below tolerance
  IterationLimit,        // max_iterations taken, residual still above tolerance
  NothingToSmooth,       // no interior unsupported vertex
  NonPositiveCurvature,  // H <= 0 (loads or cell areas <= 0)
  SingularNewton,        // the full Newton system is singular
  NoAcceptableStep,      // no damped step keeps every vertex (and the topology, if asked)
  Cancelled,             // options.progress returned false (core/progress.h)
};

struct CimcSmoothingResult {
  bool success = false;                // stop == Converged and heights_solved
  bool cancelled = false;              // stop == Cancelled
  SmoothingStop stop = SmoothingStop::IterationLimit;
  bool heights_solved = false;         // vertical equilibrium gave the heights (not tried when cancelled)
  std::string message;                 // why it failed, for people (stop, then "heights: ..." when they failed)
  Eigen::VectorXd weights;             // #V
  Eigen::MatrixX3i triangles;          // #F by 3 regular triangulation
  Eigen::MatrixX2i edges;              // #E by 2
  Eigen::VectorXd force_densities;     // #E Hodge stars
  Eigen::VectorXd power_cell_areas;    // #V
  Eigen::VectorXd heights;             // #V from vertical equilibrium (empty when cancelled: not solved)
  double mean_curvature = 0;           // H used
  std::vector<SmoothingIteration> history;  // entry 0: input state; then one per iteration
  int iterations = 0;
  int total_flips = 0;
  double final_relative_residual = 0;
  double seconds = 0;
};

// V  #V by 2 plan positions; F  #F by 3 CCW triangles (a regular triangulation
// of the weights, e.g. from mesh_from_weights); w  #V weights;
// supported  #V flags; loads  #V (positive downward); heights  #V (read at supports).
CimcSmoothingResult cimc_smoothing(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::VectorXd& w,
                                   const std::vector<bool>& supported, const Eigen::VectorXd& loads,
                                   const Eigen::VectorXd& heights, const CimcSmoothingOptions& options = {});

// Liu Fig. 5f: w_i' = mean of the neighbours' weights at the same free vertices,
// with the same flips and report (residual measured with options.mean_curvature
// or the input's median H).
CimcSmoothingResult weight_averaging_smoothing(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                               const Eigen::VectorXd& w, const std::vector<bool>& supported,
                                               const Eigen::VectorXd& loads, const Eigen::VectorXd& heights,
                                               const CimcSmoothingOptions& options = {});

// The Jacobian d(4 A_i)/d w_m of Liu Eq. 7 on a fixed triangulation, rows and
// columns of all #V vertices (Liu Eq. 8's denominator is its diagonal).
// V #V by 2, F #F by 3, w #V.
Eigen::MatrixXd power_cell_area_jacobian_dense(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                               const Eigen::VectorXd& w);

}  // namespace voussoir
