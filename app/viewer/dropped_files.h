#pragma once
// Files dropped onto the viewer's window (GL-free): a scene (.json) opens;
// a height-field mesh (.obj, .ply, .off) becomes the best-fit target
// (Panozzo et al. 2013 Sec. 3: the target height field H) of the scene.

#include <string>
#include <vector>

#include "core/scene.h"

namespace voussoir::viewer {

struct DroppedFiles {
  std::string scene;                  // the first .json, empty when none
  std::string target;                 // the first .obj / .ply / .off, empty when none
  std::vector<std::string> ignored;   // the rest (other kinds, or a second of a kind)
};

// Sorts dropped paths by their extension (any case).
DroppedFiles sort_dropped_files(const std::vector<std::string>& paths);

// `scene` with the mesh as its best-fit target: a best-fit input keeps its
// block with the new target (and loses its now stale "target_heights"); any
// other scene is replaced by a new best-fit input for the mesh
// (bestfit_block_with_mesh_target). Throws InputError naming the mesh.
Scene scene_with_dropped_target(const Scene& scene, const std::string& mesh_path);

}  // namespace voussoir::viewer
