#include "core/compas/scene_thickness.h"

#include <cmath>

namespace voussoir {
namespace {

bool usable(const nlohmann::json& value) {
  return value.is_number() && std::isfinite(value.get<double>()) && value.get<double>() >= 0;
}

SceneThickness compas_thickness(const CompasDiagramRecord& record, int num_vertices) {
  SceneThickness thickness;
  if (static_cast<int>(record.vertex_keys.size()) != num_vertices || num_vertices == 0) return thickness;
  const double kPlaceholder = 1.0;  // compas_tna's default t (core/compas/compas_defaults.h)
  double fallback = kPlaceholder;
  const auto found = record.default_vertex_attributes.find("t");
  if (found != record.default_vertex_attributes.end() && usable(*found)) fallback = found->get<double>();
  bool given = fallback != kPlaceholder;
  Eigen::VectorXd per_vertex = Eigen::VectorXd::Constant(num_vertices, fallback);
  for (int i = 0; i < num_vertices; ++i) {
    const auto attributes = record.vertex_attributes.find(std::to_string(record.vertex_keys[static_cast<size_t>(i)]));
    if (attributes == record.vertex_attributes.end() || !attributes->is_object()) continue;
    const auto t = attributes->find("t");
    if (t == attributes->end() || !usable(*t)) continue;
    per_vertex[i] = t->get<double>();
    given = true;
  }
  if (given) {
    thickness.per_vertex = std::move(per_vertex);
    thickness.source = "COMPAS t";
  }
  return thickness;
}

}  // namespace

SceneThickness scene_thickness(const Scene& scene) {
  SceneThickness thickness;
  if (scene.blocks && scene.blocks->thickness > 0 && std::isfinite(scene.blocks->thickness)) {
    thickness.per_vertex = Eigen::VectorXd::Constant(scene.num_vertices(), scene.blocks->thickness);
    thickness.source = "blocks.thickness";
    return thickness;
  }
  if (scene.compas) return compas_thickness(*scene.compas, scene.num_vertices());
  return thickness;
}

}  // namespace voussoir
