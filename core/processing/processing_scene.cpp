#include "core/processing/processing_scene.h"

#include <chrono>

#include "core/input_error.h"
#include "core/power/mesh_from_weights.h"
#include "core/scene_triangles.h"

namespace voussoir {
namespace {

void check(const Scene& scene, const std::string& source) {
  if (scene.weights.size() != scene.num_vertices())
    throw InputError(source, "weights", "needs one power weight per vertex", "run 'voussoir from-weights' or give weights");
  if (scene.loads.size() != scene.num_vertices())
    throw InputError(source, "loads", "needs one load per vertex", "give \"loads\"");
  if (scene.supports.empty()) throw InputError(source, "supports", "no supported vertex", "support the boundary");
}

// The regular triangulation of the scene's weights: its faces when they are
// triangles (flipped to regularity), else built by mesh_from_weights.
MeshFromWeightsResult current_mesh(const Scene& scene, const std::string& source) {
  MeshFromWeightsOptions options;
  options.source = source;
  if (scene_faces_are_triangles(scene)) {
    options.initial_triangles_field = "faces";
    options.initial_triangles = scene_triangles(scene, source, "", "");
  }
  MeshFromWeightsResult mesh = mesh_from_weights(scene, options);
  if (!mesh.success) throw NumericalFailure("regular triangulation of the input weights: " + mesh.message);
  if (!mesh.hidden_vertices.empty())
    throw InputError(source, "weights", std::to_string(mesh.hidden_vertices.size()) + " vertices are hidden (first " +
                                            std::to_string(mesh.hidden_vertices.front()) + ")",
                     "processing needs every vertex in the triangulation; adjust those weights");
  return mesh;
}

void rebuild(Scene& scene, const Eigen::MatrixX3i& triangles, const std::string& source) {
  MeshFromWeightsOptions options;
  options.source = source;
  options.initial_triangles = triangles;
  const MeshFromWeightsResult mesh = mesh_from_weights(scene, options);
  if (!mesh.success || !mesh.hidden_vertices.empty())
    throw NumericalFailure("rebuilding the mesh from the processed weights failed: " +
                           (mesh.success ? std::string("hidden vertices") : mesh.message));
  const nlohmann::json report = scene.report;
  store_mesh_from_weights(mesh, scene);
  for (auto it = report.begin(); it != report.end(); ++it) scene.report[it.key()] = it.value();
}

}  // namespace

CimcSmoothingResult smooth_scene(Scene& scene, const CimcSmoothingOptions& options, bool weight_averaging,
                                 const std::string& source) {
  check(scene, source);
  const MeshFromWeightsResult mesh = current_mesh(scene, source);
  const Eigen::MatrixX2d V = scene.vertices.leftCols<2>();
  const CimcSmoothingResult result =
      weight_averaging ? weight_averaging_smoothing(V, mesh.triangles, scene.weights, scene.supported_mask(), scene.loads,
                                                    scene.vertices.col(2), options)
                       : cimc_smoothing(V, mesh.triangles, scene.weights, scene.supported_mask(), scene.loads,
                                        scene.vertices.col(2), options);
  if (result.cancelled) throw NumericalFailure(source + ": smoothing " + cancelled_message());
  // Nothing to write when no step was taken for a reason other than the iteration limit.
  if (result.iterations == 0 && !result.success && result.stop != SmoothingStop::IterationLimit)
    throw NumericalFailure("smoothing: " + result.message);
  Scene updated = scene;
  updated.weights = result.weights;
  nlohmann::json history = nlohmann::json::array();
  for (const SmoothingIteration& it : result.history)
    history.push_back({{"max_relative_residual", it.max_relative_residual}, {"area_relative_std", it.area_relative_std},
                       {"area_min_over_max", it.area_min_over_max}, {"damping", it.damping}, {"flips", it.flips}});
  updated.report = {{"command", weight_averaging ? "smooth --averaging" : "smooth"},
                    {"mean_curvature", result.mean_curvature},
                    {"iterations", result.iterations},
                    {"converged", result.success},
                    {"message", result.message},
                    {"initial_relative_residual", result.history.front().max_relative_residual},
                    {"final_relative_residual", result.final_relative_residual},
                    {"edge_flips", result.total_flips},
                    {"smoothing_seconds", result.seconds},
                    {"history", history}};
  const auto start = std::chrono::steady_clock::now();
  rebuild(updated, result.triangles, source);
  updated.report["seconds"] = result.seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  scene = std::move(updated);
  return result;
}

StressPotentialRemeshingResult remesh_scene(Scene& scene, const StressPotentialRemeshingOptions& options,
                                            const std::string& source) {
  check(scene, source);
  const MeshFromWeightsResult mesh = current_mesh(scene, source);
  const Eigen::MatrixX2d V = scene.vertices.leftCols<2>();
  const StressPotentialRemeshingResult result = stress_potential_remeshing(
      V, mesh.triangles, scene.weights, scene.supported_mask(), scene.loads, scene.vertices.col(2), options);
  if (result.cancelled) throw NumericalFailure(source + ": remeshing " + cancelled_message());
  if (result.stop == RemeshingStop::InputHidesVertex) throw NumericalFailure("remeshing: " + result.message);
  Scene updated = scene;
  updated.vertices.leftCols<2>() = result.positions;
  updated.weights = result.weights;
  updated.loads = result.loads;
  updated.self_weight_loads.resize(0);  // the loads moved to the new plan: their self-weight part is not known
  updated.segments.reset();  // plan positions moved: tuples are refitted
  updated.report = {{"command", "remesh"},
                    {"potential", options.analytic_potential ? "analytic" : "butterfly"},
                    {"iterations", result.iterations},
                    {"converged", result.success},
                    {"message", result.message},
                    {"final_movement_over_L", result.final_movement},
                    {"mean_interior_force_density_before", result.mean_interior_force_density_before},
                    {"mean_interior_force_density_after", result.mean_interior_force_density_after},
                    {"max_interior_force_density_before", result.max_interior_force_density_before},
                    {"max_interior_force_density_after", result.max_interior_force_density_after},
                    {"discretization_error_before", result.discretization_error_before},
                    {"discretization_error_after", result.discretization_error_after},
                    {"total_load_before", scene.loads.sum()},
                    {"total_load_after", result.loads.sum()},
                    {"edge_flips", result.total_flips},
                    {"remeshing_seconds", result.seconds}};
  const auto start = std::chrono::steady_clock::now();
  rebuild(updated, result.triangles, source);
  updated.report["seconds"] = result.seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  scene = std::move(updated);
  return result;
}

}  // namespace voussoir
