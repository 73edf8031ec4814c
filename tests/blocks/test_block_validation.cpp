#include "core/blocks/block_validation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/blocks/extrude_blocks.h"
#include "core/blocks/staggered_pattern.h"
#include "tests/blocks/quad_grid.h"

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
    EXPECT_TRUE(v.valid) << v.first_problem;
    EXPECT_EQ(v.non_manifold_blocks, 0);
    EXPECT_EQ(v.non_positive_volume_blocks, 0);
    EXPECT_EQ(v.self_intersecting_blocks, 0);
    EXPECT_EQ(v.unmatched_interfaces, 0);
    EXPECT_NEAR(v.volume_ratio, 1.0, 0.01);
    EXPECT_GT(v.max_interface_nonplanarity, 0);  // twisted interfaces, triangulated
    std::printf("%s: #B %d, volume min %.5f max %.5f total %.5f (shell %.5f, ratio %.5f), "
                "max interface non-planarity %.3g, T_tess %.4f s\n",
                staggered ? "staggered" : "quads", v.num_blocks, v.min_volume, v.max_volume, v.total_volume,
                v.shell_volume, v.volume_ratio, v.max_interface_nonplanarity, seconds);
  }
}

TEST(BlockValidation, ExtrusionAlongVertexNormalsConvergesToTheShellVolume) {
  // Extruding a polygonal arch along vertex normals loses about
  // 1 - cos(half the turning angle per edge) of the shell volume: halving the
  // edge length divides the deficit by about 4.
  double deficit[2];
  for (int level = 0; level < 2; ++level) {
    const int k = 1 << level;
    const test::QuadGrid grid = test::make_barrel_grid(4 * k, 6 * k, 0.5 / k, 1.2);
    const BlockAssembly assembly = barrel_blocks(grid, 0.1, true);
    deficit[level] = 1 - validate_blocks(assembly, shell_volume(grid.mesh, 0.1)).volume_ratio;
  }
  EXPECT_GT(deficit[1], 0);
  EXPECT_NEAR(deficit[0] / deficit[1], 4.0, 0.5);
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
