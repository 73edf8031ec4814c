#pragma once
// The scale of the force densities that puts the highest vertex at a height
// (COMPAS TNA's vertical_from_zmax; Panozzo et al. 2013 Eq. 4: the heights
// are linear in the loads over the force densities). With the force
// densities r q and fixed loads F the heights are
//     z = z_h + s z_p,   s = 1/r,
// z_h harmonic with the supports' heights (L(q) z_h = 0) and z_p the heights
// for F with the supports at 0 (L(q) z_p = F). The highest vertex
//     g(s) = max_i (z_h,i + s z_p,i)
// is convex and piecewise linear in s, so Newton's method started right of
// the root (where the first line alone reaches H) walks down the active
// lines and ends exactly, in at most as many steps as there are lines.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace voussoir {

struct HeightScaleResult {
  bool success = false;
  std::string message;  // why there is no such scale
  double s = 0;         // 1/r: z = harmonic + s particular
  int newton_steps = 0;
  int highest_vertex = -1;  // the vertex at `height`
};

// harmonic, particular: #V heights z_h, z_p; counted: #V flags, the vertices
// whose maximum is set (the unsupported ones); height: the target H.
// Fails when H is not above max_i z_h,i (then no s > 0 reaches it) or when no
// counted vertex rises with s (no load).
HeightScaleResult solve_height_scale(const Eigen::VectorXd& harmonic, const Eigen::VectorXd& particular,
                                     const std::vector<bool>& counted, double height);

}  // namespace voussoir
