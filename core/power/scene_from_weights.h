#pragma once
// The `from-weights` scene job (Liu et al. 2013 Sec. 3.4, "Computing the 3D
// mesh"): the self-supporting mesh of the scene's weighted points, stored in
// the scene (faces, edges, force densities as Hodge stars, every z, the
// force diagram, the boundary segments and the report;
// core/power/mesh_from_weights.h). `voussoir from-weights`, the viewer's
// pipeline step and the viewer's completion of a scene with weights but no
// faces all call it.

#include <string>

#include "core/power/mesh_from_weights.h"
#include "core/scene.h"

namespace voussoir {

struct SceneFromWeightsOptions {
  double load_density = 0;   // > 0: loads are this density x power-cell area instead of the scene's
  bool always_flip = false;  // constrained Delaunay + edge flips (Liu Sec. 3.2) even on convex, hole-free plans
};

struct SceneFromWeightsResult {
  MeshFromWeightsResult mesh;
  // Empty, or the warning for hidden vertices (legitimate holes, Liu Sec. 3.2,
  // but often a weight far too large for the plan): how many, which, the
  // largest weight against the plan's diagonal squared.
  std::string hidden_vertices_warning;
};

// Inputs:  scene   #V vertices (plan x, y; z read at supports), #V weights,
//                  supports, #V loads (unless options.load_density > 0),
//                  optional boundary, segments and initial_triangles
//          source  the file named in errors
// Outputs: scene   faces, edges, force_densities (#E), every z, force_diagram,
//                  segments, report (core/power/mesh_from_weights.h,
//                  store_mesh_from_weights)
// Throws InputError naming `source` for missing or malformed fields, and
// NumericalFailure with the solver's message when the mesh cannot be built
// or its heights miss equilibrium by more than kMaxRelativeResidual
// (core/vertical_equilibrium.h); the scene is unchanged then.
SceneFromWeightsResult solve_scene_from_weights(Scene& scene, const std::string& source,
                                                const SceneFromWeightsOptions& options = {});

}  // namespace voussoir
