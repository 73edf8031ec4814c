#include "core/power/scene_from_weights.h"

#include <algorithm>
#include <sstream>

#include "core/input_error.h"
#include "core/plan_loops.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

std::string hidden_vertices_warning(const std::string& source, const Scene& scene, const std::vector<int>& hidden) {
  if (hidden.empty()) return {};
  Eigen::Index largest = 0;
  scene.weights.maxCoeff(&largest);
  const Eigen::Vector2d extent =
      scene.vertices.leftCols<2>().colwise().maxCoeff() - scene.vertices.leftCols<2>().colwise().minCoeff();
  std::ostringstream warning;
  warning << "warning: " << source << ": " << hidden.size() << " of " << scene.num_vertices()
          << " vertices are hidden (empty power cells; they carry no force):";
  for (size_t k = 0; k < std::min<size_t>(hidden.size(), 8); ++k) warning << " " << hidden[k];
  warning << (hidden.size() > 8 ? " ... The largest" : ". The largest") << " weight is " << scene.weights[largest]
          << " at vertex " << largest << "; weights are areas in plan units squared (the plan's diagonal squared is "
          << extent.squaredNorm() << "): lower it if the holes are not intended.";
  return warning.str();
}

// The scene's `boundary` loops must bound a plan domain (core/plan_loops.h).
void check_boundary_loops(const Scene& scene, const std::string& source) {
  if (!scene.boundary) return;
  std::vector<std::vector<Eigen::Vector2d>> loops;
  std::vector<std::string> names;
  auto add = [&](const std::vector<int>& loop, const std::string& name) {
    std::vector<Eigen::Vector2d> points;
    for (int v : loop) points.push_back(scene.vertices.row(v).head<2>().transpose());
    loops.push_back(std::move(points));
    names.push_back(name);
  };
  const bool has_outer = !scene.boundary->outer.empty();
  if (has_outer) add(scene.boundary->outer, "boundary.outer");
  for (size_t h = 0; h < scene.boundary->holes.size(); ++h)
    add(scene.boundary->holes[h], "boundary.holes[" + std::to_string(h) + "]");
  check_plan_loops(loops, names, has_outer, source);
}

}  // namespace

SceneFromWeightsResult solve_scene_from_weights(Scene& scene, const std::string& source,
                                                const SceneFromWeightsOptions& options) {
  MeshFromWeightsOptions mesh_options;
  mesh_options.source = source;
  mesh_options.load_density_over_power_cell_area = options.load_density;
  mesh_options.always_flip = options.always_flip;
  if (scene.initial_triangles) mesh_options.initial_triangles = *scene.initial_triangles;
  check_boundary_loops(scene, source);
  SceneFromWeightsResult result;
  result.mesh = mesh_from_weights(scene, mesh_options);
  if (!result.mesh.success) throw NumericalFailure(source + ": " + result.mesh.message);
  check_relative_residual(result.mesh.max_relative_residual, source, "from-weights");
  store_mesh_from_weights(result.mesh, scene);
  result.hidden_vertices_warning = hidden_vertices_warning(source, scene, result.mesh.hidden_vertices);
  return result;
}

}  // namespace voussoir
