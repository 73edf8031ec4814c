#include "core/scene_equilibrium.h"

#include <chrono>
#include <ctime>

#include "core/input_error.h"
#include "core/scene_self_weight.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {

void check_network_can_stand(const Scene& scene, const std::string& source, const Eigen::VectorXd& force_densities) {
  if (scene.num_vertices() == 0 || scene.num_edges() == 0)
    throw InputError(source, scene.num_vertices() == 0 ? "vertices" : "edges",
                     "the network is empty (" + std::to_string(scene.num_vertices()) + " vertices, " +
                         std::to_string(scene.num_edges()) + " edges)",
                     "give vertices and either faces or edges");
  if (scene.supports.empty())
    throw InputError(source, "supports", "no vertex is supported, so the network cannot stand",
                     "list the supported vertices in \"supports\"");
  if (force_densities.size() != scene.num_edges())
    throw InputError(source, "force_densities", "is missing",
                     "add \"force_densities\": [q_0, ...] (voussoir horizontal computes them) or pass "
                     "--uniform-force-density Q");
  const int floating = first_unsupported_floating_vertex(scene.num_vertices(), scene.edges, force_densities,
                                                         scene.supported_mask());
  if (floating >= 0)
    throw InputError(source, "vertices[" + std::to_string(floating) + "]",
                     "is unsupported and its connected part of the network (through edges with force "
                     "density > 0) has no support, so the system is singular",
                     "support a vertex of that part, connect it to a supported part, or remove it");
}

VerticalEquilibriumResult solve_scene_equilibrium(Scene& scene, const std::string& source,
                                                  const SceneEquilibriumOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  if (options.uniform_force_density) {
    if (!(*options.uniform_force_density > 0))
      throw InputError(source, "--uniform-force-density", "must be positive", "pass a value > 0");
    scene.force_densities = Eigen::VectorXd::Constant(scene.num_edges(), *options.uniform_force_density);
  }
  check_network_can_stand(scene, source, scene.force_densities);
  if (options.load_density || options.self_weight) {
    if (scene.faces.empty())
      throw InputError(source, "faces", "a load density needs faces to measure dual areas",
                       "give faces, or give per-vertex \"loads\" instead of a load density");
  }
  if (options.load_density) {
    scene.loads = area_loads(scene.vertices, scene.faces, *options.load_density, options.area_kind,
                             options.area_measure);
    scene.self_weight_loads.resize(0);  // of the loads replaced
  }
  if (!options.self_weight && scene.loads.size() == 0)
    throw InputError(source, "loads", "is missing",
                     "add \"loads\": [F_0, ...] or pass --load-density RHO or --self-weight RHO");

  const std::vector<bool> supported = scene.supported_mask();
  VerticalEquilibriumSolver solver;
  // One solve: a large network by CG on its plan (vertical_equilibrium.h); the
  // self-weight loop's many solves share one factorisation instead.
  const Eigen::MatrixX2d plan = scene.vertices.leftCols<2>();
  solver.analyze(scene.num_vertices(), scene.edges, supported, options.self_weight ? nullptr : &plan);
  const Eigen::VectorXd support_heights = scene.vertices.col(2);
  auto solve = [&](const Eigen::VectorXd& loads) {
    VerticalEquilibriumResult result = solver.solve(scene.force_densities, loads, support_heights);
    if (!result.success) throw NumericalFailure(source + ": vertical equilibrium failed: " + result.message);
    return result;
  };
  SelfWeightResult self_weight;
  if (options.self_weight)
    self_weight = apply_scene_self_weight(
        scene, source, [&](const Eigen::VectorXd& loads) { return solve(loads).heights; }, *options.self_weight);
  const VerticalEquilibriumResult result = solve(scene.loads);
  check_relative_residual(result.max_relative_residual, source, "vertical equilibrium");
  scene.vertices.col(2) = result.heights;

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  scene.report["solved"] = "vertical equilibrium";
  scene.report["convention"] = "sum_j q_ij (z_i - z_j) = F_i at unsupported i";
  scene.report["max_residual"] = result.max_residual;
  scene.report["max_relative_residual"] = result.max_relative_residual;
  scene.report["unsupported_vertices"] = result.num_unsupported;
  scene.report["edges"] = scene.num_edges();
  if (result.cg_iterations > 0) scene.report["cg_iterations"] = result.cg_iterations;
  else scene.report.erase("cg_iterations");
  if (options.self_weight)
    scene.report["self_weight"] = self_weight_report(*options.self_weight, self_weight, scene.thickness);
  else scene.report.erase("self_weight");
  scene.report["seconds"] = seconds;
  scene.report["cpu_seconds"] = cpu_seconds;  // the process's CPU time: steady under load, where wall time is not
  return result;
}

}  // namespace voussoir
