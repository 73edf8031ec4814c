#pragma once
// The self-weight step of a scene job (`equilibrium`, `vertical` with
// --self-weight; docs/tna.md, "Self-weight"): loads F = F0 + rho t A(z)
// iterated to the surface (core/self_weight_equilibrium.h), t the scene's
// per-vertex `thickness` (COMPAS's `t`; without it t = 1 and rho is the weight
// per unit area, thickness times density). The self-weight part is written
// apart, as `self_weight_loads`, so the fixed loads F0 = loads -
// self_weight_loads are known again and a second run on the job's own output
// adds the self-weight once (COMPAS keeps pz as the fixed loads and computes
// the self-weight from t at every vertical_from_q).

#include <string>

#include "core/scene.h"
#include "core/self_weight_equilibrium.h"

namespace voussoir {

// The fixed loads F0: #V loads - self_weight_loads (zeros without loads).
// Throws InputError naming `source` when thickness or self_weight_loads is not
// one value per vertex, or a thickness is negative.
Eigen::VectorXd scene_fixed_loads(const Scene& scene, const std::string& source);

// Iterates the loads to the surface from scene.vertices (z the start), then
// sets scene.loads = F (the loads the heights are in equilibrium with) and
// scene.self_weight_loads = F - F0. Throws as scene_fixed_loads, and
// NumericalFailure (source: the figures reached) when it does not converge.
SelfWeightResult apply_scene_self_weight(Scene& scene, const std::string& source,
                                         const HeightsForLoads& heights_for_loads, const SelfWeightOptions& options);

}  // namespace voussoir
