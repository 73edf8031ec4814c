#pragma once
// The shell thickness a scene knows, per vertex, and where it comes from:
//   - a block assembly's `blocks.thickness` (Panozzo et al. 2013 Sec. 6:
//     the blocks are extruded +-thickness/2 along the normals), the same at
//     every vertex;
//   - a COMPAS FormDiagram's vertex attribute `t` (compas_tna: the thickness
//     its self-weight is t x area), when some vertex gives its own t; the
//     others take the default t. COMPAS puts compas_tna's default t = 1 over
//     a file's own default when it loads one (core/compas/compas_defaults.h),
//     so a diagram nobody gave a thickness has t = 1 everywhere, which says
//     nothing, and is taken as none (a default other than 1 still counts).
// Without either it is empty: no thickness is drawn.

#include <Eigen/Core>
#include <string>

#include "core/scene.h"

namespace voussoir {

struct SceneThickness {
  Eigen::VectorXd per_vertex;  // #V thickness t_v, or empty when the scene has none
  std::string source;          // "blocks.thickness" or "COMPAS t" (empty: none)
  bool known() const { return per_vertex.size() > 0; }
};

// Input: a scene (read by read_scene or converted from COMPAS).
// Output: its thickness per vertex, empty when unknown. A `t` that is not a
// finite number >= 0 is ignored (the vertex takes the default).
SceneThickness scene_thickness(const Scene& scene);

}  // namespace voussoir
