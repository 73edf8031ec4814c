#include "core/blocks/sliding_chains.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "core/blocks/staggered_pattern.h"
#include "tests/blocks/quad_grid.h"

namespace voussoir {
namespace {

TEST(SlidingChains, BarrelVaultQuadsHaveAChainPerInnerCourseAndStaggeredNone) {
  const int n = 8, m = 6;
  const test::QuadGrid grid = test::make_barrel_grid(n, m, 0.5, 1.2);
  const auto& mesh = grid.mesh;
  const auto& c = grid.connectivity;
  const SlidingChainsResult quads = sliding_chains(mesh, c, quad_pattern(mesh, c));
  // Strips: m along x (open end to open end) and n along y (support to
  // support). The courses along x not touching a support are chains.
  EXPECT_EQ(quads.strips, n + m);
  ASSERT_EQ(static_cast<int>(quads.chains.size()), m - 2);
  for (const auto& chain : quads.chains) {
    EXPECT_EQ(static_cast<int>(chain.faces.size()), n);
    EXPECT_EQ(chain.blocks.size(), chain.faces.size());
    EXPECT_TRUE(is_open_edge(mesh, c, chain.first_edge));
    EXPECT_TRUE(is_open_edge(mesh, c, chain.last_edge));
    const int row = chain.faces[0] / n;
    EXPECT_TRUE(row >= 1 && row <= m - 2);
    for (int f : chain.faces) EXPECT_EQ(f / n, row);
  }
  // F parallel to the open edges (along y): the staggered pattern breaks
  // every course.
  const StaggeredPatternResult along_open =
      staggered_pattern(mesh, c, test::constant_edge_field(c, Eigen::Vector3d(0, 1, 0)));
  const SlidingChainsResult staggered = sliding_chains(mesh, c, along_open.pattern);
  EXPECT_EQ(staggered.chains.size(), 0u);
  // The pattern turned by 90 degrees staggers the arches instead and leaves
  // the courses sliding.
  const StaggeredPatternResult across_open =
      staggered_pattern(mesh, c, test::constant_edge_field(c, Eigen::Vector3d(1, 0, 0)));
  const SlidingChainsResult turned = sliding_chains(mesh, c, across_open.pattern);
  EXPECT_EQ(static_cast<int>(turned.chains.size()), m - 2);
  std::printf("sliding chains on a %d x %d barrel vault: quads %zu, staggered %zu, staggered turned 90 deg %zu\n", n,
              m, quads.chains.size(), staggered.chains.size(), turned.chains.size());
}

TEST(SlidingChains, NoOpenEdgeNoChain) {
  // Supported all around: strips end on supports only.
  test::QuadGrid grid = test::make_barrel_grid(5, 5, 1.0, 1.0);
  std::vector<bool> all(grid.mesh.num_vertices(), true);
  grid.mesh = make_quad_surface_mesh(grid.mesh.points, grid.mesh.faces, all, grid.connectivity);
  EXPECT_EQ(sliding_chains(grid.mesh, grid.connectivity, quad_pattern(grid.mesh, grid.connectivity)).chains.size(), 0u);
}

}  // namespace
}  // namespace voussoir
