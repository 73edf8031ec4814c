#pragma once
// Power weights that reproduce a given reciprocal diagram (Liu et al. 2013,
// Sec. 3.3 and Sec. 3.4 "Computing power weights from a reciprocal
// diagram"; Liu Eq. 5).
//
// On the extended primal diagram (a triangulation of a convex, hole-free
// plan domain; edges added to fill holes and concave parts carry r_e = 0),
// the Hodge star of Liu Eq. 5 is affine in the weights, star(w) = star0 + J w,
// and the weights of a reciprocal diagram solve star_e(w) = r_e on every
// interior edge. These N_e - N_b equations are dependent: around every
// interior vertex the power cell closes (the closure condition), so two
// equations per interior vertex follow from the others. The closure rule
// with edge tagging removes two non-parallel, not-yet-removed edges per
// interior vertex, leaving N_e - N_b - 2 N_i = N_f - N_i - 1 equations. One
// weight is fixed (shift invariance) and the 2D position of one weighted
// circumcentre is imposed (the translation of the diagram, the paper's
// conjectured two-dimensional kernel), which makes the system square:
// (N_f - N_i + 1) by (N_v - 1). It is solved by sparse QR; the residual of
// every interior edge, removed ones included, tells whether the input was a
// reciprocal diagram at all.
//
// Inputs
//   V  #V by 2 plan positions
//   F  #F by 3 CCW triangles (the extended primal diagram)
//   force_densities  #E values r_e aligned with triangle_edge_topology(F).edges
//                    (boundary edges are ignored: their duals are rays)
// Output: #V weights (power distance |x - p_i|^2 - w_i) and a report.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <limits>
#include <string>
#include <vector>

#include "core/power/hodge_star.h"

namespace voussoir {

struct WeightsFromReciprocalOptions {
  int fixed_vertex = 0;       // its weight is fixed (shift invariance)
  double fixed_weight = 0;
  int fixed_triangle = 0;     // its weighted circumcentre is pinned
  // Where that circumcentre goes, in the power diagram (the reciprocal
  // diagram rotated by -90 degrees). NaN: at the triangle's ordinary
  // circumcentre (any position gives the same diagram, translated).
  Eigen::Vector2d fixed_circumcenter{std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::quiet_NaN()};
  // max |star_e(w) - r_e| / max |r_e| over interior edges below which the
  // input counts as a reciprocal diagram.
  double consistency_tolerance = 1e-8;
};

struct WeightsFromReciprocalResult {
  bool success = false;          // the square system was solved (full rank)
  bool consistent = false;       // and every interior edge, removed ones too, is reproduced
  std::string message;
  Eigen::VectorXd weights;                // #V
  std::vector<int> selected_edges;        // the N_f - N_i - 1 edges whose equations were kept
  std::vector<int> removed_edges;         // 2 N_i edges removed by the closure rule
  std::vector<int> removed_by;            // the interior vertex that removed each of them
  int num_equations = 0;                  // rows of the square system (selected + 2 circumcentre rows)
  int num_unknowns = 0;                   // N_v - 1
  int rank = 0;                           // numerical rank found by the QR
  // When the closure rule's selection is dependent (rank < N_v - 1), every
  // interior edge's equation is kept and solved in the least-squares sense
  // (exact for a reciprocal input); selected_rank is the rank of the
  // closure-rule square system (with the 2 circumcentre rows) then.
  bool used_all_interior_edges = false;
  int selected_rank = -1;
  double solve_residual = 0;              // max |row residual| of the square system
  double max_edge_residual = 0;           // max_e |star_e(w) - r_e| / max |r_e|, interior edges
  int worst_edge = -1;                    // where that maximum is
  double max_closure_residual = 0;        // max_i |sum_j r_ij (p_j - p_i)| / (max r |e|), interior i
  double seconds = 0;
};

// The closure rule with edge tagging (Liu Sec. 3.4, step 1): for every interior
// vertex, two non-parallel incident interior edges that no other vertex has
// removed. Visits vertices in index order and repairs a vertex left without
// two free edges by an augmenting path (a neighbour gives up an edge and
// takes another). Returns false if some vertex could not be served.
//   removed_edges / removed_by: 2 N_i entries on success
bool closure_rule_removed_edges(const Eigen::MatrixX2d& V, const TriangleEdgeTopology& topology,
                                std::vector<int>& removed_edges, std::vector<int>& removed_by);

// The selected rows of star(w) = r, with the fixed weight's column dropped:
// (N_f - N_i - 1) by (N_v - 1) (the matrix whose kernel the paper
// conjectures to be two-dimensional). column_vertex maps columns to vertices.
Eigen::SparseMatrix<double> selected_hodge_star_system(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                       const TriangleEdgeTopology& topology,
                                                       const std::vector<int>& selected_edges, int fixed_vertex,
                                                       std::vector<int>* column_vertex = nullptr);

// Throws InputError if F is not a consistently oriented triangulation of a
// convex disk, or sizes disagree.
WeightsFromReciprocalResult weights_from_reciprocal(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                    const Eigen::VectorXd& force_densities,
                                                    const WeightsFromReciprocalOptions& options = {});

}  // namespace voussoir
