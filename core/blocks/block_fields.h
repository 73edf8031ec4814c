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

// Q in plan at edge length block_size (0: about 500 vertices), vertices on
// supported boundary stretches and the one nearest each pillar flagged
// supported. Throws NumericalFailure when the remeshing fails its own check.
PlanPolygonMesh field_aligned_block_quads(const BlockFields& fields, double block_size, const std::string& source);

// F at a plan point: the line field's direction in the triangle of M there
// (+x outside M).
PlanDirectionField block_orientation_field(const BlockFields& fields);

}  // namespace voussoir
