#include "core/blocks/extrude_blocks.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <set>

#include "core/blocks/staggered_pattern.h"
#include "core/input_error.h"
#include "tests/blocks/quad_grid.h"

namespace voussoir {
namespace {

BlockAssembly staggered_blocks(const test::QuadGrid& grid, double thickness, BlockPattern* pattern_out = nullptr) {
  const StaggeredPatternResult staggered = staggered_pattern(
      grid.mesh, grid.connectivity, test::constant_edge_field(grid.connectivity, Eigen::Vector3d(0, 1, 0)));
  if (pattern_out) *pattern_out = staggered.pattern;
  ExtrudeBlocksOptions options;
  options.thickness = thickness;
  options.density = 2.5;
  return extrude_blocks(grid.mesh, grid.connectivity, staggered.pattern, options);
}

TEST(ExtrudeBlocks, VolumeCentroidAndNonPlanarityClassicalValues) {
  // The unit cube [0, 1]^3 with outward quads, and one face given as two
  // triangles: volume 1, centroid at its centre.
  Eigen::MatrixX3d cube(8, 3);
  for (int k = 0; k < 8; ++k) cube.row(k) << (k & 1), ((k >> 1) & 1), ((k >> 2) & 1);
  const std::vector<std::vector<int>> faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                               {2, 6, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7, 5}};
  double volume = 0;
  Eigen::Vector3d centroid;
  polyhedron_volume_centroid(cube, faces, volume, centroid);
  EXPECT_NEAR(volume, 1.0, 1e-15);
  EXPECT_NEAR((centroid - Eigen::Vector3d::Constant(0.5)).norm(), 0.0, 1e-15);
  // A skew quad with corners alternately +-d off z = 0: d from its plane.
  Eigen::MatrixX3d skew(4, 3);
  skew << 0, 0, 0.1, 1, 0, -0.1, 1, 1, 0.1, 0, 1, -0.1;
  EXPECT_NEAR(polygon_nonplanarity(skew, {0, 1, 2, 3}), 0.1, 1e-15);
  EXPECT_EQ(polygon_nonplanarity(cube, {0, 2, 3, 1}), 0.0);
}

TEST(ExtrudeBlocks, FlatSlabBlocksAreExactPrisms) {
  const test::QuadGrid grid = test::make_quad_grid(6, 4, 0.5, [](double, double) { return 0.0; }, false);
  BlockPattern pattern;
  const BlockAssembly assembly = staggered_blocks(grid, 0.3, &pattern);
  ASSERT_EQ(assembly.blocks.size(), pattern.cells.size());
  EXPECT_EQ(assembly.points.rows(), 2 * grid.mesh.num_vertices());
  for (const auto& block : assembly.blocks) {
    const double area = 0.25 * static_cast<double>(block.cells.size());
    EXPECT_NEAR(block.volume, 0.3 * area, 1e-14);
    EXPECT_NEAR(block.mass, 2.5 * block.volume, 1e-14);
    EXPECT_NEAR(block.centroid.z(), 0.0, 1e-14);
    // The centroid of the cell's quads in plan.
    Eigen::Vector2d plan = Eigen::Vector2d::Zero();
    for (int f : block.cells)
      for (int v : grid.mesh.faces[f]) plan += grid.mesh.points.row(v).head<2>().transpose() / 4;
    plan /= static_cast<double>(block.cells.size());
    EXPECT_NEAR((block.centroid.head<2>() - plan).norm(), 0.0, 1e-13);
    // Planar faces stay polygons: extrados and intrados quads and side quads.
    for (const auto& face : block.faces) EXPECT_EQ(face.size(), 4u);
  }
}

TEST(ExtrudeBlocks, InterfacesCoverEveryKeptInteriorEdgeOnceAndPointFromAToB) {
  const test::QuadGrid grid = test::make_barrel_grid(8, 6, 0.5, 1.2);
  BlockPattern pattern;
  const BlockAssembly assembly = staggered_blocks(grid, 0.2, &pattern);
  const int nv = grid.mesh.num_vertices();
  int kept_interior = 0;
  for (int e = 0; e < grid.connectivity.num_edges(); ++e)
    kept_interior += !grid.connectivity.is_boundary_edge(e) && !pattern.removed[e];
  int covered = 0;
  std::set<std::pair<int, int>> pairs;
  for (const auto& interface : assembly.interfaces) {
    ASSERT_LT(interface.a, interface.b);
    EXPECT_TRUE(pairs.insert({interface.a, interface.b}).second);
    ASSERT_EQ(interface.polygon.size() % 2, 0u);
    const size_t half = interface.polygon.size() / 2;
    covered += static_cast<int>(half) - 1;
    for (size_t k = 0; k < half; ++k) {
      // Intrados then the same vertices' extrados points, reversed.
      EXPECT_LT(interface.polygon[k], nv);
      EXPECT_EQ(interface.polygon[interface.polygon.size() - 1 - k], interface.polygon[k] + nv);
    }
    // Newell normal of the polygon points from a's centroid side to b's.
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (size_t k = 0; k < interface.polygon.size(); ++k) {
      const Eigen::Vector3d p = assembly.points.row(interface.polygon[k]);
      const Eigen::Vector3d q = assembly.points.row(interface.polygon[(k + 1) % interface.polygon.size()]);
      normal += p.cross(q);
      centre += p / static_cast<double>(interface.polygon.size());
    }
    EXPECT_GT(normal.dot(assembly.blocks[interface.b].centroid - centre), 0);
    EXPECT_LT(normal.dot(assembly.blocks[interface.a].centroid - centre), 0);
  }
  EXPECT_EQ(covered, kept_interior);
}

TEST(ExtrudeBlocks, SupportFlagsOnTheSupportedSides) {
  const test::QuadGrid grid = test::make_barrel_grid(8, 6, 0.5, 1.2);
  const BlockAssembly assembly = staggered_blocks(grid, 0.2);
  for (const auto& block : assembly.blocks) {
    bool touches = false;
    for (int f : block.cells) touches = touches || f / 8 == 0 || f / 8 == 5;
    EXPECT_EQ(block.support, touches);
  }
}

TEST(ExtrudeBlocks, RejectsANonPositiveThickness) {
  const test::QuadGrid grid = test::make_barrel_grid(2, 2, 0.5, 0.5);
  ExtrudeBlocksOptions options;
  options.thickness = 0;
  EXPECT_THROW(extrude_blocks(grid.mesh, grid.connectivity, quad_pattern(grid.mesh, grid.connectivity), options),
               InputError);
}

}  // namespace
}  // namespace voussoir
