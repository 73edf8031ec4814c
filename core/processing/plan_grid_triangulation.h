#pragma once
// Test and benchmark plan meshes for the processing module (Liu et al. 2013
// Fig. 5-8 workloads): an n x n-cell grid on a rectangle with interior
// vertices jittered, squares split along alternating or random diagonals,
// all triangles CCW. Deterministic for a given seed.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct PlanTriangulation {
  Eigen::MatrixX2d V;  // (n+1)^2 by 2
  Eigen::MatrixX3i F;  // 2 n^2 by 3 CCW
};

// Cells of size (x1-x0)/n by (y1-y0)/n; interior vertices moved by up to
// jitter x cell size in each coordinate (uniform); each square's diagonal is
// random, alternating ("union jack") or always the same (a three-direction lattice).
enum class GridDiagonals { Random, Alternating, Uniform };
PlanTriangulation plan_grid_triangulation(int n, double x0, double y0, double x1, double y1, double jitter,
                                          unsigned seed, GridDiagonals diagonals = GridDiagonals::Random);

// The vertices on the outline of the grid (its boundary), #V flags.
std::vector<bool> plan_grid_boundary(int n);

}  // namespace voussoir
