#pragma once
// The `voussoir horizontal` job (RhinoVAULT / COMPAS TNA's horizontal
// equilibrium; core/tna/horizontal_equilibrium.h): checks the form diagram,
// optionally relaxes its unsupported openings (core/tna/relax_openings.h),
// finds the force diagram and writes into the scene the plan (x, y; z kept),
// `force_densities`, the "force_diagram" field and report.horizontal.

#include <optional>
#include <string>

#include "core/scene.h"
#include "core/tna/horizontal_equilibrium.h"

namespace voussoir {

struct SceneHorizontalOptions {
  HorizontalOptions horizontal;
  // When set: first relax the form diagram so every unsupported opening sags
  // inward by this fraction of its chord (core/tna/relax_openings.h).
  std::optional<double> relax_openings_sag;
};

// Throws InputError naming `source` and the element for: no faces or no
// supports, alpha outside [0, 100], a tolerance <= 0, a fixed vertex out of
// range, a part of the form diagram with no support, a free vertex with one
// edge or two that are not opposite (it cannot be in horizontal equilibrium),
// faces that make no force diagram. Throws NumericalFailure (the angle
// reached) when the parallelisation does not converge; the scene is then
// unchanged.
HorizontalResult solve_scene_horizontal(Scene& scene, const std::string& source,
                                        const SceneHorizontalOptions& options = {});

}  // namespace voussoir
