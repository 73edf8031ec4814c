#include "core/stability/scene_stability.h"

#include <chrono>

#include "core/input_error.h"

namespace voussoir {
namespace {

const BlockAssembly& scene_blocks(const Scene& scene, const std::string& source) {
  if (!scene.blocks || scene.blocks->blocks.empty())
    throw InputError(source, "blocks", "the scene has no blocks", "run `voussoir blocks` first to cut the blocks");
  return *scene.blocks;
}

StandAnalysis stand_analysis(const StandSceneResult& result, const StandSceneOptions& options) {
  StandAnalysis stand;
  stand.stands = result.equilibrium.stands;
  stand.friction = result.equilibrium.friction;
  for (const InterfaceForces& f : result.equilibrium.interfaces)
    stand.interfaces.push_back({f.a, f.b, f.resultant, f.point, f.corner_forces});
  stand.failing_blocks = result.equilibrium.failing_blocks;
  stand.smallest_friction = result.friction_margin.stands ? result.friction_margin.friction : -1;
  if (options.load) {
    stand.load_block = options.load->block;
    stand.load = options.load->force;
    stand.load_factor = result.load_margin.factor;
    stand.load_status = result.load_margin.status;
  }
  return stand;
}

}  // namespace

StandSceneResult stand_scene(Scene& scene, const StandSceneOptions& options, const std::string& source) {
  const auto start = std::chrono::steady_clock::now();
  const BlockAssembly& blocks = scene_blocks(scene, source);
  const RigidBlockSystem system = precompute_rigid_blocks(blocks, options.equilibrium.gravity, source);
  StandSceneResult result;
  result.equilibrium = solve_rigid_block_equilibrium(system, options.equilibrium);
  // The equilibrium LP's verdict at options.equilibrium.friction is one the
  // bisection need not repeat.
  FrictionMarginOptions margin = options.friction_margin;
  margin.known_friction = options.equilibrium.friction;
  margin.known_stands = result.equilibrium.stands;
  result.friction_margin = smallest_friction(system, options.equilibrium, margin);
  if (options.load) {
    // Not standing unloaded, no factor carries the load (the LP would only
    // prove infeasibility again, slowly).
    if (result.equilibrium.stands) result.load_margin = load_margin(system, *options.load, options.equilibrium);
    else result.load_margin.status = "does not stand";
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  scene.stand = stand_analysis(result, options);
  const RigidBlockResult& e = result.equilibrium;
  scene.report["stand"] = {{"stands", e.stands},
                           {"status", e.status},
                           {"blocks", system.num_blocks},
                           {"free_blocks", static_cast<int>(system.free_blocks.size())},
                           {"interfaces", static_cast<int>(system.frames.size())},
                           {"unknowns", e.variables},
                           {"equations", e.equations},
                           {"pyramid_edges", e.pyramid_edges},
                           {"friction_pyramid", options.equilibrium.inscribed_pyramid ? "inscribed" : "square"},
                           {"simplex_iterations", e.iterations},
                           {"max_relative_residual", e.max_relative_residual},
                           {"total_normal_force", e.total_normal_force},
                           {"total_relative_slack", e.total_slack},
                           {"friction_margin_lp_solves", result.friction_margin.lp_solves},
                           {"friction_margin_tolerance", options.friction_margin.tolerance},
                           {"seconds", result.seconds}};
  return result;
}

RigidBodySimulationResult simulate_scene(const Scene& scene, const RigidBodySimulationOptions& options,
                                         const std::string& source) {
  return simulate_rigid_blocks(scene_blocks(scene, source), options, source);
}

}  // namespace voussoir
