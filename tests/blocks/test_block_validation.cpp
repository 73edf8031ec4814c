#include "core/blocks/block_validation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/blocks/extrude_blocks.h"
#include "core/blocks/staggered_pattern.h"
#include "tests/blocks/quad_grid.h"
#include "tests/blocks/scene_block_checks.h"

namespace voussoir {
namespace {

BlockAssembly barrel_blocks(const test::QuadGrid& grid, double thickness, bool staggered) {
  const BlockPattern pattern =
      staggered ? staggered_pattern(grid.mesh, grid.connectivity,
                                    test::constant_edge_field(grid.connectivity, Eigen::Vector3d(0, 1, 0)))
                      .pattern
                : quad_pattern(grid.mesh, grid.connectivity);
  ExtrudeBlocksOptions options;
  options.thickness = thickness;
  return extrude_blocks(grid.mesh, grid.connectivity, pattern, options);
}

TEST(BlockValidation, BarrelVaultBlocksAreClosedDisjointAndAddUpToTheShell) {
  // A non-planar case: arches rise unevenly along x, so side faces twist.
  const test::QuadGrid grid = test::make_quad_grid(16, 12, 0.25, [](double x, double y) {
    return (1.0 + 0.05 * x) * y * (3 - y) / 2.25;
  }, true);
  for (bool staggered : {true, false}) {
    const auto start = std::chrono::steady_clock::now();
    const BlockAssembly assembly = barrel_blocks(grid, 0.15, staggered);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const BlockValidation v = validate_blocks(assembly, shell_volume(grid.mesh, 0.15));
    test::expect_closed_blocks(v);
    EXPECT_GT(v.max_interface_nonplanarity, 0);  // twisted interfaces, triangulated
    std::printf("%s: #B %d, volume min %.5f max %.5f total %.5f (shell %.5f, ratio %.5f), "
                "max interface non-planarity %.3g, T_tess %.4f s\n",
                staggered ? "staggered" : "quads", v.num_blocks, v.min_volume, v.max_volume, v.total_volume,
                v.shell_volume, v.volume_ratio, v.max_interface_nonplanarity, seconds);
  }
}

TEST(BlockValidation, ScaledOffsetsKeepTheShellVolumeOfAPolygonalArch) {
  // Extruding a polygonal arch by +-T/2 along the unit vertex normals loses
  // about 1 - cos(half the turning angle per edge) of the shell volume
  // (halving the edge length divides it by about 4); with the offsets scaled
  // to the mitre the arch's blocks add up to thickness x area.
  double deficit[2], scaled[2];
  for (int level = 0; level < 2; ++level) {
    const int k = 1 << level;
    const test::QuadGrid grid = test::make_barrel_grid(4 * k, 6 * k, 0.5 / k, 1.2);
    const double shell = shell_volume(grid.mesh, 0.1);
    ExtrudeBlocksOptions unit;
    unit.thickness = 0.1;
    unit.max_offset_scale = 1;
    const BlockPattern pattern = quad_pattern(grid.mesh, grid.connectivity);
    deficit[level] = 1 - validate_blocks(extrude_blocks(grid.mesh, grid.connectivity, pattern, unit), shell).volume_ratio;
    scaled[level] = 1 - validate_blocks(barrel_blocks(grid, 0.1, true), shell).volume_ratio;
  }
  EXPECT_GT(deficit[1], 1e-3);
  EXPECT_NEAR(deficit[0] / deficit[1], 4.0, 0.5);
  for (double d : scaled) EXPECT_LT(std::abs(d), 0.02 * deficit[1]);
}

TEST(BlockValidation, APentagonWithARaisedStraightCornerMakesNoFin) {
  // Q face 334 of the double torus's lattice fit (Panozzo Table 1, 1 % thick
  // blocks), with the vertex normals of S there: corner 3 is 142 degrees in
  // 3D but 180 in the face's plane, raised out of the chord between its
  // neighbours. A triangle with it as the tip stood on edge as a fin, and the
  // cap beside it cut through the block's side walls at any thickness.
  QuadSurfaceMesh mesh;
  mesh.points.resize(5, 3);
  mesh.normals.resize(5, 3);
  mesh.points << 1.5675884445612909, 0.42206536804362238, 0.69702414642015342,  //
      1.6834960221178019, 0.31954716240223779, 0.68495642497835396,            //
      1.8595158541777415, 0.47425064114913063, 0.6405763474502999,             //
      1.7813457706341682, 0.54945761696228546, 0.66817678616181975,            //
      1.6877951784465959, 0.61593058313123827, 0.61961473656151245;
  mesh.normals << 0.18679231822082779, 0.12755472944114399, 0.97408337469175899,  //
      0.10399652619753579, 0.11534291645040513, 0.98786675931704482,              //
      0.17095369096026825, 0.15309398244060379, 0.9733124205965612,               //
      0.13702547337032414, 0.23685423714909573, 0.96183371223520675,              //
      0.2026419766986986, 0.22054930829493574, 0.95409340836747714;
  mesh.faces = {{0, 1, 2, 3, 4}};
  mesh.supported.assign(5, false);
  mesh.open_boundary.assign(5, true);
  const QuadMeshConnectivity c = quad_mesh_connectivity(mesh.faces, 5);
  for (double thickness : {0.068, 0.01}) {
    ExtrudeBlocksOptions options;
    options.thickness = thickness;
    const BlockAssembly assembly = extrude_blocks(mesh, c, quad_pattern(mesh, c), options);
    const BlockValidation v = validate_blocks(assembly, shell_volume(mesh, thickness));
    EXPECT_EQ(v.self_intersecting_blocks, 0) << "thickness " << thickness;
    EXPECT_TRUE(v.geometry_valid) << v.first_problem;
    EXPECT_NEAR(v.volume_ratio, 1.0, 0.01);
  }
}

TEST(BlockValidation, DetectsAnOpenBlockAndAMismatchedInterface) {
  const test::QuadGrid grid = test::make_barrel_grid(8, 8, 0.25, 0.4);
  BlockAssembly assembly = barrel_blocks(grid, 0.1, true);
  const double shell = shell_volume(grid.mesh, 0.1);
  ASSERT_TRUE(validate_blocks(assembly, shell).valid);
  BlockAssembly open = assembly;
  open.blocks[0].faces.pop_back();
  const BlockValidation v = validate_blocks(open, shell);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.non_manifold_blocks, 1);
  BlockAssembly unshared = assembly;
  // Give block b its own copies of the interface points: no longer shared.
  const auto& interface = unshared.interfaces[0];
  const int extra = static_cast<int>(unshared.points.rows());
  unshared.points.conservativeResize(extra + unshared.points.rows(), 3);
  unshared.points.bottomRows(extra) = unshared.points.topRows(extra);
  for (auto& face : unshared.blocks[interface.b].faces)
    for (int& p : face) p += extra;
  EXPECT_GE(validate_blocks(unshared, shell).unmatched_interfaces, 1);
}

TEST(BlockValidation, TooThickAShellSelfIntersects) {
  // Crown radius of curvature 1 / (8 rise / width^2) = 1.25: an intrados
  // offset beyond it turns the blocks inside out.
  const test::QuadGrid grid = test::make_barrel_grid(8, 12, 0.25, 0.9);
  EXPECT_TRUE(validate_blocks(barrel_blocks(grid, 0.3, true), shell_volume(grid.mesh, 0.3)).valid);
  const BlockValidation v = validate_blocks(barrel_blocks(grid, 3.0, true), shell_volume(grid.mesh, 3.0));
  EXPECT_FALSE(v.valid);
  EXPECT_GT(v.self_intersecting_blocks + v.non_positive_volume_blocks, 0);
}

}  // namespace
}  // namespace voussoir
