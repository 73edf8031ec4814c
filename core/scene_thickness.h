#pragma once
// The shell thickness a scene knows, per vertex, and where it comes from:
//   - a block assembly's `blocks.thickness` (Panozzo et al. 2013 Sec. 6:
//     the blocks are extruded +-thickness/2 along the normals), the same at
//     every vertex;
//   - the scene's per-vertex `thickness` (docs/scene-format.md; import-compas
//     fills it from COMPAS's vertex attribute `t`, the thickness compas_tna's
//     self-weight is t x area of). COMPAS puts compas_tna's default t = 1 over
//     a file's own default when it loads one (core/compas/compas_defaults.h),
//     so an imported diagram with t = 1 everywhere says nothing, and is taken
//     as none.
// Without either it is empty: no thickness is drawn.

#include <Eigen/Core>
#include <string>

#include "core/scene.h"

namespace voussoir {

struct SceneThickness {
  Eigen::VectorXd per_vertex;  // #V thickness t_v, or empty when the scene has none
  std::string source;          // "blocks.thickness", "thickness" or "COMPAS t" (empty: none)
  bool known() const { return per_vertex.size() > 0; }
};

// Input: a scene (read by read_scene or converted from COMPAS).
// Output: its thickness per vertex, empty when unknown (the reader has
// checked every value is finite and >= 0).
SceneThickness scene_thickness(const Scene& scene);

}  // namespace voussoir
