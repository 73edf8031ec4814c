#pragma once
// The force-flow direction field of a form diagram (Panozzo et al. 2013
// Sec. 4.1-4.2, Panozzo Eq. 8-10), in one call: mesh the plan domain densely
// (core/fields/plan_mesh_of_domain.h), turn the heuristics into constraints
// (core/fields/force_flow_constraints.h) and solve the N-RoSy field
// (core/fields/nrosy_field.h). The field-aligned remesher takes the result's
// mesh, chains and per-triangle angles (with the period jumps) directly;
// direction_field_samples() writes it as the scene's `field`.

#include <functional>
#include <vector>

#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/height_target.h"
#include "core/fields/force_flow_constraints.h"
#include "core/fields/mesh_edges.h"
#include "core/fields/nrosy_field.h"
#include "core/fields/plan_mesh_of_domain.h"
#include "core/scene_fields.h"

namespace voussoir {

struct FormDiagramFieldOptions {
  PlanMeshOptions mesh;         // min_samples (10,000), angle bound, corners
  ForceFlowOptions heuristics;  // none | open-edges | all, omega, feature angle (its symmetry follows `field`)
  NRosyOptions field;           // N (4), alpha (0.5)
};

struct FormDiagramField {
  PlanTriangleMesh mesh;                         // M
  std::vector<ConstraintChain> chains;           // boundary stretches, given features, supported curves
  std::vector<ConstraintChain> detected_features;  // features found on the target (heuristic 3)
  std::vector<std::vector<int>> boundary_loops;  // outer first
  std::vector<int> supported;                    // supported vertices of M
  MeshEdges edges;                               // M's edges (dual graph of the field)
  FieldConstraints constraints;                  // what the field was asked to follow
  DirectionField field;                          // angles per triangle, jumps, energy, singularities
  struct Report {
    int vertices = 0, triangles = 0, chains = 0;
    int hard = 0, soft = 0, open_edge_triangles = 0, feature_triangles = 0, corners_left_free = 0;
    int supported_edge_triangles = 0;  // soft, along supported boundary edges
    int anticlastic_parts = 0, anticlastic_parts_left_free = 0;  // heuristic 2's parts (core/fields/anticlastic_parts.h)
    int singularities = 0;
    int index_sum_numerator = 0;  // sum of the singularities' index numerators
    double energy = 0;
    double mesh_seconds = 0, constraint_seconds = 0, field_seconds = 0, seconds = 0;
    double edges_seconds = 0;      // of constraint_seconds: M's edges
    double curvature_seconds = 0;  // of constraint_seconds: heuristic 2's curvature (target heights, jet fits)
    int mesh_passes = 0;           // meshings of the plan until min_samples was reached
  } report;
};

// Inputs:
//   domain       plan domain Omega (outer loop, holes)
//   target       H(x, y)
//   constraints  supports (which boundary is open), feature polylines, supported curves
//   options      mesh, heuristics, field options
// Output: M, its chains and the field on it. Throws what the three steps throw.
//   beside_solve  if given, run on a second thread while the field is solved
//                 (one core is idle then): it gets the result with M, its
//                 chains and the detected features, not yet the field, and
//                 must only read it. Its exceptions are thrown after the solve's.
FormDiagramField compute_form_diagram_field(const PlanDomain& domain, const HeightTarget& target,
                                            const PlanMeshConstraints& constraints = {},
                                            const FormDiagramFieldOptions& options = {},
                                            const std::function<void(const FormDiagramField&)>& beside_solve = {});

// The scene's `field` (core/scene_fields.h): one sample per triangle at its
// barycentre with its angle, and the singularities.
DirectionFieldSamples direction_field_samples(const PlanTriangleMesh& mesh, const DirectionField& field);

}  // namespace voussoir
