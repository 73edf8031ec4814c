#pragma once
// The `voussoir vertical` job (RhinoVAULT / COMPAS TNA's vertical
// equilibrium): the heights of the thrust network for the scene's force
// densities q times a scale R (Panozzo et al. 2013 Eq. 4, 7; COMPAS's
// q = scale |e*| / |e|), either given (`scale`) or found so that the highest
// unsupported vertex is at `zmax` (core/tna/height_scale.h, exact), with
// fixed loads or with self-weight that follows the surface
// (core/scene_self_weight.h; the scale is found again at every step).
// Writes every z, `loads` (fixed plus self-weight; the self-weight part also
// as `self_weight_loads`), `force_densities` = R q
// and report.max_residual, max_relative_residual, report.vertical (scale,
// zmax, highest vertex) and report.self_weight. The "force_diagram" field is
// left at the scale horizontal wrote it (COMPAS keeps its scale apart too).

#include <optional>
#include <string>

#include "core/scene.h"
#include "core/self_weight_equilibrium.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {

struct SceneVerticalOptions {
  std::optional<double> zmax;  // when set, the scale that puts the highest unsupported vertex here
  double scale = 1;            // otherwise: force densities times this (> 0)
  std::optional<SelfWeightOptions> self_weight;
};

struct SceneVerticalResult {
  double scale = 1;          // R: the force densities written are R q
  int highest_vertex = -1;
  double highest_height = 0;
  int scale_newton_steps = 0;  // of the last scale solve (zmax only)
  VerticalEquilibriumResult equilibrium;
  SelfWeightResult self_weight;
  double seconds = 0;
};

// Throws InputError naming `source` for: a network that cannot stand
// (check_network_can_stand), missing loads without self-weight, missing
// faces with self-weight, a scale <= 0, a zmax below the highest support (the
// message names the support) or not above the heights the supports alone
// give, a network with no load to lift it to zmax. Throws NumericalFailure
// when the factorisation fails or the self-weight iteration does not converge.
SceneVerticalResult solve_scene_vertical(Scene& scene, const std::string& source, const SceneVerticalOptions& options);

}  // namespace voussoir
