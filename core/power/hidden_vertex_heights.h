#pragma once
// Heights of hidden vertices (Liu et al. 2013, Sec. 3.2): a vertex the
// regular triangulation hides has an empty power cell, no edge and no force,
// so vertical equilibrium (Liu Eq. 2) does not determine its height. It is put on
// the thrust network's surface: the barycentric height of the plan triangle
// that holds it.
//
// Inputs:  V #V by 2 plan positions; F #F by 3 triangles (hidden vertices in none);
//          hidden: the hidden vertices; containing: per hidden vertex a triangle
//          of F holding it, -1 to locate it (empty: locate every one);
//          supported #V: a hidden support keeps its height.
// In/out:  heights #V: the heights of F's vertices on input; each unsupported
//          hidden vertex gets the height under it, 0 when no triangle holds it.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

void set_hidden_vertex_heights(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const std::vector<int>& hidden,
                               const std::vector<int>& containing, const std::vector<bool>& supported,
                               Eigen::VectorXd& heights);

}  // namespace voussoir
