#include "core/compas/form_pattern.h"

#include "core/compas/compas_defaults.h"

namespace voussoir {

std::string pattern_kind_name(PatternKind kind) {
  switch (kind) {
    case PatternKind::Ortho: return "ortho";
    case PatternKind::Cross: return "cross";
    case PatternKind::Fan: return "fan";
    case PatternKind::Circular: return "circular";
    case PatternKind::Arch: return "arch";
  }
  return "";
}

namespace {

Scene pattern_of_kind(const FormPatternOptions& options) {
  switch (options.kind) {
    case PatternKind::Ortho: return ortho_pattern(options.ortho);
    case PatternKind::Cross: return cross_pattern(options.cross);
    case PatternKind::Fan: return fan_pattern(options.fan);
    case PatternKind::Circular: return circular_pattern(options.circular);
    case PatternKind::Arch: return arch_pattern(options.arch);
  }
  return {};
}

}  // namespace

Scene form_pattern_scene(const FormPatternOptions& options) {
  Scene scene = pattern_of_kind(options);
  scene.force_densities = Eigen::VectorXd::Constant(scene.num_edges(), compas_files::kDefaultForceDensity);
  scene.report["pattern"] = {{"kind", pattern_kind_name(options.kind)},
                             {"vertices", scene.num_vertices()},
                             {"edges", scene.num_edges()},
                             {"faces", scene.faces.size()},
                             {"supports", scene.supports.size()}};
  return scene;
}

}  // namespace voussoir
