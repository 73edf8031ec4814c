#pragma once
// The QP of weights_from_mesh (Liu et al. 2013 Sec. 3.4, Eq. 15; see
// weights_from_mesh.h) written out as affine rows over scaled parameters,
// ready for its augmented-Lagrangian solver (augmented_lagrangian_fit.h, the
// only Ceres translation unit of the fit):
//   equilibrium rows   sum_j star_ij(W) (z_i - z_j) - F_i at every fitted vertex i,
//                      star = star0 + J W (Liu Eq. 5, affine in W)
//   inequality rows    (star_e - margin) / star_scale >= 0 on the constrained edges
//   equality rows      the lifted point of every boundary-segment vertex on its
//                      segment plane z = a_k x + b_k y + h_k (Liu Sec. 3.4)
// Parameters (#V + 3 #segments): u = W / weight_unit, then the offsets of
// (a_k, b_k) / point_unit and h_k / weight_unit from the initial tuples.
//   plan #V by 2, z #V heights, F #F by 3 CCW triangles, loads #V (positive
//   downward), constrained #E flags (triangle_edge_topology(F).edges order).

#include <Eigen/Core>
#include <vector>

#include "core/power/boundary_conditions.h"
#include "core/power/hodge_star.h"

namespace voussoir {

// constant + sum_k coefficients[k] x parameter[vertices[k]].
struct AffineRow {
  double constant = 0;
  std::vector<int> vertices;
  std::vector<double> coefficients;
};

// Which vertices the fit sees. Every unsupported vertex in a triangle is fitted
// (interior, or on an unsupported, concave boundary segment); vertices in no
// triangle (hidden ones) are left out.
struct FitVertices {
  std::vector<int> unsupported, excluded;
  std::vector<bool> in_triangle;  // #V
};

// Throws InputError when the fixed vertex is in no triangle or no vertex is left to fit.
FitVertices classify_fit_vertices(const Eigen::MatrixX3i& F, const std::vector<bool>& supported, int fixed_vertex);

// Gauge: the fixed vertex, the vertex farthest from it and the one farthest
// from the line through both (so the three are not collinear).
// Throws InputError when the plan is collinear.
std::vector<int> gauge_vertices(const Eigen::MatrixX2d& plan, const std::vector<bool>& in_triangle, int v0);

// The rows above with their units: u = w / weight_unit; (a_k, b_k) /
// point_unit and h_k / weight_unit as offsets from the initial tuples.
struct ScaledFit {
  int num_parameters = 0;
  // One row per unsupported vertex: sum_j star_ij (z_i - z_j) - F_i (load units).
  std::vector<AffineRow> equilibrium_rows;
  // Rows 0..#E-1: (star_e - margin) / star_scale >= 0 on constrained edges;
  // then one equality row per vertex of every segment: its lifted point on
  // the segment plane, ((|p|^2 - w) / 2 - a x - b y - h) / weight_unit = 0.
  std::vector<AffineRow> constraint_rows;
  std::vector<char> is_constraint, is_equality;
  double load_scale = 0;   // the largest |F_i| (residual unit)
  double star_scale = 0;   // WeightsFromMeshResult::force_density_scale
  double mean_squared_length = 0;  // of the plan's edges
  double weight_unit = 0, point_unit = 0;
  double unit_of(int parameter, int num_vertices) const {
    return parameter < num_vertices || (parameter - num_vertices) % 3 == 2 ? weight_unit : point_unit;
  }
};

// Every row of the QP over the scaled parameters. initial: #V starting
// weights (the segment plane rows are offsets from them); star_margin: star >= star_margin x star_scale on the constrained edges.
ScaledFit scaled_fit(const Eigen::MatrixX2d& plan, const Eigen::VectorXd& z, const Eigen::MatrixX3i& F,
                     const TriangleEdgeTopology& topology, const BoundaryConditions& conditions,
                     const std::vector<int>& unsupported, const std::vector<bool>& constrained,
                     const Eigen::VectorXd& loads, const Eigen::VectorXd& initial, double star_margin);

}  // namespace voussoir
