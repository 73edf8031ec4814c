#pragma once
// The `voussoir blocks` job: staggered stone blocks cut from the solved
// surface S of a scene (Panozzo et al. 2013 Sec. 6, Panozzo Eq. 21,
// Fig. 10-11).
//
// Steps: the quad mesh Q in plan from a source the caller chooses, lifted
// onto S; vertex normals of S (area-weighted face normals of Q); the
// orientation field F per edge of Q; the block pattern (staggered or plain
// quads); extrusion into blocks; validation; sliding chains. On success
// scene.blocks holds the assembly and scene.report["blocks"] its figures.

#include <Eigen/Core>
#include <functional>
#include <string>

#include "core/blocks/block_validation.h"
#include "core/blocks/staggered_pattern.h"
#include "core/scene.h"

namespace voussoir {

// A polygon mesh in plan: the quad mesh Q before it is lifted onto S.
struct PlanPolygonMesh {
  Eigen::MatrixX2d points;                  // #V by 2 plan positions
  std::vector<std::vector<int>> faces;      // counter-clockwise in plan
  std::vector<bool> supported;              // #V flags
};

// Where Q comes from: a plan polygon mesh at the block size (the
// field-aligned remesher plugs in here).
using QuadMeshSource = std::function<PlanPolygonMesh(const Scene& scene, double block_size)>;

// The 2-RoSy orientation field F in plan: a (not necessarily unit) plan
// direction at a plan point; its sign does not matter.
using PlanDirectionField = std::function<Eigen::Vector2d(const Eigen::Vector2d& plan_point)>;

// The default source: the scene's own form diagram, when quad-dominant (at
// least half of its faces quads). With block_size > 0 and an all-quad mesh,
// every quad is split into k x k quads, k = max(1, round(mean plan edge
// length / block_size)), sharing the points on the edges. Throws InputError
// otherwise.
PlanPolygonMesh form_diagram_quads(const Scene& scene, double block_size);

// The source when the scene gives `quad_mesh`: that mesh, split to the block
// size like form_diagram_quads.
PlanPolygonMesh scene_quad_mesh(const Scene& scene, double block_size);

// The interim default field: at every plan point, the direction of the
// nearest open edge of the form diagram (a boundary edge whose ends are not
// both supported), so F is parallel to the open edges there (Panozzo Sec. 6).
// Without open edges nothing can slide off, and F is +x.
PlanDirectionField nearest_open_edge_field(const Scene& scene);

struct SceneBlocksOptions {
  double thickness = 0.1;  // shell thickness, scene units
  double block_size = 0;   // passed to the source (0: its natural size)
  std::string pattern = "staggered";  // or "quads"
  double density = 1;      // weight per unit volume
  QuadMeshSource quad_source;  // empty: scene_quad_mesh when the scene has one, else form_diagram_quads
  PlanDirectionField field;            // empty: nearest_open_edge_field
};

struct SceneBlocksResult {
  BlockValidation validation;
  StaggeredPatternResult staggered;  // counters (pattern "staggered" only)
  int quad_faces = 0;                // faces of Q
  int sliding_chains = 0;
  double seconds_tessellation = 0;   // pattern + extrusion (T_tess)
  double seconds = 0;                // the whole job
};

// Lifts a plan mesh onto S: z from the scene's faces (each split as a fan
// from its first corner) by barycentric interpolation. Throws InputError at a
// point outside the form diagram.
Eigen::MatrixX3d lift_onto_surface(const Scene& scene, const Eigen::MatrixX2d& plan_points, const std::string& source);

// Fills scene.blocks and scene.report["blocks"]. Throws InputError naming
// `source` for a scene without a solved surface (every z equal, no faces or
// no supports), a thickness <= 0 or a density < 0, an unknown pattern, and a
// thickness at which the blocks fail validation (saying the largest
// thickness that passes, found by bisection); the scene is then unchanged.
SceneBlocksResult blocks_scene(Scene& scene, const SceneBlocksOptions& options, const std::string& source);

}  // namespace voussoir
