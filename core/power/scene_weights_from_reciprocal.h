#pragma once
// The `weights-from-reciprocal` scene job (Liu et al. 2013 Sec. 3.4,
// "Computing power weights from a reciprocal diagram";
// core/power/weights_from_reciprocal.h): the power weights whose power
// diagram is the scene's reciprocal diagram, stored in the scene's "weights"
// with the solve's figures in its report.
//
// The reciprocal diagram is read as per-edge force densities r_e
// ("force_densities", aligned with the scene's edges) or from the
// "force_diagram" field (one dual edge per scene edge): r_e = |e*| / |e| with
// a sign, since the force diagram is the power diagram rotated by +90
// degrees, so a compression edge e* points against e = p_j - p_i. Every dual
// edge must be parallel to its edge within a tolerance.
//
// The job reads everything into a spec first (triangles, their edge
// topology, r_e on its edges, the gauge), then solves. When the primal
// diagram is small, the paper's conjecture is checked: the selected Hodge-star
// rows without the circumcentre rows have a two-dimensional kernel.
//
// A best-fit scene's force diagram (Panozzo et al. 2013 Sec. 5.1) lives on a
// polygonal Gamma with holes, open edges and supports inside the plan, and is
// parallel only to the fit's tolerance: there the weights come from
// integrating the stress potential along Gamma's edges instead
// (core/power/weights_from_force_diagram.h), with the power diagram's
// disagreement with the force diagram in the report.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/power/weights_from_force_diagram.h"
#include "core/power/weights_from_reciprocal.h"
#include "core/scene.h"

namespace voussoir {

enum class ReciprocalSource {
  Auto,            // force_diagram when the scene has one, else force_densities
  ForceDiagram,
  ForceDensities,
};
// "auto", "force_diagram", "force_densities" (the report's reciprocal_source).
const char* reciprocal_source_name(ReciprocalSource source);

enum class WeightsMethod {
  Auto,       // Integrate for a best-fit scene (has_bestfit_force_diagram), else HodgeStar
  HodgeStar,  // Liu Sec. 3.4's square system on a triangulated convex disk
  Integrate,  // the stress potential along the edges (core/power/weights_from_force_diagram.h)
};
// "auto", "hodge-star", "integrate" (the report's method).
const char* weights_method_name(WeightsMethod method);

// The scene's force diagram is best-fit's: it has a "bestfit" block and a
// force_diagram with one row per edge.
bool has_bestfit_force_diagram(const Scene& scene);

struct SceneWeightsFromReciprocalOptions {
  WeightsMethod method = WeightsMethod::Auto;
  ReciprocalSource reciprocal = ReciprocalSource::Auto;
  int fixed_vertex = 0;    // its weight is fixed (shift invariance)
  double fixed_weight = 0;
  int fixed_triangle = 0;  // face whose weighted circumcentre is pinned
  // Where it goes, in plan coordinates. Unset: where the force diagram puts
  // it (rotated back by -90 degrees), or the ordinary circumcentre.
  std::optional<Eigen::Vector2d> circumcenter;
  double angle_tolerance_degrees = 1e-4;  // largest angle between a dual edge and its edge
  double consistency_tolerance = 1e-8;    // max |star_e - r_e| / max |r| of a reciprocal input
  int kernel_check_max_vertices = 600;    // dense SVD of the selected system up to this size
};

struct SceneWeightsFromReciprocalResult {
  WeightsMethod method = WeightsMethod::HodgeStar;  // the one used (never Auto)
  WeightsFromReciprocalResult solve;                // HodgeStar
  WeightsFromForceDiagramResult integrated;         // Integrate
  ReciprocalSource reciprocal_source = ReciprocalSource::ForceDensities;  // the one read (never Auto)
  int kernel_dimension = -1;       // of the selected star rows; -1 when not checked
  double max_angle_degrees = 0;    // force_diagram only: worst angle between e* and e
  int max_angle_edge = -1;         //   and its scene edge
  double seconds = 0;
};

// Inputs:  scene   #V vertices (plan x, y), triangle faces (CCW, a convex
//                  hole-free disk), edges, force_densities (#E) or force_diagram
//          source  the file named in errors
// Outputs: scene   weights (#V) and report (rank, kernel_dimension,
//                  solve_residual, max_edge_residual, closure_residual, ...)
// With Integrate the scene needs faces, edges and a force_diagram; the report
// has max_vertex_distance, max_angle_degrees, split_vertices, split_faces, ...
// and consistent is max_vertex_distance <= consistency_tolerance.
// Throws InputError naming `source` and the element (faces not triangles or
// not a disk, a missing or misaligned field, a dual edge not parallel, an
// interior edge without its dual, --fixed-triangle out of range) and
// NumericalFailure with the solve's message (and the kernel dimension, when
// checked) when the square system is rank-deficient; the scene is unchanged then.
SceneWeightsFromReciprocalResult solve_scene_weights_from_reciprocal(Scene& scene, const std::string& source,
                                                                     const SceneWeightsFromReciprocalOptions& options = {});

}  // namespace voussoir
