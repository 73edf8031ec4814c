#include "app/viewer/scene_on_load.h"

#include "core/input_error.h"
#include "core/power/scene_from_weights.h"
#include "core/scene_equilibrium.h"

namespace voussoir::viewer {
namespace {

// Weights but no faces: the mesh of the regular triangulation.
bool complete_from_weights(Scene& scene, const std::string& source) {
  if (!scene.faces.empty() || scene.weights.size() != scene.num_vertices() || scene.num_vertices() < 3) return false;
  solve_scene_from_weights(scene, source);
  return true;
}

// Every free z is 0 while force densities and loads are given.
bool solve_if_flat(Scene& scene, const std::string& source) {
  if (scene.num_vertices() == 0 || scene.force_densities.size() == 0 || scene.loads.size() != scene.num_vertices())
    return false;
  const std::vector<bool> supported = scene.supported_mask();
  for (int i = 0; i < scene.num_vertices(); ++i)
    if (!supported[i] && scene.vertices(i, 2) != 0.0) return false;
  try {
    Scene solved = scene;
    solve_scene_equilibrium(solved, source);
    scene = std::move(solved);
    return true;
  } catch (const std::exception&) {
    return false;  // shown as it is; the viewer's Solve button and Quality panel remain
  }
}

}  // namespace

SceneOnLoad prepare_scene_for_display(Scene& scene, const std::string& source) {
  if (complete_from_weights(scene, source)) return SceneOnLoad::MeshFromWeights;
  if (solve_if_flat(scene, source)) return SceneOnLoad::HeightsSolved;
  return SceneOnLoad::AsIs;
}

std::string scene_on_load_note(SceneOnLoad what) {
  switch (what) {
    case SceneOnLoad::MeshFromWeights: return " (mesh from its weights)";
    case SceneOnLoad::HeightsSolved: return " (heights solved on load)";
    case SceneOnLoad::AsIs: return "";
  }
  return "";
}

}  // namespace voussoir::viewer
