#pragma once
// A weight edit of a whole scene, the `voussoir edit` job (Liu et al. 2013
// Sec. 5), by one of core/processing/weight_editing.h's edits:
//   - a weight change at a vertex, spread by the falloff of Liu Sec. 5
//     (falloff_weight_change), free or with the topology kept (Liu Eq. 15);
//   - a sharp feature along a plan polyline (Liu Fig. 11);
//   - moved boundary-segment points (a_k, b_k) (Liu Fig. 10);
// then the edit's figures into scene.report (command, edit, flips, topology
// kept, least interior star, Liu Eq. 15 objective, penalty rounds, segment
// plane misfit, seconds).

#include <Eigen/Core>
#include <string>

#include "core/processing/weight_editing.h"
#include "core/scene.h"

namespace voussoir {

enum class SceneEditKind { Vertex, SharpFeature, SegmentPoints };

struct SceneEditSpec {
  SceneEditKind kind = SceneEditKind::Vertex;
  // Vertex: the vertex, its weight change (also the feature's) and the
  // falloff's sigma (squared plan distance; 0: the vertex alone);
  // keep_topology: Liu Eq. 15, no edge flips.
  int vertex = -1;
  double change = 0;
  double sigma = 0;
  bool keep_topology = false;
  Eigen::MatrixX2d feature;         // SharpFeature: #P by 2 plan polyline
  double width = 0;                 // its width; 0: half the mean edge length
  Eigen::MatrixX2d segment_points;  // SegmentPoints: #segments by 2 new (a_k, b_k); NaN rows stay
  double relative_star_margin = 1e-3;  // Liu Eq. 15: star >= margin x mean interior star
};

struct SceneEditResult {
  WeightEditResult edit;
  std::string kind;  // what was edited, as the report's "edit" says it
};

// Throws InputError naming `source` for a vertex edit of a scene without one
// weight per vertex or of a vertex out of range (and weight_editing.h's
// InputErrors); NumericalFailure ("edit KIND: why") when the edit fails, e.g.
// it would hide vertices or cannot keep the topology.
SceneEditResult edit_scene(Scene& scene, const SceneEditSpec& spec, const std::string& source);

}  // namespace voussoir
