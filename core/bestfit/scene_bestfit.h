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
#include "core/bestfit/form_diagram_grid.h"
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

// Largest generated form diagram (estimated from the domain's bounding box
// and the spacing); a smaller spacing is refused with an InputError naming
// bestfit.domain.spacing and the smallest spacing that would do. The
// triangulation takes about 20 s and 1 GB there (docs/bestfit.md); the fit
// itself has not been measured at that size.
inline constexpr double kMaxGeneratedVertices = 1000000;

// The form diagram Gamma_+ solve_scene_bestfit generates from the scene's
// "bestfit.domain" block (same InputErrors; `spacing` overrides the block's),
// with the Delaunay options and counters of triangulate_domain (tests,
// benchmarks).
FormDiagram generate_form_diagram(const Scene& scene, const std::string& source, std::optional<double> spacing = {},
                                  const BowyerWatsonOptions& delaunay = {}, BowyerWatsonResult* delaunay_counters = nullptr);

// Throws InputError naming `source` for a malformed block; NumericalFailure
// when a numerical stage fails (the message carries the figures reached).
// On success the scene holds the result.
BestFitResult solve_scene_bestfit(Scene& scene, const std::string& source, const SceneBestFitOverrides& overrides = {});

}  // namespace voussoir
