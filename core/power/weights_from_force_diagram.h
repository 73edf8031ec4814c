#pragma once
// Power weights whose power diagram is a given force diagram on a polygonal
// form diagram (Liu et al. 2013 Sec. 3.3 Remark 1 and Sec. 4.1, Liu Eq. 9),
// for force diagrams that are not a Hodge-star solve's input: best-fit's
// least-squares reciprocal (Panozzo et al. 2013 Sec. 5.1, Panozzo Eq. 11-13)
// on Gamma with quads, holes, open edges and supports inside the plan.
//
// A reciprocal diagram rotated by -90 degrees gives every face f a point c_f,
// the gradient of the stress potential's plane over f (Liu Sec. 4.1). Across
// a dual edge the two planes meet on the primal edge, so Phi is integrated
// along the edges: for every edge (i, j) of Gamma and each of its two dual
// vertices d (a face, or an open-edge chain vertex),
//     Phi_j - Phi_i = c_d . (p_j - p_i),
// solved for Phi (exact for a reciprocal diagram); Liu Eq. 9 then gives
// w_i = |p_i|^2 - 2 Phi_i. Supported edges have no dual and no equation:
// best-fit leaves their duals free, the supports take the rest. So at the ends
// of a supported edge (the outer supported boundary, a support curve inside
// the plan) the faces do not constrain each other: each face has its own Phi
// there and the vertex's weight is the median of them.
//
// Where supports inside the plan carry a moment, Phi does not close around
// them (Liu Sec. 3.3 "Limitation": no regular triangulation exists), so no
// weights reproduce every face. Phi is then fitted in the L1 sense, which puts
// the jump on the fewest equations, a seam, and leaves the rest of the
// diagram exact. Faces whose plane their corners' weights miss by more than
// 100 times the diagram's own non-parallelism are reported as split (the
// seam, and faces at a support whose other faces set its weight), with their
// distance apart. Faces with no dual edge (every side supported) are
// unconstrained: corners in no equation take Phi from a neighbouring face.
//
// Inputs
//   V      #V by 2 plan positions
//   faces  #F polygons, counter-clockwise in plan
//   edges  #E by 2 form-diagram edges
//   force_vertices  #D by 2 force-diagram positions: the faces' duals in face
//                   order (#D >= #F), then open-edge chain vertices
//   force_edges     #E by 2 rows of force_vertices: edge e's dual, [-1, -1]
//                   where e has none (a supported edge)
// Output: #V weights, #F power-diagram vertices and the disagreement of that
// power diagram with the force diagram.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace voussoir {

struct WeightsFromForceDiagramOptions {
  int fixed_vertex = 0;     // its weight is fixed (shift invariance)
  double fixed_weight = 0;
  // Dual edges shorter than this fraction of the diagram's size carry no
  // force and have no direction: left out of the angle.
  double zero_force_fraction = 1e-8;
};

struct WeightsFromForceDiagramResult {
  Eigen::VectorXd weights;          // #V
  Eigen::MatrixX2d power_vertices;  // #F weighted circumcentres (core/power/hodge_star.h); NaN where none
  std::vector<bool> face_split;     // #F: its corners' weights miss its plane (a seam, a support)
  std::vector<bool> face_constrained;  // #F: has a dual edge
  int num_equations = 0;
  int num_unknowns = 0;             // one Phi per vertex (per face at a supported edge's ends)
  int iterations = 0;               // of the L1 fit (1: the least-squares solve was exact)
  bool l1_converged = true;         // false: the L1 fit stopped at its 100-step cap (the seam may be wider)
  int loose_vertices = 0;           // vertices at a supported edge
  int num_components = 0;           // of the dual graph (each fixed once)
  int split_vertices = 0;           // vertices whose weight misses a face's plane
  int split_faces = 0;
  int unconstrained_faces = 0;
  int zero_force_edges = 0;
  double diagram_size = 0;          // bounding-box diagonal of the force diagram's used vertices
  // Over constrained, unsplit faces: max |R90(power vertex) - force vertex| / diagram_size.
  double max_vertex_distance = 0;
  int worst_face = -1;
  // Over dual edges between two such faces with force: the largest angle in
  // degrees between the rotated power-diagram edge and the force-diagram edge.
  double max_angle_degrees = 0;
  int worst_edge = -1;
  double max_split_distance = 0;    // the same distance over the split faces
  double seconds = 0;
};

// Throws InputError (element named, source "weights_from_force_diagram") when
// sizes disagree, an index is out of range or a force edge is half set.
WeightsFromForceDiagramResult weights_from_force_diagram(const Eigen::MatrixX2d& V,
                                                         const std::vector<std::vector<int>>& faces,
                                                         const Eigen::MatrixX2i& edges,
                                                         const Eigen::MatrixX2d& force_vertices,
                                                         const Eigen::MatrixX2i& force_edges,
                                                         const WeightsFromForceDiagramOptions& options = {});

}  // namespace voussoir
