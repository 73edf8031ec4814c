#pragma once
// What `voussoir view`, `render` and `export` do to a scene before showing
// it, so the three show the same picture (GL-free):
//   - a scene with weights but no faces (the input of `from-weights`) gets
//     its mesh from mesh_from_weights (Liu et al. 2013 Sec. 3.2-3.4);
//   - an unsolved network (every free z is 0, with force densities and a
//     load per vertex, as examples/square_vault.json) gets its heights from
//     vertical equilibrium (Panozzo et al. 2013 Eq. 4; Liu et al. 2013 Eq. 2);
//     when that solve fails the scene is shown as it is.
// A best-fit input without vertices is left as it is: its target, domain
// and supports are shown from its "bestfit" block (scene_geometry.h).

#include <string>

#include "core/scene.h"

namespace voussoir::viewer {

enum class SceneOnLoad { AsIs, MeshFromWeights, HeightsSolved };

// Completes or solves `scene` in place as above; `source` names it in
// errors. Throws NumericalFailure when mesh_from_weights fails.
SceneOnLoad prepare_scene_for_display(Scene& scene, const std::string& source);

// " (mesh from its weights)", " (heights solved on load)" or "".
std::string scene_on_load_note(SceneOnLoad what);

}  // namespace voussoir::viewer
