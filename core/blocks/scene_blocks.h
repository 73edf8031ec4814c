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

// Where Q comes from when the caller gives no quad_source and the file no
// `quad_mesh`: S remeshed along its cross field at the block size (Panozzo
// Sec. 6, core/blocks/block_fields.h), or the form diagram's own quads.
enum class BlockQuadSource { Remesh, FormDiagram };

// The block pattern on Q: staggered (Panozzo Fig. 10 right, edges across the
// orientation field removed) or its plain quads (Fig. 10 left).
enum class BlockPatternKind { Staggered, Quads };
// "staggered" or "quads"; throws InputError naming source and element otherwise.
BlockPatternKind parse_block_pattern(const std::string& text, const std::string& source,
                                     const std::string& element = "--pattern");
const char* to_string(BlockPatternKind pattern);

struct SceneBlocksOptions {
  double thickness = 0.1;  // shell thickness, scene units
  double block_size = 0;   // passed to the source (0: its natural size)
  BlockPatternKind pattern = BlockPatternKind::Staggered;
  double density = 1;      // weight per unit volume
  BlockQuadSource quads = BlockQuadSource::Remesh;
  QuadMeshSource quad_source;          // overrides `quads` and the file's quad_mesh
  PlanDirectionField field;            // empty: the 2-RoSy field of block_fields.h
  int field_samples = 2500;            // samples of the plan mesh M the fields live on (block_fields.h)
};

struct SceneBlocksResult {
  BlockValidation validation;
  StaggeredPatternResult staggered;  // counters (pattern "staggered" only)
  int quad_faces = 0;                // faces of Q
  double plan_area = 0;              // Q's plan area A
  double quad_mean_edge = 0;         // mean plan edge length of Q
  double quad_spacing = 0;           // remesh: the streamline spacing h Q was made at (0 otherwise)
  int quad_passes = 0;               // remesh: remeshings made to reach the block size
  int sliding_chains = 0;
  double seconds_fields = 0;         // M and the fields on S (block_fields.h), when used
  double seconds_quads = 0;          // Q itself (the remeshing, or splitting the given quads)
  double seconds_pattern = 0;        // pattern + extrusion
  double seconds_tessellation = 0;   // all of Panozzo Sec. 6: fields + Q + pattern + extrusion (Table 1's T_tess)
  double seconds = 0;                // the whole job
};

// Lifts a plan mesh onto S: z from the scene's faces (each split as a fan
// from its first corner) by barycentric interpolation. Throws InputError at a
// point outside the form diagram.
Eigen::MatrixX3d lift_onto_surface(const Scene& scene, const Eigen::MatrixX2d& plan_points, const std::string& source);

// Fills scene.blocks and scene.report["blocks"]. Throws InputError naming
// `source` for a scene without a solved surface (every z equal, no faces or
// no supports), a thickness <= 0 or a density < 0, and a
// thickness at which the blocks fail validation (saying the largest
// thickness that passes, found by bisection); the scene is then unchanged.
SceneBlocksResult blocks_scene(Scene& scene, const SceneBlocksOptions& options, const std::string& source);

}  // namespace voussoir
