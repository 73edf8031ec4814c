#pragma once
// The `voussoir bestfit` job: reads the "bestfit" block of a scene (target,
// domain or given form diagram, supports, loads, options; docs/bestfit.md),
// runs best_fit (core/bestfit/bestfit.h) and writes the result into the scene:
// vertices (x, y, z), faces, edges, supports, loads, force_densities, the
// extra fields "force_diagram", "target_heights", "boundary", and `report`
// (hausdorff_normalized, max_relative_residual, reciprocal_max_angle_deg,
// iterations, seconds, ...).

#include <optional>
#include <string>

#include "core/bestfit/bestfit.h"
#include "core/progress.h"
#include "core/scene.h"

namespace voussoir {

struct SceneBestFitOverrides {
  std::optional<std::string> method;  // "gauss-newton", "lbfgs" or "gradient-descent"
  std::optional<int> max_iterations;
  std::optional<double> spacing;      // form-diagram spacing for a domain
  std::optional<std::string> measure; // "surface" or "plan"
  std::optional<double> max_hausdorff_normalized;  // fail when the fit is farther
  std::optional<bool> allow_approximate;  // accept a target that cannot stand (status "approximate: ...")
  ProgressCallback progress;  // between iterations; returning false cancels (core/progress.h)
};

// Throws InputError naming `source` for a malformed block; NumericalFailure
// when a numerical stage fails (the message carries the figures reached).
// On success the scene holds the result.
BestFitResult solve_scene_bestfit(Scene& scene, const std::string& source, const SceneBestFitOverrides& overrides = {});

}  // namespace voussoir
