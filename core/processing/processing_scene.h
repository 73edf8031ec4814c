#pragma once
// Smoothing and remeshing of a whole scene (the `voussoir smooth` and
// `voussoir remesh` jobs): read the power-diagram parameterisation from the
// scene (weights, supports, loads; faces when they already are its regular
// triangulation, otherwise mesh_from_weights builds it), run
// core/processing/cimc_smoothing.h or stress_potential_remeshing.h, then
// rebuild every derived field through mesh_from_weights from the result's
// triangulation (faces, edges, force_densities, heights, "force_diagram",
// "segments") and write a report. On failure the scene is left unchanged and
// NumericalFailure is thrown.

#include <string>

#include "core/processing/cimc_smoothing.h"
#include "core/processing/stress_potential_remeshing.h"
#include "core/scene.h"

namespace voussoir {

// Throws InputError for a scene without weights or loads; NumericalFailure when
// the smoothing stops without a usable step or the final mesh cannot be built.
// A run that ends above tolerance still writes its result (report.converged = false);
// a cancelled one (options.progress returned false) throws and writes nothing.
CimcSmoothingResult smooth_scene(Scene& scene, const CimcSmoothingOptions& options, bool weight_averaging = false,
                                 const std::string& source = "scene");

StressPotentialRemeshingResult remesh_scene(Scene& scene, const StressPotentialRemeshingOptions& options,
                                            const std::string& source = "scene");

}  // namespace voussoir
