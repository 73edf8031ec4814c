#include "core/blocks/quad_surface_mesh.h"

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "tests/blocks/quad_grid.h"

namespace voussoir {
namespace {

TEST(QuadSurfaceMesh, GridConnectivityCountsAndIncidences) {
  const test::QuadGrid grid = test::make_quad_grid(4, 3, 1.0, [](double, double) { return 0.0; }, false);
  const auto& c = grid.connectivity;
  // (n+1) m vertical + n (m+1) horizontal edges; Euler for a disc.
  ASSERT_EQ(c.num_edges(), 5 * 3 + 4 * 4);
  EXPECT_EQ(grid.mesh.num_vertices() - c.num_edges() + grid.mesh.num_faces(), 1);
  int boundary = 0;
  for (int e = 0; e < c.num_edges(); ++e) {
    boundary += c.is_boundary_edge(e);
    for (int side = 0; side < 2; ++side) {
      const int f = c.edge_faces[e][side];
      if (f < 0) continue;
      const auto& edges = c.face_edges[f];
      EXPECT_NE(std::find(edges.begin(), edges.end(), e), edges.end());
    }
  }
  EXPECT_EQ(boundary, 2 * (4 + 3));
  int incidences = 0;
  for (const auto& edges : c.vertex_edges) incidences += static_cast<int>(edges.size());
  EXPECT_EQ(incidences, 2 * c.num_edges());
  EXPECT_EQ(c.vertex_edges[grid.vertex(2, 1)].size(), 4u);
  EXPECT_EQ(c.vertex_edges[grid.vertex(0, 0)].size(), 2u);
}

TEST(QuadSurfaceMesh, NormalsOfACylinderAreRadial) {
  // Quads on a cylinder of radius 2 about the x axis: area-weighted normals
  // at interior vertices point away from the axis.
  const double radius = 2;
  const test::QuadGrid grid = test::make_quad_grid(3, 6, 0.25, [&](double, double y) {
    return std::sqrt(radius * radius - (y - 0.75) * (y - 0.75));
  }, false);
  for (int j = 1; j < 6; ++j) {
    const int v = grid.vertex(1, j);
    const Eigen::Vector3d p = grid.mesh.points.row(v);
    const Eigen::Vector3d radial = Eigen::Vector3d(0, p.y() - 0.75, p.z()).normalized();
    EXPECT_NEAR(grid.mesh.normals.row(v).norm(), 1.0, 1e-12);
    EXPECT_GT(grid.mesh.normals.row(v).dot(radial.transpose()), 1 - 1e-4);
  }
}

TEST(QuadSurfaceMesh, BoundaryFlagsOfABarrelVault) {
  const test::QuadGrid grid = test::make_barrel_grid(4, 3, 1.0, 1.0);
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 4; ++i) {
      const int v = grid.vertex(i, j);
      EXPECT_EQ(grid.mesh.supported[v], j == 0 || j == 3);
      // Open edges are the arch ends x = 0 and x = 4; their ends at the
      // corners are on an open edge too.
      EXPECT_EQ(grid.mesh.open_boundary[v], i == 0 || i == 4) << i << " " << j;
    }
}

TEST(QuadSurfaceMesh, RejectsFacesWalkingAnEdgeTheSameWay) {
  EXPECT_THROW(quad_mesh_connectivity({{0, 1, 2, 3}, {1, 0, 4, 5}, {0, 1, 5, 4}}, 6), InputError);
  EXPECT_THROW(quad_mesh_connectivity({{0, 1}}, 2), InputError);
  EXPECT_THROW(quad_mesh_connectivity({{0, 1, 7}}, 3), InputError);
}

}  // namespace
}  // namespace voussoir
