#pragma once
// The motion of a simulated block assembly (core/stability/
// rigid_body_simulation.h) as an animated glTF 2.0 binary: one node per
// block named block_0001, block_0002, ... (1-based) with its mesh about its
// rest centroid, and one animation whose LINEAR translation and rotation
// channels per node replay the recorded frames. Scene z-up is mapped to glTF
// y-up, as in gltf_export.h.

#include <string>

#include "core/scene_fields.h"
#include "core/stability/rigid_body_simulation.h"

namespace voussoir::viewer {

// Builds the model and writes it atomically to `path` (.glb binary).
void write_block_animation_glb(const BlockAssembly& assembly, const RigidBodySimulationResult& motion,
                               const std::string& path);

}  // namespace voussoir::viewer
