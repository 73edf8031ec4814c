#pragma once
// The `voussoir bestfit` job: reads the "bestfit" block of a scene (target,
// domain or given form diagram, supports, loads, options; docs/bestfit.md),
// runs best_fit (core/bestfit/bestfit.h) and writes the result into the scene:
// vertices (x, y, z), faces, edges, supports, loads, force_densities,
// `force_diagram`, `target_heights`, `boundary`, and `report`
// (hausdorff_normalized, max_relative_residual, reciprocal_max_angle_deg,
// iterations, seconds, ...).

#include <optional>
#include <string>

#include "core/bestfit/bestfit.h"
#include "core/bestfit/bestfit_spec.h"
#include "core/bestfit/form_diagram_grid.h"
#include "core/progress.h"
#include "core/scene.h"

namespace voussoir {

// The form diagram Gamma_+ solve_scene_bestfit generates from the scene's
// "bestfit.domain" block (same InputErrors; `spacing` overrides the block's).
FormDiagram generate_form_diagram(const Scene& scene, const std::string& source, std::optional<double> spacing = {});

// Throws InputError naming `source` for a malformed block; NumericalFailure
// when a numerical stage fails (the message carries the figures reached).
// On success the scene holds the result.
BestFitResult solve_scene_bestfit(Scene& scene, const std::string& source, const SceneBestFitOverrides& overrides = {});

}  // namespace voussoir
