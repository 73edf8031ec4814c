#include "core/tna/scene_vertical.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/input_error.h"
#include "core/scene_equilibrium.h"
#include "core/scene_self_weight.h"
#include "core/tna/height_scale.h"

namespace voussoir {
namespace {

void check_vertical_input(const Scene& scene, const std::string& source, const SceneVerticalOptions& options) {
  check_network_can_stand(scene, source, scene.force_densities);
  if (options.self_weight && scene.faces.empty())
    throw InputError(source, "faces", "self-weight needs faces to measure dual areas",
                     "give faces, or give per-vertex \"loads\" without --self-weight");
  if (!options.self_weight && scene.loads.size() == 0)
    throw InputError(source, "loads", "is missing", "add \"loads\": [F_0, ...] or pass --self-weight RHO");
  if (!options.zmax && !(options.scale > 0 && std::isfinite(options.scale)))
    throw InputError(source, "--scale", "must be a finite number > 0", "pass the factor on the force densities");
  if (!options.zmax) return;
  if (!std::isfinite(*options.zmax)) throw InputError(source, "--zmax", "must be finite", "pass a height");
  for (int v : scene.supports)
    if (scene.vertices(v, 2) > *options.zmax) {
      std::ostringstream problem;
      problem << "is " << *options.zmax << ", below the support vertices[" << v << "] at z = " << scene.vertices(v, 2);
      throw InputError(source, "--zmax", problem.str(), "pass a zmax above every support");
    }
}

}  // namespace

SceneVerticalResult solve_scene_vertical(Scene& scene, const std::string& source, const SceneVerticalOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_vertical_input(scene, source, options);
  const std::vector<bool> supported = scene.supported_mask();
  const Eigen::VectorXd support_heights = scene.vertices.col(2);
  const Eigen::VectorXd& q = scene.force_densities;

  VerticalEquilibriumSolver solver;
  solver.analyze(scene.num_vertices(), scene.edges, supported);
  auto solve = [&](const Eigen::VectorXd& densities, const Eigen::VectorXd& loads, const Eigen::VectorXd& heights) {
    VerticalEquilibriumResult result = solver.solve(densities, loads, heights);
    if (!result.success) throw NumericalFailure(source + ": vertical equilibrium failed: " + result.message);
    return result.heights;
  };
  std::vector<bool> unsupported(supported.size());
  for (size_t v = 0; v < supported.size(); ++v) unsupported[v] = !supported[v];

  SceneVerticalResult result;
  result.scale = options.scale;
  Eigen::VectorXd harmonic;
  if (options.zmax) harmonic = solve(q, Eigen::VectorXd::Zero(scene.num_vertices()), support_heights);
  // z = harmonic + s particular for the loads, s = 1/R (height_scale.h).
  auto heights_for_loads = [&](const Eigen::VectorXd& loads) -> Eigen::VectorXd {
    if (!options.zmax) return solve(q * options.scale, loads, support_heights);
    const Eigen::VectorXd particular = solve(q, loads, Eigen::VectorXd::Zero(scene.num_vertices()));
    const HeightScaleResult scale = solve_height_scale(harmonic, particular, unsupported, *options.zmax);
    if (!scale.success) throw InputError(source, "--zmax", scale.message, "pass a larger zmax, or add loads");
    result.scale = 1 / scale.s;
    result.scale_newton_steps = scale.newton_steps;
    return harmonic + scale.s * particular;
  };

  if (options.self_weight)
    result.self_weight = apply_scene_self_weight(scene, source, heights_for_loads, *options.self_weight);
  const Eigen::VectorXd loads = scene.loads;
  const Eigen::VectorXd heights = heights_for_loads(loads);
  const Eigen::VectorXd scaled = q * result.scale;

  VerticalEquilibriumResult& equilibrium = result.equilibrium;
  equilibrium.heights = heights;
  equilibrium.residuals = vertical_equilibrium_residuals(scene.edges, scaled, loads, heights, supported);
  equilibrium.max_residual = equilibrium.residuals.cwiseAbs().maxCoeff();
  equilibrium.max_relative_residual = max_relative_residual(equilibrium.residuals, loads, supported);
  check_relative_residual(equilibrium.max_relative_residual, source, "vertical");
  equilibrium.num_unsupported = static_cast<int>(std::count(unsupported.begin(), unsupported.end(), true));
  equilibrium.success = true;
  for (Eigen::Index v = 0; v < heights.size(); ++v)
    if (unsupported[v] && (result.highest_vertex < 0 || heights(v) > heights(result.highest_vertex)))
      result.highest_vertex = static_cast<int>(v);
  result.highest_height = heights(result.highest_vertex);

  scene.vertices.col(2) = heights;
  scene.force_densities = scaled;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json& report = scene.report;
  report["solved"] = "vertical equilibrium";
  report["convention"] = "sum_j q_ij (z_i - z_j) = F_i at unsupported i";
  report["max_residual"] = equilibrium.max_residual;
  report["max_relative_residual"] = equilibrium.max_relative_residual;
  report["unsupported_vertices"] = equilibrium.num_unsupported;
  report["edges"] = scene.num_edges();
  report["vertical"] = {{"scale", result.scale},
                        {"highest_vertex", result.highest_vertex},
                        {"highest_height", result.highest_height}};
  if (options.zmax) {
    report["vertical"]["zmax"] = *options.zmax;
    report["vertical"]["scale_newton_steps"] = result.scale_newton_steps;
  }
  if (options.self_weight)
    report["self_weight"] = self_weight_report(*options.self_weight, result.self_weight, scene.thickness);
  else report.erase("self_weight");
  report["seconds"] = result.seconds;
  return result;
}

}  // namespace voussoir
