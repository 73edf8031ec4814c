#pragma once
// The quad mesh Q and the pattern orientation F of Panozzo et al. 2013
// Sec. 6 on a solved surface S: "the best-fit surface S ... is uniformly
// triangulated and then remeshed into a quad mesh Q, employing the same
// heuristics used to generate the force diagram in Section 4", and F "a
// smooth 2-RoSy field ... constrained to be parallel to open edges".
// Both are computed on one dense plan mesh M of S's plan, with S itself as
// the height field: the cross field of core/fields/form_diagram_field.h
// (Panozzo Eq. 8-10, N = 4; open edges and anticlastic parts) remeshed by
// core/remeshing/field_aligned_quads.h at the block size, and a line field
// (N = 2, open edges only) on the same M. Sharp features are not detected
// on S: it is piecewise linear, so at the 10 degree threshold of Panozzo
// Sec. 4.2 every edge of a coarse S would read as a crease.

#include <memory>
#include <string>

#include "core/blocks/scene_blocks.h"
#include "core/fields/form_diagram_field.h"
#include "core/remeshing/cross_field_sampler.h"
#include "core/scene.h"

namespace voussoir {

struct BlockFields {
  std::shared_ptr<const FormDiagramField> cross;     // M, its chains, the cross field guiding Q
  std::shared_ptr<const DirectionField> line;        // the 2-RoSy orientation F on M
  std::shared_ptr<const CrossFieldSampler> locator;  // point location in M
  std::vector<Eigen::Vector2d> pillars;              // supported vertices of S inside its plan
  double seconds = 0;
};

// Inputs: a solved scene (vertices with z, CCW faces, supports); at least
// `samples` vertices in M. Throws InputError naming `source` for a scene
// without faces, and what compute_form_diagram_field throws.
BlockFields block_fields(const Scene& scene, const std::string& source, int samples = 2500);

// Q in plan and how its size was reached.
struct BlockQuads {
  PlanPolygonMesh mesh;
  double spacing = 0;     // the remesher's streamline spacing h of the pass kept
  int passes = 1;         // remeshings made (block_size > 0: at most 4)
};

// Q in plan at block size H = block_size: faces near A / H^2, A the plan
// area, as a square grid of edge H has (0: the remesher's about 500
// vertices). The streamline spacing h is not the edge length Q gets: lines
// stop test_ratio h from a converging neighbour, and supported boundaries
// crossed obliquely clip cells, so Q at h = H has 1.12-1.49x those faces
// (docs/cli.md). So Q is remeshed with match_face_count
// (core/remeshing/field_aligned_quads.h): from h = H, secant steps until F
// is within 5 % of F* = A / H^2, at most 4 passes. Vertices on supported boundary stretches and
// the one nearest each pillar are flagged supported. Throws
// NumericalFailure when the remeshing fails its own check.
BlockQuads field_aligned_block_quads(const BlockFields& fields, double block_size, const std::string& source);

// F at a plan point: the line field's direction in the triangle of M there
// (+x outside M).
PlanDirectionField block_orientation_field(const BlockFields& fields);

}  // namespace voussoir
