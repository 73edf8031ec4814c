// core/processing/power_mesh.h: the free vertices of a processing loop are
// exactly the vertices off the triangulation's boundary that are not supported,
// numbered in index order.
#include "core/processing/power_mesh.h"

#include <gtest/gtest.h>

#include "core/processing/plan_grid_triangulation.h"

namespace voussoir {
namespace {

TEST(PowerMesh, FreeVerticesAreInteriorAndUnsupportedInIndexOrder) {
  const int n = 5;
  const PlanTriangulation grid = plan_grid_triangulation(n, 0, 0, 1, 1, 0.2, 4);
  PowerMesh mesh{grid.V, Eigen::VectorXd::Zero(grid.V.rows()), grid.F, {}, {}, {}};
  update_power_mesh(mesh);
  const std::vector<bool> outline = plan_grid_boundary(n);
  std::vector<bool> supported(outline.size(), false);
  const int center = (n / 2) * (n + 1) + n / 2;
  supported[static_cast<size_t>(center)] = true;
  const FreeVertices free = free_vertices(mesh, supported);
  ASSERT_EQ(free.is_free.size(), outline.size());
  ASSERT_EQ(free.index.size(), outline.size());
  EXPECT_EQ(free.list.size(), static_cast<size_t>((n - 1) * (n - 1) - 1));
  for (size_t v = 0; v < outline.size(); ++v) {
    EXPECT_EQ(free.is_free[v], !outline[v] && !supported[v]) << "vertex " << v;
    if (free.is_free[v]) EXPECT_EQ(free.list[static_cast<size_t>(free.index[v])], static_cast<int>(v));
    else EXPECT_EQ(free.index[v], -1);
  }
  for (size_t k = 1; k < free.list.size(); ++k) EXPECT_LT(free.list[k - 1], free.list[k]);
}

}  // namespace
}  // namespace voussoir
