#pragma once
// The figure "Err." of Panozzo et al. 2013 Table 1: the largest per-vertex
// residual of the full 3D equilibrium (Panozzo Eq. 1)
//     r_i = sum_j w_ij (v_j - v_i) - p_i,   p_i = (0, 0, -F_i),   F_i = rho A_i,
// over unsupported vertices, normalised by the vertex's Voronoi area A_i (and
// by rho, so the figure is dimensionless: with rho = 1 it is exactly |r_i|/A_i).
// The horizontal part vanishes only when Gamma and Gamma* are reciprocal.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

// vertices #V by 3; edges #E by 2; force_densities #E; loads #V (F_i, positive
// downward); areas #V (A_i); density rho > 0.
double max_relative_equilibrium_residual(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX2i& edges,
                                         const Eigen::VectorXd& force_densities, const Eigen::VectorXd& loads,
                                         const Eigen::VectorXd& areas, double density,
                                         const std::vector<bool>& supported);

}  // namespace voussoir
