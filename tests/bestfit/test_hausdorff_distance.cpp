// Sampled two-sided Hausdorff distance: exact identities on simple meshes.

#include "core/bestfit/hausdorff_distance.h"

#include <gtest/gtest.h>

#include "core/bestfit/form_diagram_grid.h"

namespace voussoir {
namespace {

TriangleMesh lifted_grid(int cells, double (*height)(double, double), double size = 1) {
  const FormDiagram grid = rectangle_grid(0, 0, size, size, cells, cells);
  Eigen::MatrixX3d vertices(grid.vertices.rows(), 3);
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
    vertices.row(v) << grid.vertices(v, 0), grid.vertices(v, 1), height(grid.vertices(v, 0), grid.vertices(v, 1));
  return triangle_mesh(vertices, grid.faces);
}

TEST(HausdorffDistance, IdenticalSurfacesAreAtZero) {
  const TriangleMesh a = lifted_grid(8, [](double x, double y) { return x * y; });
  EXPECT_LT(hausdorff_distance(a, a), 1e-15);
}

TEST(HausdorffDistance, ParallelPlanesAtTheirOffset) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    const FormDiagram grid = rectangle_grid(0, 0, scale, scale, 5, 5);
    Eigen::MatrixX3d low(grid.vertices.rows(), 3), high(grid.vertices.rows(), 3);
    low << grid.vertices, Eigen::VectorXd::Zero(grid.vertices.rows());
    high = low;
    high.col(2).array() += 0.01 * scale;
    // Offsetting vertically by d: every sample is exactly d from the other plane
    // (the nearest point lies straight above or below).
    EXPECT_NEAR(hausdorff_distance(triangle_mesh(low, grid.faces), triangle_mesh(high, grid.faces)), 0.01 * scale,
                1e-12 * scale);
  }
}

TEST(HausdorffDistance, SymmetricAndSeesASpikeOnEitherSide) {
  const TriangleMesh flat = lifted_grid(10, [](double, double) { return 0.0; });
  TriangleMesh spiky = flat;
  spiky.vertices(60, 2) = 0.2;  // an interior vertex raised
  const double forward = hausdorff_distance(flat, spiky), backward = hausdorff_distance(spiky, flat);
  EXPECT_DOUBLE_EQ(forward, backward);
  EXPECT_NEAR(forward, 0.2, 1e-12);  // the spike's tip is a sample (a corner)
}

}  // namespace
}  // namespace voussoir
