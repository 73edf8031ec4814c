#include "core/scene_self_weight.h"

#include "core/input_error.h"

namespace voussoir {

Eigen::VectorXd scene_fixed_loads(const Scene& scene, const std::string& source) {
  const Eigen::Index count = scene.num_vertices();
  auto check_size = [&](const char* name, const Eigen::VectorXd& values) {
    if (values.size() != 0 && values.size() != count)
      throw InputError(source, name,
                       "has " + std::to_string(values.size()) + " entries but there are " + std::to_string(count) +
                           " vertices",
                       "give exactly one value per vertex, or remove it");
  };
  check_size("thickness", scene.thickness);
  check_size("self_weight_loads", scene.self_weight_loads);
  for (Eigen::Index v = 0; v < scene.thickness.size(); ++v)
    if (!(scene.thickness(v) >= 0))
      throw InputError(source, "thickness[" + std::to_string(v) + "]", "is negative",
                       "give every vertex a thickness >= 0 (0: no self-weight there)");
  if (scene.loads.size() == 0) {
    if (scene.self_weight_loads.size() > 0)
      throw InputError(source, "self_weight_loads", "is given without \"loads\" (it is the self-weight part of them)",
                       "remove \"self_weight_loads\", or give the \"loads\" it was written with");
    return Eigen::VectorXd::Zero(count);
  }
  check_size("loads", scene.loads);
  if (scene.self_weight_loads.size() == 0) return scene.loads;
  return scene.loads - scene.self_weight_loads;
}

SelfWeightResult apply_scene_self_weight(Scene& scene, const std::string& source,
                                         const HeightsForLoads& heights_for_loads, const SelfWeightOptions& options) {
  const Eigen::VectorXd fixed_loads = scene_fixed_loads(scene, source);
  SelfWeightResult result = iterate_self_weight(scene.vertices, scene.faces, scene.supported_mask(), fixed_loads,
                                                scene.thickness, heights_for_loads, options);
  if (!result.converged) throw NumericalFailure(source + ": " + result.message);
  scene.loads = result.loads;
  scene.self_weight_loads = result.loads - fixed_loads;
  return result;
}

}  // namespace voussoir
