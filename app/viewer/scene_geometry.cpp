#include "app/viewer/scene_geometry.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "app/viewer/power_geometry.h"
#include "core/bestfit/reciprocal_from_force_densities.h"
#include "core/blocks/shell_offsets.h"
#include "core/input_error.h"
#include "core/power/scene_weights_from_reciprocal.h"
#include "core/power/weights_from_force_diagram.h"
#include "core/scene_thickness.h"
#include "core/network.h"
#include "core/support_reactions.h"
#include "core/vertical_equilibrium.h"

namespace voussoir::viewer {
namespace {

// True when `geometry` was built from an assembly equal to `assembly` (edits
// of the form diagram leave the blocks as they are: no rebuild per drag).
bool built_from(const BlockGeometry& geometry, const BlockAssembly& assembly) {
  if (geometry.num_blocks() != static_cast<int>(assembly.blocks.size()) || geometry.points.rows() != assembly.points.rows() ||
      geometry.points != assembly.points)
    return false;
  for (int b = 0; b < geometry.num_blocks(); ++b) {
    const auto& built = geometry.blocks[b];
    const auto& source = assembly.blocks[b];
    if (built.faces != source.faces || built.support != source.support || built.mass != source.mass ||
        built.volume != source.volume || built.centroid != source.centroid)
      return false;
  }
  size_t pairs = 0;
  for (const auto& block : geometry.blocks) pairs += block.neighbours.size();
  return pairs == 2 * assembly.interfaces.size();
}

// An unsolved best-fit input: its target over the diagram best-fit starts from.
void update_bestfit_preview(const Scene& scene, const std::string& source, SceneGeometry& geometry) {
  geometry.bestfit_preview.reset();
  geometry.bestfit_preview_error.clear();
  if (scene.num_vertices() > 0 || !scene.extra.contains("bestfit")) return;
  try {
    geometry.bestfit_preview = preview_scene_bestfit(scene, source.empty() ? "scene" : source);
  } catch (const std::exception& error) {
    geometry.bestfit_preview_error = error.what();
    return;
  }
  const BestFitPreview& preview = *geometry.bestfit_preview;
  if (preview.start.plan.rows() == 0) return;
  geometry.lo << preview.start.plan.colwise().minCoeff().transpose(), preview.target_heights.minCoeff();
  geometry.hi << preview.start.plan.colwise().maxCoeff().transpose(), preview.target_heights.maxCoeff();
}

// Reactions at the supports and the shell's offsets: what the 3D view's
// force arrows and intrados / extrados draw.
void update_reactions_and_thickness(const Scene& scene, SceneGeometry& geometry) {
  geometry.reactions.resize(0, 3);
  geometry.total_vertical_reaction = geometry.total_load = 0;
  if (geometry.has_force_densities) {
    const SupportReactionsResult reactions = support_reactions(scene.vertices, geometry.edges, geometry.force_densities,
                                                               geometry.loads, geometry.supported);
    geometry.reactions = reactions.reactions;
    geometry.total_vertical_reaction = reactions.total_reaction.z();
    geometry.total_load = reactions.total_load;
  }
  const SceneThickness thickness = scene_thickness(scene);
  geometry.thickness = thickness.per_vertex;
  geometry.thickness_source = thickness.source;
  geometry.thickness_failure.clear();
  geometry.intrados.resize(0, 3);
  geometry.extrados.resize(0, 3);
  if (!thickness.known() || scene.faces.empty()) return;
  ShellOffsets offsets = shell_offset_surfaces(scene.vertices, scene.faces, thickness.per_vertex);
  geometry.thickness_failure = offsets.failure;
  if (!offsets.ok()) return;
  geometry.intrados = std::move(offsets.intrados);
  geometry.extrados = std::move(offsets.extrados);
}

}  // namespace

SceneGeometry build_scene_geometry(const Scene& scene, const std::string& source) {
  SceneGeometry geometry;
  update_scene_geometry(scene, geometry, source);
  return geometry;
}

namespace {

// Faces, edges, fans and edge-face incidence, kept when the scene's are
// unchanged: a live weight drag without flips moves vertices only.
void update_connectivity(const Scene& scene, SceneGeometry& geometry) {
  const Eigen::MatrixX2i derived_edges = scene.edges.rows() ? Eigen::MatrixX2i() : edges_from_faces(scene.faces);
  const Eigen::MatrixX2i& edges = scene.edges.rows() ? scene.edges : derived_edges;
  const bool same_connectivity = geometry.connectivity_id != 0 && geometry.faces == scene.faces &&
                                 geometry.edges.rows() == edges.rows() && geometry.edges == edges;
  if (same_connectivity) return;
  static std::atomic<long> next_connectivity_id{1};
  geometry.connectivity_id = next_connectivity_id++;
  geometry.faces = scene.faces;
  geometry.edges = edges;
  int num_triangles = 0;
  for (const auto& face : scene.faces) num_triangles += std::max<int>(0, static_cast<int>(face.size()) - 2);
  geometry.triangles.resize(num_triangles, 3);
  geometry.triangle_face.clear();
  geometry.triangle_face.reserve(num_triangles);
  int t = 0;
  geometry.all_triangles = true;
  for (int f = 0; f < static_cast<int>(scene.faces.size()); ++f) {
    const auto& face = scene.faces[f];
    geometry.all_triangles = geometry.all_triangles && face.size() == 3;
    for (size_t k = 1; k + 1 < face.size(); ++k, ++t) {
      geometry.triangles.row(t) << face[0], face[k], face[k + 1];
      geometry.triangle_face.push_back(f);
    }
  }
  geometry.edge_faces = edge_adjacent_faces(scene.faces, geometry.edges);
}

// The per-vertex and per-edge fields and the cross field, copied from the
// scene (empty where the scene has none of the right size).
void copy_scene_fields(const Scene& scene, SceneGeometry& geometry) {
  geometry.vertices = scene.vertices;
  const int num_vertices = scene.num_vertices(), num_edges = static_cast<int>(geometry.edges.rows());
  geometry.supported = scene.supported_mask();
  if (static_cast<int>(geometry.supported.size()) != num_vertices) geometry.supported.assign(num_vertices, false);
  geometry.has_force_densities = scene.force_densities.size() == num_edges && num_edges > 0;
  if (geometry.has_force_densities) geometry.force_densities = scene.force_densities;
  else geometry.force_densities.setZero(num_edges);
  if (scene.weights.size() == num_vertices) geometry.weights = scene.weights;
  else geometry.weights.resize(0);
  if (scene.loads.size() == num_vertices) geometry.loads = scene.loads;
  else geometry.loads.resize(0);
  geometry.target_heights.resize(0);
  geometry.field_points.resize(0, 2);
  geometry.field_angles.resize(0);
  geometry.singular_points.resize(0, 2);
  geometry.singular_indices.resize(0);
  if (scene.field) {
    geometry.field_symmetry = scene.field->symmetry;
    geometry.field_points = scene.field->points;
    geometry.field_angles = scene.field->angles;
    const auto& singularities = scene.field->singularities;
    geometry.singular_points.resize(static_cast<Eigen::Index>(singularities.size()), 2);
    geometry.singular_indices.resize(static_cast<Eigen::Index>(singularities.size()));
    for (size_t k = 0; k < singularities.size(); ++k) {
      geometry.singular_points.row(static_cast<Eigen::Index>(k)) = singularities[k].point.transpose();
      geometry.singular_indices(static_cast<Eigen::Index>(k)) = singularities[k].index_numerator;
    }
  }
}

// Vertices in no face of a scene with weights (hidden by the regular triangulation).
void find_hidden_vertices(const Scene& scene, SceneGeometry& geometry) {
  const int num_vertices = scene.num_vertices();
  geometry.hidden_vertices.clear();
  if (!geometry.has_weights() || scene.faces.empty()) return;
  std::vector<bool> in_face(static_cast<size_t>(num_vertices), false);
  for (const auto& face : scene.faces)
    for (int v : face)
      if (v >= 0 && v < num_vertices) in_face[static_cast<size_t>(v)] = true;
  for (int v = 0; v < num_vertices; ++v)
    if (!in_face[static_cast<size_t>(v)]) geometry.hidden_vertices.push_back(v);
}

// The power diagram of weights integrated from best-fit's force diagram,
// from the cache while its inputs are unchanged.
const SceneGeometry::PowerFromForceDiagram& integrate_power_from_force_diagram(const Scene& scene,
                                                                               const Eigen::MatrixX2d& plan,
                                                                               SceneGeometry& geometry) {
  SceneGeometry::PowerFromForceDiagram& cache = geometry.power_from_force_cache;
  const ForceDiagram& force = *scene.force_diagram;
  const auto same = [](const auto& a, const auto& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
  };
  if (cache.connectivity_id == geometry.connectivity_id && same(cache.plan, plan) &&
      same(cache.force_vertices, force.vertices) && same(cache.force_edges, force.edges))
    return cache;
  cache = SceneGeometry::PowerFromForceDiagram{};
  try {
    WeightsFromForceDiagramResult power =
        weights_from_force_diagram(plan, scene.faces, geometry.edges, force.vertices, force.edges);
    cache.power_vertices = std::move(power.power_vertices);
    cache.disagreement = power.max_vertex_distance;
    cache.integrated = true;
  } catch (const InputError&) {
    // A force diagram that does not fit the faces: no power diagram to draw.
  } catch (const NumericalFailure&) {
    // Weights that cannot be integrated (singular equations): none drawn.
  }
  cache.connectivity_id = geometry.connectivity_id;
  cache.plan = plan;
  cache.force_vertices = force.vertices;
  cache.force_edges = force.edges;
  return cache;
}

// The power diagram and the force diagram shown: the scene's, else the power
// diagram's rotated, else the reciprocal of the force densities.
void update_force_diagram(const Scene& scene, SceneGeometry& geometry) {
  const int num_edges = static_cast<int>(geometry.edges.rows());
  const Eigen::MatrixX2d plan = scene.vertices.leftCols(2);
  const bool bestfit = has_bestfit_force_diagram(scene);
  if (geometry.has_weights() && (geometry.all_triangles || bestfit) && !scene.faces.empty()) {
    geometry.power_vertices = weighted_circumcenters(plan, scene.faces, geometry.weights);
    const Eigen::VectorXd stars = hodge_stars(plan, geometry.edges, geometry.edge_faces, geometry.power_vertices);
    for (int e = 0; e < num_edges; ++e) geometry.negative_hodge_stars += stars[e] < 0 ? 1 : 0;
    geometry.power_edges = geometry.edge_faces;
  } else if (bestfit && !scene.faces.empty()) {
    const SceneGeometry::PowerFromForceDiagram& cache = integrate_power_from_force_diagram(scene, plan, geometry);
    if (cache.integrated) {
      geometry.power_vertices = cache.power_vertices;
      geometry.power_edges = geometry.edge_faces;
      geometry.power_from_force_diagram = true;
      geometry.power_disagreement = cache.disagreement;
    }
  }
  // No edge where best-fit's force diagram has no dual (supported edges) or a
  // face has no power-diagram vertex.
  for (int e = 0; e < static_cast<int>(geometry.power_edges.rows()); ++e) {
    const int left = geometry.power_edges(e, 0), right = geometry.power_edges(e, 1);
    const bool drawn = left >= 0 && right >= 0 && geometry.power_vertices.row(left).allFinite() &&
                       geometry.power_vertices.row(right).allFinite() && !(bestfit && scene.force_diagram->edges(e, 0) < 0);
    if (!drawn) geometry.power_edges.row(e) << -1, -1;
  }
  if (scene.force_diagram && scene.force_diagram->edges.rows() == num_edges) {
    geometry.force_vertices = scene.force_diagram->vertices;
    geometry.force_edges = scene.force_diagram->edges;
    geometry.force_diagram_source = ForceDiagramSource::Scene;
  }
  if (!geometry.has_force_diagram() && geometry.power_vertices.rows() > 0) {
    geometry.force_vertices = rotate_plus_90(geometry.power_vertices);
    geometry.force_edges = geometry.edge_faces;
    for (int e = 0; e < num_edges; ++e)
      if (geometry.force_edges(e, 0) < 0 || geometry.force_edges(e, 1) < 0) geometry.force_edges.row(e) << -1, -1;
    geometry.force_diagram_source = ForceDiagramSource::PowerDiagram;
  }
  // Force densities alone (no weights, no diagram): their reciprocal diagram when the plan is in equilibrium.
  if (!geometry.has_force_diagram() && geometry.has_force_densities && !geometry.has_weights() && !scene.faces.empty()) {
    const ReciprocalFromForceDensitiesResult reciprocal = reciprocal_from_force_densities(
        plan, scene.faces, geometry.edges, geometry.supported, geometry.force_densities);
    if (reciprocal.reciprocal) {
      geometry.force_vertices = reciprocal.diagram.vertices;
      geometry.force_edges = reciprocal.diagram.edges;
      geometry.force_diagram_source = ForceDiagramSource::Reciprocal;
    } else {
      geometry.force_diagram_absent = reciprocal.reason;
    }
  }
}

// The largest vertical equilibrium residual over the unsupported vertices, relative to their loads.
void measure_residual(const Scene& scene, SceneGeometry& geometry) {
  const int num_vertices = scene.num_vertices();
  if (!geometry.has_force_densities || scene.loads.size() != num_vertices) return;
  const Eigen::VectorXd residuals = vertical_equilibrium_residuals(geometry.edges, geometry.force_densities,
                                                                   scene.loads, scene.vertices.col(2),
                                                                   geometry.supported);
  const double max_load = scene.loads.cwiseAbs().maxCoeff();
  double worst = 0;
  for (int i = 0; i < num_vertices; ++i) {
    if (geometry.supported[i]) continue;
    worst = std::max(worst, std::abs(residuals[i]) / std::max(std::abs(scene.loads[i]), 1e-6 * max_load + 1e-300));
  }
  geometry.max_relative_residual = worst;
  geometry.has_residual = true;
}

// The blocks, rebuilt only when they changed, and the stability result's quantities, redone every time.
void update_blocks(const Scene& scene, SceneGeometry& geometry) {
  if (!scene.blocks) geometry.blocks = BlockGeometry();
  else if (!built_from(geometry.blocks, *scene.blocks)) geometry.blocks = build_block_geometry(*scene.blocks);
  auto& quantities = geometry.blocks.quantities;
  quantities.erase(std::remove_if(quantities.begin(), quantities.end(),
                                  [](const BlockQuantity& q) { return q.name == "interface force" || q.name == "cannot stand"; }),
                   quantities.end());
  geometry.stand = scene.blocks ? scene.stand : std::nullopt;
  if (geometry.stand) add_stand_quantities(*geometry.stand, geometry.blocks);
}

}  // namespace

std::string force_diagram_source_name(ForceDiagramSource source) {
  switch (source) {
    case ForceDiagramSource::None: return "";
    case ForceDiagramSource::Scene: return "scene";
    case ForceDiagramSource::PowerDiagram: return "power diagram (computed)";
    case ForceDiagramSource::Reciprocal: return "reciprocal (computed)";
  }
  return "";
}

void update_scene_geometry(const Scene& scene, SceneGeometry& geometry, const std::string& source) {
  update_connectivity(scene, geometry);
  copy_scene_fields(scene, geometry);
  geometry.power_vertices.resize(0, 2);
  geometry.power_edges.resize(0, 2);
  geometry.power_from_force_diagram = false;
  geometry.power_disagreement = 0;
  geometry.force_vertices.resize(0, 2);
  geometry.force_edges.resize(0, 2);
  geometry.force_diagram_source = ForceDiagramSource::None;
  geometry.force_diagram_absent.clear();
  geometry.negative_hodge_stars = 0;
  geometry.max_relative_residual = 0;
  geometry.has_residual = false;
  geometry.lo = Eigen::Vector3d::Zero();
  geometry.hi = Eigen::Vector3d::Ones();
  find_hidden_vertices(scene, geometry);
  if (scene.target_heights.size() == scene.num_vertices()) geometry.target_heights = scene.target_heights;
  update_force_diagram(scene, geometry);
  measure_residual(scene, geometry);
  if (scene.num_vertices() > 0) {
    geometry.lo = scene.vertices.colwise().minCoeff();
    geometry.hi = scene.vertices.colwise().maxCoeff();
  }
  geometry.source = source;
  update_reactions_and_thickness(scene, geometry);
  update_bestfit_preview(scene, source, geometry);
  update_blocks(scene, geometry);
}

int central_unsupported_vertex(const SceneGeometry& geometry) {
  const Eigen::Vector2d centre = 0.5 * (geometry.lo + geometry.hi).head<2>();
  int best = -1;
  double best_distance = 1e300;
  for (int i = 0; i < geometry.num_vertices(); ++i) {
    if (geometry.supported[i]) continue;
    const double d = (geometry.vertices.row(i).head<2>().transpose() - centre).norm();
    if (d < best_distance) best_distance = d, best = i;
  }
  return best;
}

Histogram force_density_histogram(const SceneGeometry& geometry, int bins) {
  Histogram histogram;
  histogram.counts.assign(std::max(1, bins), 0.f);
  if (!geometry.has_force_densities || geometry.num_edges() == 0) return histogram;
  histogram.min = geometry.force_densities.minCoeff();
  histogram.max = geometry.force_densities.maxCoeff();
  const double width = histogram.max > histogram.min ? histogram.max - histogram.min : 1.0;
  for (int e = 0; e < geometry.num_edges(); ++e) {
    const int bin = std::clamp(static_cast<int>((geometry.force_densities[e] - histogram.min) / width * bins), 0, bins - 1);
    histogram.counts[bin] += 1;
  }
  return histogram;
}

}  // namespace voussoir::viewer
