// core/bestfit/sample_target_surface.h: a unit square fan-split into two
// triangles, each split k x k, has 2 (k + 1)(k + 2) / 2 points on H and 2 k^2
// CCW triangles covering exactly the square's area.

#include "core/bestfit/sample_target_surface.h"

#include <gtest/gtest.h>

namespace voussoir {
namespace {

TEST(SampleTargetSurface, SplitsEveryFanTriangleKByKOnTheTarget) {
  const std::unique_ptr<HeightTarget> target = make_formula_target("x + 2*y", "test");
  Eigen::MatrixX2d plan(4, 2);
  plan << 0, 0, 1, 0, 1, 1, 0, 1;
  for (int k : {1, 2, 5}) {
    const TriangleMesh mesh = sample_target_surface(*target, plan, {{0, 1, 2, 3}}, k);
    ASSERT_EQ(mesh.vertices.rows(), (k + 1) * (k + 2));
    ASSERT_EQ(mesh.triangles.rows(), 2 * k * k);
    for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
      EXPECT_DOUBLE_EQ(mesh.vertices(v, 2), mesh.vertices(v, 0) + 2 * mesh.vertices(v, 1));
    double area = 0;
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
      const Eigen::RowVector3d a = mesh.vertices.row(mesh.triangles(t, 0)), b = mesh.vertices.row(mesh.triangles(t, 1)),
                               c = mesh.vertices.row(mesh.triangles(t, 2));
      const double signed_area = 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
      EXPECT_NEAR(signed_area, 0.5 / (k * k), 1e-15) << "triangle " << t << " at k = " << k;
      area += signed_area;
    }
    EXPECT_NEAR(area, 1.0, 1e-14);
  }
  // k < 1 counts as 1.
  EXPECT_EQ(sample_target_surface(*target, plan, {{0, 1, 2, 3}}, 0).triangles.rows(), 2);
}

}  // namespace
}  // namespace voussoir
