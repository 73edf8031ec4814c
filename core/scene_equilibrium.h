#pragma once
// Vertical equilibrium of a whole scene: the `voussoir equilibrium` job.
// Validates what the solve needs, solves (core/vertical_equilibrium.h),
// writes every z and a report into the scene.

#include <optional>
#include <string>

#include "core/scene.h"
#include "core/self_weight_equilibrium.h"
#include "core/vertex_loads.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {

struct SceneEquilibriumOptions {
  // When set, loads are density x dual area (replacing any loads in the file,
  // and their self_weight_loads).
  std::optional<double> load_density;
  DualArea area_kind = DualArea::Voronoi;
  AreaMeasure area_measure = AreaMeasure::Plan;
  // When set, every edge gets this force density (replacing the file's).
  std::optional<double> uniform_force_density;
  // When set, loads are the fixed loads (`loads` - `self_weight_loads`, zero
  // when absent) plus self_weight->density x thickness x the dual area on the
  // solved surface, iterated until they agree (core/scene_self_weight.h);
  // load_density must be unset.
  std::optional<SelfWeightOptions> self_weight;
};

// The checks every vertical solve needs, throwing InputError naming `source`:
// a non-empty network, a support, #E force densities, and a support in every
// part of the network joined by edges of positive force density.
void check_network_can_stand(const Scene& scene, const std::string& source, const Eigen::VectorXd& force_densities);

// Throws InputError (naming `source` and the element) when the scene cannot
// be solved as given: an empty network, missing loads or force densities, a
// part of the network with no support. Throws NumericalFailure when the
// factorisation fails, the self-weight iteration does not converge, or the
// solved heights miss equilibrium by more than kMaxRelativeResidual (the
// message gives the residual reached). On success scene.vertices(:, 2),
// scene.loads (and scene.self_weight_loads with self-weight) and
// scene.report (max_residual, max_relative_residual, seconds, self_weight,
// ...) are set.
VerticalEquilibriumResult solve_scene_equilibrium(Scene& scene, const std::string& source,
                                                  const SceneEquilibriumOptions& options = {});

}  // namespace voussoir
