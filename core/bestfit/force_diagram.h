#pragma once
// Connectivity of the reciprocal (force) diagram Gamma* (Panozzo et al. 2013
// Sec. 3, Fig. 2, Panozzo Eq. 6).
//   Gamma  = the form diagram without its supported edges (both ends supported).
//   Gamma* = one vertex per face of Gamma (in face order), then one per chain
//            of consecutive open edges (unsupported boundary edges; a chain
//            ends at supported vertices, a loop with no support is one chain),
//            and one edge per edge of Gamma.
// Orientation (Panozzo Eq. 6): edge e = (i, j) of the form diagram points from i to j.
// Its dual runs from the face on the left of i -> j (the face whose CCW walk
// passes i -> j) to the face on its right; for an open edge the missing face
// is the chain vertex. With that orientation a reciprocal pair has
//     e*_e = w_e (x_j - x_i)          (Lemma 1, w_e >= 0),
// and around every unsupported vertex i the duals of its edges, signed +1 for
// edges leaving i and -1 for edges entering it, sum to zero (Panozzo Eq. 3).

#include <Eigen/Core>
#include <vector>

#include "core/scene_fields.h"

namespace voussoir {

struct ForceDiagramTopology {
  int num_faces = 0;
  int num_chains = 0;
  int num_dual_vertices() const { return num_faces + num_chains; }
  // #E by 2 dual edges aligned with the form edges; [-1, -1] where the edge is
  // not in Gamma (supported edge).
  Eigen::MatrixX2i dual_edges;
  std::vector<bool> in_form;           // #E: edge is in Gamma (unsupported)
  std::vector<int> chain_of_edge;      // #E: chain index of an open edge, else -1
  std::vector<std::vector<int>> chain_edges;  // edges of each chain
  // Dual-graph connected component of each dual vertex, and one vertex of each
  // component (held fixed to remove the translation, Panozzo Eq. 13).
  std::vector<int> dual_component;
  std::vector<int> component_anchor;
};

// faces: CCW polygons; edges: #E by 2 (every edge of every face must be listed,
// except sides between two supports, which are not in Gamma either way);
// supported: #V flags. Throws InputError when an edge is in no face or in more
// than two, or a face edge with a free end is missing from `edges`.
ForceDiagramTopology force_diagram_topology(int num_vertices, const std::vector<std::vector<int>>& faces,
                                            const Eigen::MatrixX2i& edges, const std::vector<bool>& supported);

// Initial Gamma* (Panozzo Sec. 5.1): face barycentres, chain vertices at the mean of
// the barycentres of their faces mirrored through the open edges' midpoints,
// all rotated by +pi/2.
//   plan: #V by 2; returns #D by 2
Eigen::MatrixX2d initial_force_diagram(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                       const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges);

// Largest angle in degrees between e_e and e*_e over the edges of Gamma
// (0 = parallel and same direction, 180 = opposite). Dual edges shorter than
// 1e-8 of the longest count as parallel (zero force: no direction).
double reciprocal_max_angle_deg(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                const Eigen::MatrixX2d& dual, const Eigen::MatrixX2i& edges);

// w_e = e*_e . e_e / |e_e|^2 on Gamma's edges (the force densities of a
// reciprocal pair, Lemma 1), 0 elsewhere.
Eigen::VectorXd reciprocal_force_densities(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                           const Eigen::MatrixX2d& dual, const Eigen::MatrixX2i& edges);

// The scene's `force_diagram` field (core/scene_fields.h) of a force diagram:
// its #D by 2 positions `dual` and the dual edges of `topology`.
ForceDiagram force_diagram_field(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& dual);

}  // namespace voussoir
