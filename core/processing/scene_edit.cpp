#include "core/processing/scene_edit.h"

#include "core/input_error.h"

#include <cmath>
#include <sstream>

namespace voussoir {
namespace {

// --change within weight_change_limit of the scene (exit 2 naming the range).
void check_change(const Scene& scene, double change, const std::string& source) {
  const double limit = weight_change_limit(scene.vertices);
  if (std::abs(change) <= limit) return;
  std::ostringstream problem, fix;
  problem << change << " is beyond +-" << limit
          << ", 1e3 times the squared plan diagonal of this scene: weights are squared lengths, and a change that "
             "large gives one power cell the whole plan and is not resolved in double precision";
  fix << "give --change within +-" << limit;
  throw InputError(source, "--change", problem.str(), fix.str());
}

// The weight change of a vertex edit: the falloff, or the vertex alone.
Eigen::VectorXd vertex_change(const Scene& scene, const SceneEditSpec& spec, const std::string& source) {
  if (scene.weights.size() != scene.num_vertices())
    throw InputError(source, "weights", "editing needs one power weight per vertex",
                     "run `voussoir weights-from-reciprocal` or `voussoir fit-weights` first");
  if (spec.vertex < 0 || spec.vertex >= scene.num_vertices())
    throw InputError(source, "--vertex " + std::to_string(spec.vertex),
                     "the scene has " + std::to_string(scene.num_vertices()) + " vertices",
                     "give a vertex index from 0 to " + std::to_string(scene.num_vertices() - 1));
  check_change(scene, spec.change, source);
  Eigen::VectorXd change = Eigen::VectorXd::Zero(scene.num_vertices());
  if (spec.sigma > 0) change = falloff_weight_change(scene.vertices, spec.vertex, spec.change, spec.sigma);
  else change(spec.vertex) = spec.change;
  return change;
}

void write_edit_report(const SceneEditResult& result, Scene& scene) {
  const WeightEditResult& edit = result.edit;
  scene.report["command"] = "edit";
  scene.report["edit"] = result.kind;
  scene.report["edge_flips_from_previous"] = edit.edge_flips;
  scene.report["topology_kept"] = edit.topology_kept;
  scene.report["min_interior_hodge_star"] = edit.min_interior_star;
  scene.report["eq15_objective"] = edit.objective;
  scene.report["penalty_rounds"] = edit.penalty_rounds;
  scene.report["max_segment_plane_misfit"] = edit.max_segment_plane_misfit;
  scene.report["edit_seconds"] = edit.seconds;
}

}  // namespace

SceneEditResult edit_scene(Scene& scene, const SceneEditSpec& spec, const std::string& source) {
  WeightEditOptions options;
  options.source = source;
  options.relative_star_margin = spec.relative_star_margin;
  SceneEditResult result;
  switch (spec.kind) {
    case SceneEditKind::SegmentPoints:
      result.kind = "segment points (Liu Fig. 10)";
      result.edit = edit_segments_keep_topology(scene, spec.segment_points, options);
      break;
    case SceneEditKind::SharpFeature:
      result.kind = "sharp feature (Liu Fig. 11)";
      check_change(scene, spec.change, source);
      result.edit = create_sharp_feature(scene, spec.feature, spec.change, spec.width, options);
      break;
    case SceneEditKind::Vertex: {
      const Eigen::VectorXd change = vertex_change(scene, spec, source);
      result.kind = spec.keep_topology ? "weights, topology kept (Liu Eq. 15)" : "weights";
      result.edit = spec.keep_topology ? edit_weights_keep_topology(scene, scene.weights + change, {}, options)
                                       : edit_weights(scene, scene.weights + change, options);
      break;
    }
  }
  if (!result.edit.success) throw NumericalFailure("edit " + result.kind + ": " + result.edit.message);
  write_edit_report(result, scene);
  return result;
}

}  // namespace voussoir
