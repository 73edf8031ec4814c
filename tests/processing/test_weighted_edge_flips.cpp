// Lawson flips towards local regularity (Liu et al. 2013 Sec. 3.2): after the
// flips every interior Hodge star is >= 0, the triangles stay CCW, the plan
// area and the vertex set are kept; a regular input is not changed.

#include "core/processing/weighted_edge_flips.h"

#include <gtest/gtest.h>

#include <random>

#include "core/power/hodge_star.h"
#include "core/processing/plan_grid_triangulation.h"

namespace voussoir {
namespace {

double signed_area_sum(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, double* min_area) {
  double total = 0;
  *min_area = 1e300;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    total += area;
    *min_area = std::min(*min_area, area);
  }
  return total;
}

TEST(WeightedEdgeFlips, ReachLocalRegularityOnRandomMeshes) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    for (double scale : {1e-3, 1.0, 1e3}) {
      PlanTriangulation mesh = plan_grid_triangulation(8, 0, 0, scale, scale, 0.3, seed);
      std::mt19937 random(seed);
      std::uniform_real_distribution<double> weight(-1, 1);
      const double cell = scale / 8;
      Eigen::VectorXd w(mesh.V.rows());
      for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = 0.05 * cell * cell * weight(random);
      double min_before, min_after;
      const double area_before = signed_area_sum(mesh.V, mesh.F, &min_before);
      const WeightedEdgeFlipsResult result = flip_to_locally_regular(mesh.V, w, mesh.F, 1e-10);
      ASSERT_TRUE(result.success) << "seed " << seed;
      const double area_after = signed_area_sum(mesh.V, mesh.F, &min_after);
      EXPECT_NEAR(area_after, area_before, 1e-9 * scale * scale);
      EXPECT_GT(min_after, 0);
      const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
      const Eigen::VectorXd star = hodge_star_cotan(mesh.V, mesh.F, w, topology);
      for (Eigen::Index e = 0; e < star.size(); ++e)
        if (!topology.is_boundary(e)) { EXPECT_GE(star(e), -1e-9); }
      // Idempotent: a regular triangulation is left alone.
      Eigen::MatrixX3i again = mesh.F;
      EXPECT_EQ(flip_to_locally_regular(mesh.V, w, again, 1e-10).flips, 0);
      EXPECT_EQ(again, mesh.F);
    }
  }
}

}  // namespace
}  // namespace voussoir
