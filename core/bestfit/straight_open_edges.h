#pragma once
// Open-edge chains that cannot stand as the target gives them (Panozzo et al.
// 2013 Sec. 3: an open edge carries its own thrust; issue 5 item 8).
//
// At an unsupported vertex i inside a chain of open edges, with chain
// neighbours a and b, Panozzo Eq. 1 reads sum_j q_ij (v_i - v_j) = (0, 0, F_i), F_i > 0,
// q >= 0. When a, i, b are collinear in plan and every other neighbour of i
// lies strictly on one side of that line (the inside of the domain), the
// horizontal balance across the line forces q = 0 on all of i's other edges;
// along the line it gives q_ia |x_i - x_a| = q_ib |x_i - x_b| = t (the thrust,
// constant along the chain), and the vertical balance becomes
//     t (|ia| + |ib|) / (|ia| |ib|) * d_i = F_i,   d_i = z_i - chord_ab(x_i),
// so the chain must rise strictly above the chord of its neighbours (curve
// like an arch). A vertex with d_i <= 0 (straight in 3D, or sagging) cannot
// stand for any finite force density: such a target has no self-supporting
// surface through it, only ever closer ones with ever larger thrust.
//
// Inputs: plan #V by 2 (Gamma_+), heights #V (the target's heights there),
// edges #E by 2, supported #V flags, topology from force_diagram_topology.
// Output: one entry per chain with at least one such vertex.

#include <Eigen/Core>
#include <vector>

#include "core/bestfit/force_diagram.h"

namespace voussoir {

struct StraightOpenEdge {
  int chain = -1;
  std::vector<int> vertices;   // the offending vertices, in chain order
  int first = -1, last = -1;   // their ends along the chain
  double largest_sag = 0;      // max over them of chord - z (>= 0; 0 = straight)
};

// relative_tolerance: plan collinearity |cross| <= tol |ab|^2 and the chord test
// d_i <= tol * |ab| (round-off of a straight, level or linear target).
std::vector<StraightOpenEdge> straight_loaded_open_edges(const ForceDiagramTopology& topology,
                                                         const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights,
                                                         const Eigen::MatrixX2i& edges,
                                                         const std::vector<bool>& supported,
                                                         double relative_tolerance = 1e-9);

}  // namespace voussoir
