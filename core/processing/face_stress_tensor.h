#pragma once
// Discrete stress tensors of the faces of a thrust network from its primal
// and reciprocal diagrams (Liu et al. 2013, Sec. 4.3, Fig. 8), and the
// continuous stress of an Airy potential (Vouga et al. 2012, Sec. 2.1).
//
// Continuous: sigma = cof(Hess Phi) = [[Phi_yy, -Phi_xy], [-Phi_xy, Phi_xx]].
// Discrete: the piecewise-linear Phi has its Hessian concentrated on edges,
// with the jump of grad Phi across edge e equal to the dual edge length
// |e*| = r_e |e| (r_e the force density). Integrating cof(Hess Phi) over a
// region gives sum_e |e*| |e| t_e t_e^T = sum_e r_e |e|^2 t_e t_e^T (t_e the unit
// primal edge direction; cof rotates the normal jump onto the edge direction).
// Sharing every edge equally among its faces gives the face tensor
//     sigma_f = (1 / A_f) sum_{e in f} (r_e / n_e) |e|^2 t_e t_e^T,
// n_e = number of faces at e (2 inside, 1 on the boundary), A_f the plan area.
// For Phi = |p|^2/2 on an equilateral mesh this is exactly the identity.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

// V #V by 2; F #F by 3; edges #E by 2; force_densities #E aligned with edges.
// Returns #F symmetric 2x2 tensors.
std::vector<Eigen::Matrix2d> face_stress_tensors(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                 const Eigen::MatrixX2i& edges, const Eigen::VectorXd& force_densities);

// cof(H) for a potential's Hessian H.
Eigen::Matrix2d airy_stress_from_hessian(const Eigen::Matrix2d& hessian);

struct StressDeviation {
  double maximum = 0;        // max_f |sigma_f - sigma|_F (Frobenius)
  double area_weighted_mean = 0;
};
// Deviation of the face tensors from a constant analytic stress (quadratic Phi).
StressDeviation face_stress_deviation(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                      const std::vector<Eigen::Matrix2d>& face_stress,
                                      const Eigen::Matrix2d& analytic_stress);

}  // namespace voussoir
