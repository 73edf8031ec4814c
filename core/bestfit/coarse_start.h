#pragma once
// A coarse-to-fine start for the active-set descent (issue 17 item 6; not in
// Panozzo et al. 2013, whose descent starts from the least-squares reciprocal
// diagrams of Sec. 5.1, Panozzo Eq. 11-13). On a triangulated Gamma a force
// diagram in the parallel subspace is the rotated gradient of a piecewise
// linear Airy stress function (Liu et al. 2013 Sec. 3.2: a reciprocal diagram
// is the dual of a regular triangulation, its vertices the gradients of the
// lifting), one value per face, and w_e = e*_e . e_e / |e_e|^2 does not depend
// on the mesh size. So the coarse fit's Gamma*, read as a field over the plan,
// says what the fine Gamma* should be: it is interpolated at the fine dual
// vertices and put into the fine parallel subspace (one projection, Pi of
// parallel_projector.h), which keeps every fine pair exactly parallel.
//
// Interpolation: each dual vertex sits at a plan point (a face at its
// barycentre; an open-edge chain at the mean midpoint of its edges). The
// coarse field is taken at each coarse vertex from the affine least-squares
// fit of the dual vertices within two rings (so an affine field is read
// exactly, at the boundary too), and read linearly (barycentric) inside the coarse triangle (a
// polygon fanned from its first corner) holding the fine point; a point in
// no coarse triangle (the fine boundary samples of a curved domain) takes
// the value of the nearest coarse vertex. A piecewise constant read (the
// coarse face holding the point) would give w = 0 to every fine edge inside
// a coarse face.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/bestfit/force_diagram.h"

namespace voussoir {

struct DiagramOnPlan {
  const Eigen::MatrixX2d& plan;                 // #V by 2
  const std::vector<std::vector<int>>& faces;   // CCW
  const Eigen::MatrixX2i& edges;                // #E by 2
  const ForceDiagramTopology& topology;
};

// Plan point of each dual vertex (#D by 2): face barycentres, then chains.
Eigen::MatrixX2d dual_vertex_sites(const DiagramOnPlan& diagram);

// The coarse Gamma* (#D_coarse by 2) read at the fine dual vertices'
// sites (#D_fine by 2), before the projection.
Eigen::MatrixX2d interpolate_coarse_force_diagram(const DiagramOnPlan& coarse, const Eigen::MatrixX2d& coarse_dual,
                                                  const DiagramOnPlan& fine);

// The interpolated field projected into the fine parallel subspace: a
// Gamma* reciprocal to the fine Gamma. The projection of a smooth field may
// put edges in tension (an anisotropic stress the lattice's three directions
// cannot carry, the boundary where the vertex averages are one-sided); each
// of up to zero_force_rounds rounds holds the edges in tension at zero force
// (a row w_e = 0 of the projector) and projects the read again, the nearest
// field with those edges at zero. held_edges (optional): edges so held.
Eigen::MatrixX2d force_diagram_from_coarse(const DiagramOnPlan& coarse, const Eigen::MatrixX2d& coarse_dual,
                                           const DiagramOnPlan& fine, int zero_force_rounds = 0,
                                           int* held_edges = nullptr);

// The active-set descent needs a start in compression (an edge below zero
// force would be held there, in tension). The coarse fit's optimum has many
// edges at zero force, and its read leaves fine edges near them slightly in
// tension; adding c x a compressive reciprocal diagram of the same Gamma (the
// least-squares diagrams: w > 0 on the lattices) raises them. c is the least
// that puts every edge of Gamma at w >= 0, times 1.01, and at least 1 % of
// the read's size over the compressive one's (no edge starts at zero). Both diagrams are in the parallel subspace, so the sum is too;
// the scale fit after it removes the overall size.
struct CoarseBlend {
  bool success = false;
  Eigen::MatrixX2d dual;  // #D by 2: read + share x compressive
  int tension_edges = 0;  // edges of Gamma the read left below zero force
  double share = 0;       // c
  std::string message;    // why not (an edge in tension in both)
};
CoarseBlend compressive_blend(const DiagramOnPlan& fine, const Eigen::MatrixX2d& read,
                              const Eigen::MatrixX2d& compressive);

}  // namespace voussoir
