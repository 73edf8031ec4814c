#pragma once
// The `fit-weights` scene job (Liu et al. 2013 Sec. 3.4, the QP of Eq. 15):
// power weights that fit a scene's self-supporting triangle mesh, stored in
// the scene with the fitted Hodge stars as force densities, so that any mesh
// in equilibrium (a best-fit result, Panozzo et al. 2013) becomes editable
// by its weights. `voussoir fit-weights` and the viewer's pipeline step both
// call it. Vertices are not changed.

#include <string>

#include "core/power/weights_from_mesh.h"
#include "core/scene.h"

namespace voussoir {

struct SceneFitWeightsOptions {
  int fixed_vertex = 0;      // its weight is fixed (shift invariance)
  bool from_zero = false;    // ignore the scene's own "weights" as a start
  bool verbose = false;      // print the augmented-Lagrangian updates
};

// An interior supported vertex where the input's force densities do not
// balance horizontally (ratio: |sum_j q_ij (p_j - p_i)| / sum_j |q_ij| |p_j - p_i|).
struct InteriorSupportReaction {
  double ratio = 0;
  int vertex = -1;  // -1: no interior support, or no force densities in the input
};

struct SceneFitWeightsResult {
  WeightsFromMeshResult fit;
  // The heights the weights reproduce on this triangulation (the vertical
  // equilibrium of the fitted force densities) against the input's:
  // max |z_weights - z_input| (over the bounding box diagonal and the height
  // range in the report); -1 when that solve fails.
  double reproduced_max_height_difference = -1;
  double diagonal = 0, height_range = 0;
  // The largest horizontal reaction the input leans on at an interior
  // support: weights cannot give one (Liu et al. 2013 Sec. 3.3), so a fit
  // that does not reproduce the mesh names it in fit.message.
  InteriorSupportReaction interior_support_reaction;
};

// Inputs:  scene   #V vertices (x, y, z), triangle faces, supports, #V loads;
//                  edges, when listed, must be triangle edges
//          source  the file named in errors
// Outputs: scene   weights (#V), force_densities (#E, 0 on boundary edges),
//                  segments when the scene had or the fit gave them, report
// Throws InputError (faces not triangles, loads missing, fixed vertex out of
// range, an edge in no triangle) and NumericalFailure with the figures
// reached when the QP does not converge; the scene is unchanged then.
SceneFitWeightsResult fit_scene_weights(Scene& scene, const std::string& source,
                                        const SceneFitWeightsOptions& options = {});

}  // namespace voussoir
