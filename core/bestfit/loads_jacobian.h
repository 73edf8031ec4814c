#pragma once
// The Jacobian of the vertical loads over the heights, dp/dz, with the plan
// fixed (self-weight p_i = rho A_i(z) of Panozzo et al. 2013 Sec. 3 measured on
// the surface). It gives the best-fit descent the derivative of f(w) of
// Panozzo Eq. 18 with the loads following the surface they produce:
// z = K(w)^-1 p(z) makes dz = (K - dp/dz)^-1 (-dK z) (active_set_descent.h).
// A vertex's load depends only on the heights of the corners of its faces, so
// the columns of vertices whose face neighbourhoods are disjoint share one
// finite-difference probe (distance-2 colouring): about 12-19 evaluations of
// the loads for a triangle mesh, whatever its size.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <vector>

namespace voussoir {

struct LoadProbes {
  std::vector<std::vector<int>> neighbours;  // #V: the corners of every face of the vertex (itself included)
  std::vector<std::vector<int>> groups;      // unsupported vertices probed together
};

// faces: polygons of vertex indices; supported: #V flags (their heights are
// given, so their columns are not probed).
LoadProbes load_probes(int num_vertices, const std::vector<std::vector<int>>& faces,
                       const std::vector<bool>& supported);

// #V by #V dp/dz (columns of unsupported vertices only) by forward
// differences of step 1e-7 (1 + |z_j|).
//   loads_of  #V loads of #V heights
//   heights   #V heights; loads: loads_of(heights)
Eigen::SparseMatrix<double> loads_jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& loads_of,
                                           const Eigen::VectorXd& heights, const Eigen::VectorXd& loads,
                                           const LoadProbes& probes);

}  // namespace voussoir
