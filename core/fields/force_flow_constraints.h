#pragma once
// Panozzo et al. 2013 Sec. 4.1 heuristics turned into directional
// constraints of the cross field (Panozzo Sec. 4.2, the list after Eq. 10):
//   1. open edges: every triangle with an open boundary edge is hard-
//      constrained to the direction of that edge;
//   2. anticlastic parts (K < 0): soft constraint along the minimal curvature
//      direction (core/fields/curvature_directions.h), weight omega; with
//      anticlastic_ratio R > 0 only where k_max > R |k_min|. Panozzo Fig. 5:
//      the constraint is there so that some direction of the pattern arches;
//      a cross turned by d from the principal directions has an arching
//      family of curvature k_min cos^2 d + k_max sin^2 d, at worst
//      (d = 45 degrees) (1 - R) / 2 of the best, so weakly anticlastic parts
//      (the Stairs' twisted ends: R <= 0.34 and 0.50) arch on any orientation and can
//      be left free for the flow to reach the supports (docs/fields.md);
//      with anticlastic_part_ratio P > 0 a connected anticlastic part is
//      constrained whole or not at all: only where R > P somewhere in it
//      (core/fields/anticlastic_parts.h);
//   3. sharp features: the triangles on either side of a feature chain are
//      hard-constrained to the feature's direction (along a detected chain
//      its tangent over five edges, which smooths the zig-zag of a crease M's
//      edges only approximate). Feature chains are the given ones
//      (ConstraintKind::Feature) and the edges of M whose dihedral angle on
//      the target lifted onto M exceeds 10 degrees and stays a crease at twice
//      the scale (sharp_feature_chains): a smooth but strongly curved part
//      bends M's triangles past 10 degrees too, at a coarse enough M;
//   4. supported boundary edges (not in Panozzo Sec. 4.1, docs/fields.md):
//      soft constraint along the edge, weight supported_edge_weight, so that
//      the field meets supports square (a cross along the boundary is also
//      normal to it) and the remesher's cells are not clipped obliquely.
// Heuristics None: nothing; OpenEdges: 1 only; All: 1, 2 and 3, and 4 when
// its weight is positive (off by default: it fits worse on five examples).
// A triangle with two hard directions keeps their N-RoSy mean when they agree
// up to a multiple of 2 pi / N; a corner triangle with two open edges that do
// not agree is left free (the field has a singularity at such a corner); any
// other disagreement (two features crossing at a non-right angle, a feature
// meeting an open edge obliquely) is an InputError naming the triangle.

#include <functional>
#include <string>
#include <vector>

#include "core/bestfit/height_target.h"
#include "core/fields/curvature_directions.h"
#include "core/fields/mesh_edges.h"
#include "core/fields/nrosy_field.h"
#include "core/fields/plan_mesh.h"

namespace voussoir {

enum class FieldHeuristics {
  None,       // no constraint: Panozzo Fig. 6 left
  OpenEdges,  // heuristic 1 only: Fig. 6 middle
  All,        // heuristics 1-3: Panozzo Fig. 6 right
};

// "none", "open-edges" or "all"; anything else is an InputError naming
// `element` of `source`.
FieldHeuristics parse_field_heuristics(const std::string& text, const std::string& source,
                                       const std::string& element = "heuristics");
const char* to_string(FieldHeuristics heuristics);

struct ForceFlowOptions {
  FieldHeuristics heuristics = FieldHeuristics::All;
  int symmetry = 4;                     // N of the field the constraints are for
  double omega = 0.05;                  // soft weight of anticlastic triangles (Panozzo Sec. 4.2)
  double supported_edge_weight = 0;     // soft weight of triangles on supported boundary edges (heuristic 4; 0: off)
  double feature_angle_degrees = 10;    // dihedral angle above which an edge of M is a sharp feature
  double feature_scale_growth = 1.5;    // ... if its angle grows less than this when its triangles double (0: any)
  bool detect_features = true;          // with All: look for features on the lifted target
  // Two hard directions in one triangle agree when they differ by a multiple
  // of 2 pi / N up to this.
  double agreement_degrees = 5;
  // Triangles are anticlastic when K < -anticlastic_threshold * (largest |k|)^2,
  // so round-off on flat or cylindrical parts is not taken for K < 0.
  double anticlastic_threshold = 1e-4;
  // ... and k_max > anticlastic_ratio |k_min| (heuristic 2 above; 0, the
  // default: every anticlastic triangle, as Panozzo Sec. 4.2 lists them). At
  // 1/3 a cross at any orientation keeps an arching family with a third of
  // the best curvature; it fits both Stairs below the paper's d_H but puts
  // Bumps above it at two of five h a hair apart (it frees the weak rims of
  // strongly anticlastic parts; docs/form-diagrams.md, The Stairs).
  double anticlastic_ratio = 0;
  // ... and only in the anticlastic parts (connected across M's edges) with
  // k_max > anticlastic_part_ratio |k_min| in some triangle; a part below it
  // everywhere is left free whole (0: every part). Per part, not per
  // triangle, so no hole opens in a part's constraints where R passes
  // through small values (docs/form-diagrams.md, The Stairs: anticlastic parts).
  // With anticlastic_ratio R > 0 as well, P picks the parts and R then frees
  // the triangles of kept parts where k_max <= R |k_min|, so holes can open
  // again. 0 here, the paper's; Gamma_+'s default is
  // kFormDiagramAnticlasticPartRatio (core/remeshing/scene_form_diagram.h).
  double anticlastic_part_ratio = 0;
  // Parts of fewer triangles than this share of M's are not judged (kept),
  // from 0 to 1 (1: none is judged): on the examples (0.1 %: about 20 triangles at 10,000
  // samples) those observed were specks of 1-2 triangles with R < 0.07 at
  // K ~ threshold, against 268 or more for the smallest real part.
  double anticlastic_part_min_share = 1e-3;
  CurvatureOptions curvature;
  std::string source = "field constraints";  // named in InputErrors
};

struct ForceFlowConstraints {
  FieldConstraints constraints;
  std::vector<ConstraintChain> detected_features;  // chains found by the dihedral angle
  CurvatureDirections curvature;                   // filled with All
  int open_edge_triangles = 0;  // hard from heuristic 1
  int feature_triangles = 0;    // hard from heuristic 3
  int anticlastic_triangles = 0;  // soft from heuristic 2
  int anticlastic_parts = 0;             // connected parts with K below the threshold
  int anticlastic_parts_left_free = 0;   // ... of them with R <= anticlastic_part_ratio everywhere
  int supported_edge_triangles = 0;  // soft from heuristic 4
  int corners_left_free = 0;    // triangles with two disagreeing open edges
  double seconds = 0;
};

// Inputs:
//   mesh    M (#V by 2, #T by 3 CCW)
//   edges   mesh_edges(M)
//   chains  M's constraint chains (core/fields/plan_mesh_of_domain.h): open
//           edges, features and supported boundary edges are used
//   target  H(x, y), for curvatures and feature detection (All only)
// Output: hard and soft constraints for solve_nrosy_field, with counts.
// Throws InputError (naming the triangle and its position) for hard
// constraints that contradict each other.
// `beside_curvature`, if given, runs on a second thread while heuristic 2's
// curvature is computed, with the hard constraints (final by then); it must
// not throw.
ForceFlowConstraints force_flow_constraints(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                                            const std::vector<ConstraintChain>& chains, const HeightTarget& target,
                                            const ForceFlowOptions& options = {},
                                            const std::function<void(const FieldConstraints&)>& beside_curvature = {});

// Edges of M whose dihedral angle, with M's vertices lifted to (x, y, H(x, y)),
// exceeds angle_degrees, joined into chains (kind Feature, boundary false).
// With scale_growth > 0 an edge counts only if the angle of its two triangles
// scaled 2x about the edge's midpoint is below scale_growth times its own: a
// crease keeps its angle at every scale, a smooth bend's angle is about the
// normal curvature times the triangles' span, so it doubles.
std::vector<ConstraintChain> sharp_feature_chains(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                                                  const HeightTarget& target, double angle_degrees,
                                                  double scale_growth = 1.5);

}  // namespace voussoir
