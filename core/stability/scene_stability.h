#pragma once
// The scene jobs behind `voussoir stand` and `voussoir simulate`: the
// rigid-block LP (rigid_block_equilibrium.h) with its margins
// (rigid_block_margins.h) written into the scene's `stand` field and report,
// and the rigid-body simulation (rigid_body_simulation.h) of its blocks.

#include <optional>
#include <string>

#include "core/scene.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_block_margins.h"
#include "core/stability/rigid_body_simulation.h"

namespace voussoir {

struct StandSceneOptions {
  RigidBlockOptions equilibrium;
  FrictionMarginOptions friction_margin;
  // A point load whose largest factor is sought.
  std::optional<PointLoad> load;
};

struct StandSceneResult {
  RigidBlockResult equilibrium;
  FrictionMarginResult friction_margin;
  LoadMarginResult load_margin;
  double seconds = 0;
};

// Solves the LP on scene.blocks and sets scene.stand and scene.report["stand"]
// (sizes, iterations, residual, seconds). Not standing is a result. Throws
// InputError when the scene has no blocks (run `voussoir blocks` first), mu
// <= 0, a free block touches nothing or blocks overlap.
StandSceneResult stand_scene(Scene& scene, const StandSceneOptions& options, const std::string& source);

// Simulates scene.blocks; the same input errors.
RigidBodySimulationResult simulate_scene(const Scene& scene, const RigidBodySimulationOptions& options,
                                         const std::string& source);

}  // namespace voussoir
