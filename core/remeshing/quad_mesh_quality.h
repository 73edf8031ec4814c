#pragma once
// Quality figures of a field-aligned quad-dominant form diagram Gamma_+
// (Panozzo Sec. 4.2): alignment of the edges with the cross field, share of
// quads and of valence-4 vertices, edge lengths against h, how exactly edge
// chains follow open edges and features, and planarity.
//
// Goals for smooth fields: angle mean <= 5 degrees and 95th percentile <= 12
// degrees, quads >= 90 %, 90 % of edge lengths in [0.6 h, 1.5 h], chain
// vertices within 1e-12 of the input chains (relative to the plan diagonal),
// no crossing edges, every face of positive area.

#include "core/fields/plan_mesh.h"
#include "core/remeshing/field_aligned_quads.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace voussoir {

struct QuadMeshQualityOptions {
  double singularity_exclusion = 2.0;  // edges with a midpoint within this * h of a singular point are not measured
  double short_ratio = 0.6;            // edge lengths in [short_ratio h, long_ratio h] are "in range"
  double long_ratio = 1.5;
};

struct QuadMeshQuality {
  int measured_edges = 0;           // edges in the angle figures (not supported, not near singularities)
  double angle_mean_degrees = 0;    // angle between an edge and the nearest field direction at its midpoint
  double angle_p95_degrees = 0;
  double angle_max_degrees = 0;
  int faces = 0, quads = 0;
  double quad_share = 0;
  int interior_vertices = 0;        // not on an open or supported edge
  double valence4_share = 0;        // of interior vertices
  double length_share_in_range = 0; // of all edges
  double chain_distance = 0;        // largest distance of open-edge / feature vertices from their chains, / diagonal
  int crossing_edges = 0;           // pairs of edges that cross, touch or overlap (exact)
  double smallest_face_area = 0;
};

// Inputs:
//   quads          Gamma_+ as returned by field_aligned_quads
//   mesh, chains   the plan mesh M and its chains that made it
//   angles         #T cross-field angles on M
//   singularities  #S singular points of the field (plan positions)
//   made           cross_field_sampler_mesh(mesh) if already made, else made here
// Output: the figures above.
QuadMeshQuality quad_mesh_quality(const FieldAlignedQuads& quads, const PlanTriangleMesh& mesh,
                                  const std::vector<ConstraintChain>& chains, const Eigen::VectorXd& angles,
                                  const std::vector<Eigen::Vector2d>& singularities,
                                  const QuadMeshQualityOptions& options = {},
                                  std::optional<CrossFieldSamplerMesh> made = std::nullopt);

// The quad share over the faces of Gamma rather than the cells of Gamma_+:
// Panozzo Sec. 4.2 removes the supported edges at the end ("they should not
// belong to Gamma", Sec. 3), so a cell with a supported edge (both ends
// supported, as core/bestfit/force_diagram.h) opens onto the outside or the
// support and is no longer a face. Both figures are reported (issue 12 item 7
// says "share of quad faces" without saying which).
struct GammaFaceQuads {
  int faces = 0, quads = 0;  // cells with no supported edge, and those with 4 vertices
  double quad_share = 0;
};

// Inputs:
//   faces      #F cells of Gamma_+ (vertex indices)
//   supported  indices of the supported vertices
// Output: the counts above.
GammaFaceQuads gamma_face_quads(const std::vector<std::vector<int>>& faces, const std::vector<int>& supported);

}  // namespace voussoir
