#pragma once
// The constraint chains of the plan mesh M as polylines for the remesher
// (Panozzo Sec. 4.1-4.2: open edges and features are hard constraints that
// edge chains of Gamma_+ must follow; supported edges bound the domain).
// Checks that the chains are made of mesh edges, that open and supported
// chains lie on the boundary and cover it, and finds the side of the domain
// along each boundary chain.

#include "core/fields/plan_mesh.h"
#include "core/remeshing/polyline_arrangement.h"

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct ChainPolylines {
  std::vector<ArrangedPolyline> polylines;  // one per chain, closed chains repeat their first point
  std::vector<Eigen::Vector2d> corners;     // chain ends and turns sharper than 30 degrees
  int boundary_loops = 0;                   // boundary loops of M (1 + holes)
  double area = 0, perimeter = 0;           // of the domain
};

// Inputs: mesh M (CCW triangles) and its chains.
// Output: the polylines, corners and domain figures.
// Throws InputError naming the chain (chains[i]) or the boundary edge at fault.
ChainPolylines chain_polylines(const PlanTriangleMesh& mesh, const std::vector<ConstraintChain>& chains);

}  // namespace voussoir
