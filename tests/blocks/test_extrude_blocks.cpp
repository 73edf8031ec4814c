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

// A roof: two planes sloping at `slope` radians down from a ridge along
// x = n h / 2, cut into n x m square quads in plan (n even).
test::QuadGrid roof_grid(int n, int m, double h, double slope) {
  const double ridge = n * h / 2;
  return test::make_quad_grid(n, m, h, [=](double x, double) { return -std::abs(x - ridge) * std::tan(slope); },
                              false);
}

TEST(ExtrudeBlocks, OffsetsAreTheMitreAtACrease) {
  // Faces turning by 2 x 60 degrees over the ridge: along the unit vertex
  // normal (vertical there) the shell would be cos 60 = half as thick on
  // the faces beside it. Scaled by s = 1 / cos 60, every offset point lies
  // exactly T/2 from the planes of all its faces.
  const double slope = M_PI / 3, thickness = 0.2;
  const test::QuadGrid grid = roof_grid(4, 3, 0.5, slope);
  const Eigen::VectorXd scales = extrusion_offset_scales(grid.mesh, 2.5);
  ExtrudeBlocksOptions options;
  options.thickness = thickness;
  options.max_offset_scale = 2.5;
  const BlockAssembly assembly = extrude_blocks(grid.mesh, grid.connectivity,
                                                quad_pattern(grid.mesh, grid.connectivity), options);
  const int nv = grid.mesh.num_vertices();
  for (int j = 0; j <= grid.m; ++j) {
    EXPECT_NEAR(scales[grid.vertex(2, j)], 2.0, 1e-12);  // the ridge
    EXPECT_NEAR(scales[grid.vertex(0, j)], 1.0, 1e-12);
  }
  for (const auto& face : grid.mesh.faces) {
    const Eigen::Vector3d p0 = grid.mesh.points.row(face[0]).transpose();
    const Eigen::Vector3d normal = (grid.mesh.points.row(face[1]).transpose() - p0)
                                       .cross(grid.mesh.points.row(face[3]).transpose() - p0)
                                       .normalized();
    for (int v : face) {
      EXPECT_NEAR((assembly.points.row(v + nv).transpose() - p0).dot(normal), thickness / 2, 1e-14);
      EXPECT_NEAR((assembly.points.row(v).transpose() - p0).dot(normal), -thickness / 2, 1e-14);
    }
  }
  // So every block is thickness x its face's area, where the unit normals
  // left the ridge faces (1 + cos 60) / 2 = 3/4 of it.
  const double face_area = 0.25 / std::cos(slope);
  for (const auto& block : assembly.blocks) EXPECT_NEAR(block.volume, thickness * face_area, 1e-13);
  options.max_offset_scale = 1;
  const BlockAssembly unit = extrude_blocks(grid.mesh, grid.connectivity,
                                            quad_pattern(grid.mesh, grid.connectivity), options);
  for (const auto& block : unit.blocks) {
    const int i = static_cast<int>(std::lround(block.centroid.x() / 0.5 - 0.5));  // the quad's column
    EXPECT_NEAR(block.volume, thickness * face_area * (i == 1 || i == 2 ? 0.75 : 1.0), 1e-13) << "column " << i;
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
