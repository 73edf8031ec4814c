#pragma once
// Scene format v1 (docs/scene-format.md): the form diagram of a thrust
// network with its supports, loads, force densities and power weights.
// Connectivity (faces, edges) is kept apart from geometry (vertices).

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/scene_fields.h"

namespace voussoir {

struct Scene {
  // #V by 3 positions: x, y in plan; z is the fixed height at a supported
  // vertex and the solved height elsewhere.
  Eigen::MatrixX3d vertices;
  // Polygons, counter-clockwise in plan, 0-based vertex indices.
  std::vector<std::vector<int>> faces;
  // #E by 2 thrust-network edges. When the file has none they are derived
  // from `faces` and `edges_from_file` is false (and they are not written).
  Eigen::MatrixX2i edges;
  bool edges_from_file = false;
  // Indices of supported vertices.
  std::vector<int> supports;
  // #V vertical loads, positive downward; empty when absent.
  Eigen::VectorXd loads;
  // #V the part of `loads` that is self-weight, written by --self-weight
  // (core/scene_self_weight.h): loads - self_weight_loads are the fixed loads
  // a later --self-weight adds its self-weight to. Empty when absent.
  Eigen::VectorXd self_weight_loads;
  // #V shell thickness per vertex (>= 0; COMPAS's vertex attribute `t`): with
  // it --self-weight RHO is a density and loads RHO t_i A_i. Empty when absent.
  Eigen::VectorXd thickness;
  // #E force densities aligned with `edges` (q >= 0: compression); empty when absent.
  Eigen::VectorXd force_densities;
  // #V power weights (Liu et al. 2013 Sec. 3.2); empty when absent.
  Eigen::VectorXd weights;
  // The direction field of a generated form diagram (`form-diagram`).
  std::optional<DirectionFieldSamples> field;
  // A quad mesh in plan to cut the blocks from (`quad_mesh`).
  std::optional<PlanQuadMesh> quad_mesh;
  // The block assembly cut from the surface (`blocks`).
  std::optional<BlockAssembly> blocks;
  // The rigid-block equilibrium verdict on `blocks` (`stand`).
  std::optional<StandAnalysis> stand;
  // The reciprocal (force) diagram (`force_diagram`).
  std::optional<ForceDiagram> force_diagram;
  // The plan domain of a power-diagram scene as vertex loops (`boundary`).
  std::optional<DomainLoops> boundary;
  // Boundary segment tuples (`segments`); present and empty is kept as such.
  std::optional<std::vector<BoundarySegment>> segments;
  // #T by 3 triangles `from-weights` flips from instead of a constrained
  // Delaunay triangulation (`initial_triangles`).
  std::optional<Eigen::MatrixX3i> initial_triangles;
  // #V target heights of a best fit (`target_heights`); empty when absent.
  Eigen::VectorXd target_heights;
  // What a COMPAS FormDiagram file held beyond the fields above (`compas`).
  std::optional<CompasDiagramRecord> compas;
  // Written by commands: what was solved, quality figures, seconds.
  nlohmann::json report = nlohmann::json::object();
  // Every other top-level field of the file, kept so it survives a round trip.
  nlohmann::json extra = nlohmann::json::object();

  int num_vertices() const { return static_cast<int>(vertices.rows()); }
  int num_edges() const { return static_cast<int>(edges.rows()); }
  // #V flags, true at supported vertices.
  std::vector<bool> supported_mask() const;
};

}  // namespace voussoir
