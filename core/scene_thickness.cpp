#include "core/scene_thickness.h"

#include <cmath>

namespace voussoir {

SceneThickness scene_thickness(const Scene& scene) {
  SceneThickness thickness;
  if (scene.blocks && scene.blocks->thickness > 0 && std::isfinite(scene.blocks->thickness)) {
    thickness.per_vertex = Eigen::VectorXd::Constant(scene.num_vertices(), scene.blocks->thickness);
    thickness.source = "blocks.thickness";
    return thickness;
  }
  if (scene.thickness.size() != scene.num_vertices() || scene.num_vertices() == 0) return thickness;
  const double kCompasPlaceholder = 1.0;  // compas_tna's default t (core/compas/compas_defaults.h)
  const bool placeholder_only = scene.compas && (scene.thickness.array() == kCompasPlaceholder).all();
  if (placeholder_only) return thickness;
  thickness.per_vertex = scene.thickness;
  thickness.source = scene.compas ? "COMPAS t" : "thickness";
  return thickness;
}

}  // namespace voussoir
