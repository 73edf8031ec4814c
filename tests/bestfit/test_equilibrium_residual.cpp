// Table 1's relative residual of Panozzo Eq. 1: zero for an equilibrium network in
// reciprocal balance, and exactly |r_i| / (rho A_i) for a perturbed one.

#include "core/bestfit/equilibrium_residual.h"

#include <gtest/gtest.h>

#include "core/bestfit/form_diagram_grid.h"
#include "core/network.h"
#include "core/vertex_loads.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

TEST(EquilibriumResidual, ZeroInEquilibriumAndExactWhenPerturbed) {
  const FormDiagram grid = rectangle_grid(0, 0, 2, 2, 8, 8);  // uniform w: horizontal equilibrium
  const Eigen::MatrixX2i edges = edges_from_faces(grid.faces);
  const int n = static_cast<int>(grid.vertices.rows());
  std::vector<bool> supported(n, false);
  for (int v : grid.boundary_loops[0]) supported[v] = true;
  Eigen::MatrixX3d vertices = Eigen::MatrixX3d::Zero(n, 3);
  vertices.leftCols<2>() = grid.vertices;
  const double density = 2.5;
  const Eigen::VectorXd areas = vertex_dual_areas(vertices, grid.faces, DualArea::Voronoi, AreaMeasure::Plan);
  const Eigen::VectorXd loads = density * areas;
  const Eigen::VectorXd w = Eigen::VectorXd::Constant(edges.rows(), 4.0);
  const auto solved = solve_vertical_equilibrium(edges, supported, w, loads, Eigen::VectorXd::Zero(n));
  vertices.col(2) = solved.heights;
  EXPECT_LT(max_relative_equilibrium_residual(vertices, edges, w, loads, areas, density, supported), 1e-12);
  // Move one interior vertex horizontally by d: its residual is |sum_j w (v_j - v_i)| = w * degree * d.
  const int v = 4 * 9 + 4;
  int degree = 0;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) degree += edges(e, 0) == v || edges(e, 1) == v;
  vertices(v, 0) += 1e-3;
  const double expected = 4.0 * degree * 1e-3 / (density * areas(v));
  EXPECT_NEAR(max_relative_equilibrium_residual(vertices, edges, w, loads, areas, density, supported), expected,
              1e-9 * expected);
}

}  // namespace
}  // namespace voussoir
