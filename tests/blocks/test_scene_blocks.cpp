#include "core/blocks/scene_blocks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/input_error.h"
#include "core/scene_equilibrium.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

const char* kExample = VOUSSOIR_SOURCE_DIR "/examples/blocks/barrel_vault.json";

Scene example() { return read_scene(kExample); }

// The barrel vault of scripts/make-blocks-examples.py, solved here: n x m
// quads of spacing h, supported along y = 0 and y = m h, loads h^2 (unit
// density over the plan cells), arch force densities 1.25: every arch the
// parabola of rise (m h)^2 / 10.
Scene barrel_scene(int n, int m, double h = 0.25) {
  Scene scene;
  auto vertex = [&](int i, int j) { return i + (n + 1) * j; };
  scene.vertices.resize((n + 1) * (m + 1), 3);
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) scene.vertices.row(vertex(i, j)) << h * i, h * j, 0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i)
      scene.faces.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
  std::vector<std::array<int, 2>> edges;
  std::vector<double> q;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i) edges.push_back({vertex(i, j), vertex(i + 1, j)}), q.push_back(0.5);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i <= n; ++i) edges.push_back({vertex(i, j), vertex(i, j + 1)}), q.push_back(1.25);
  scene.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  scene.force_densities.resize(static_cast<Eigen::Index>(edges.size()));
  for (size_t e = 0; e < edges.size(); ++e) {
    scene.edges.row(static_cast<Eigen::Index>(e)) << edges[e][0], edges[e][1];
    scene.force_densities[static_cast<Eigen::Index>(e)] = q[e];
  }
  scene.edges_from_file = true;
  for (int i = 0; i <= n; ++i) scene.supports.push_back(vertex(i, 0)), scene.supports.push_back(vertex(i, m));
  scene.loads = Eigen::VectorXd::Constant(scene.num_vertices(), h * h);
  solve_scene_equilibrium(scene, "barrel");
  return scene;
}

void expect_valid(const SceneBlocksResult& result, const Scene& scene) {
  const BlockValidation& v = result.validation;
  EXPECT_TRUE(v.valid) << v.first_problem;
  EXPECT_EQ(v.non_manifold_blocks, 0);
  EXPECT_EQ(v.non_positive_volume_blocks, 0);
  EXPECT_EQ(v.self_intersecting_blocks, 0);
  EXPECT_EQ(v.unmatched_interfaces, 0);
  EXPECT_NEAR(v.volume_ratio, 1.0, 0.01);
  ASSERT_TRUE(scene.blocks.has_value());
  EXPECT_EQ(static_cast<int>(scene.blocks->blocks.size()), v.num_blocks);
  for (const auto& block : scene.blocks->blocks) EXPECT_GT(block.volume, 0);
}

TEST(SceneBlocks, ExampleBarrelVaultStaggeredHasNoSlidingChainsAndQuadsDo) {
  Scene staggered_scene = example(), quads_scene = example();
  SceneBlocksOptions options;
  options.quads = BlockQuadSource::FormDiagram;
  options.thickness = 0.2;
  options.density = 2.4;
  const SceneBlocksResult staggered = blocks_scene(staggered_scene, options, kExample);
  options.pattern = BlockPatternKind::Quads;
  const SceneBlocksResult quads = blocks_scene(quads_scene, options, kExample);
  expect_valid(staggered, staggered_scene);
  expect_valid(quads, quads_scene);
  EXPECT_EQ(staggered.sliding_chains, 0);
  EXPECT_EQ(quads.sliding_chains, 16 - 2);  // the inner courses of the 24 x 16 grid
  EXPECT_EQ(staggered.staggered.conflicts, 0);
  EXPECT_LT(staggered.validation.num_blocks, quads.validation.num_blocks);
  std::printf("barrel_vault.json: staggered #B %d, sliding chains %d; quads #B %d, sliding chains %d\n",
              staggered.validation.num_blocks, staggered.sliding_chains, quads.validation.num_blocks,
              quads.sliding_chains);
  for (const auto* r : {&staggered, &quads})
    std::printf("  volume min %.5f max %.5f total %.5f shell %.5f ratio %.6f, mass %.4f, max non-planarity %.3g, "
                "T_tess %.4f s\n",
                r->validation.min_volume, r->validation.max_volume, r->validation.total_volume,
                r->validation.shell_volume, r->validation.volume_ratio, r->validation.total_mass,
                r->validation.max_interface_nonplanarity, r->seconds_tessellation);
}

TEST(SceneBlocks, ExampleIsTheSolvedBarrelVault) {
  const Scene file = example(), solved = barrel_scene(24, 16);
  ASSERT_EQ(file.num_vertices(), solved.num_vertices());
  EXPECT_LT((file.vertices - solved.vertices).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(file.vertices.col(2).maxCoeff(), 1.6, 1e-9);  // the parabola's rise
}

TEST(SceneBlocks, BlocksRoundTripThroughTheSceneFile) {
  Scene scene = barrel_scene(12, 8);
  SceneBlocksOptions options;
  options.quads = BlockQuadSource::FormDiagram;
  options.thickness = 0.15;
  blocks_scene(scene, options, "barrel");
  const Scene back = parse_scene(scene_to_json_text(scene), "round trip");
  ASSERT_TRUE(back.blocks.has_value());
  const BlockAssembly &a = *scene.blocks, &b = *back.blocks;
  EXPECT_EQ(a.points, b.points);
  ASSERT_EQ(a.blocks.size(), b.blocks.size());
  for (size_t k = 0; k < a.blocks.size(); ++k) {
    EXPECT_EQ(a.blocks[k].faces, b.blocks[k].faces);
    EXPECT_EQ(a.blocks[k].cells, b.blocks[k].cells);
    EXPECT_EQ(a.blocks[k].support, b.blocks[k].support);
    EXPECT_DOUBLE_EQ(a.blocks[k].volume, b.blocks[k].volume);
  }
  ASSERT_EQ(a.interfaces.size(), b.interfaces.size());
  for (size_t k = 0; k < a.interfaces.size(); ++k) EXPECT_EQ(a.interfaces[k].polygon, b.interfaces[k].polygon);
  EXPECT_EQ(b.pattern, "staggered");
}

TEST(SceneBlocks, BlockSizeSplitsTheFormDiagramQuads) {
  Scene coarse = barrel_scene(12, 8), fine = coarse;
  SceneBlocksOptions options;
  options.quads = BlockQuadSource::FormDiagram;
  options.thickness = 0.15;
  const SceneBlocksResult one = blocks_scene(coarse, options, "barrel");
  options.block_size = 0.125;  // half the spacing: every quad in 2 x 2
  const SceneBlocksResult two = blocks_scene(fine, options, "barrel");
  EXPECT_EQ(two.quad_faces, 4 * one.quad_faces);
  expect_valid(two, fine);
  EXPECT_EQ(two.sliding_chains, 0);
  // Same surface (the fan triangulation is the same plane per quad here):
  // the same shell volume.
  EXPECT_NEAR(two.validation.shell_volume, one.validation.shell_volume, 1e-3 * one.validation.shell_volume);
}

TEST(SceneBlocks, CallerSuppliedSourceAndField) {
  Scene scene = barrel_scene(12, 8);
  SceneBlocksOptions options;
  options.quads = BlockQuadSource::FormDiagram;
  options.thickness = 0.15;
  int calls = 0;
  options.quad_source = [&](const Scene& s, double) {
    ++calls;
    return form_diagram_quads(s, 0);
  };
  // F across the open edges: the arches get staggered, the courses slide.
  options.field = [](const Eigen::Vector2d&) { return Eigen::Vector2d(1, 0); };
  const SceneBlocksResult result = blocks_scene(scene, options, "barrel");
  EXPECT_EQ(calls, 1);
  expect_valid(result, scene);
  EXPECT_EQ(result.sliding_chains, 8 - 2);
}

TEST(SceneBlocks, BadInputNamesTheFix) {
  Scene flat = barrel_scene(8, 8);
  flat.vertices.col(2).setZero();
  SceneBlocksOptions options;
  options.quads = BlockQuadSource::FormDiagram;
  try {
    blocks_scene(flat, options, "flat.json");
    FAIL() << "a flat scene was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(error.fix().find("bestfit"), std::string::npos);
    EXPECT_FALSE(flat.blocks.has_value());
  }
  Scene scene = barrel_scene(8, 8);
  options.thickness = 0;
  EXPECT_THROW(blocks_scene(scene, options, "barrel"), InputError);
  EXPECT_FALSE(scene.blocks.has_value());
  EXPECT_THROW(parse_block_pattern("hexagons", "barrel"), InputError);
}

TEST(SceneBlocks, PatternNamesRoundTrip) {
  for (const BlockPatternKind pattern : {BlockPatternKind::Staggered, BlockPatternKind::Quads})
    EXPECT_EQ(parse_block_pattern(to_string(pattern), "test"), pattern);
  try {
    parse_block_pattern("hexagons", "barrel.json");
    FAIL() << "an unknown pattern was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "barrel.json");
    EXPECT_EQ(error.element(), "--pattern");
  }
}

TEST(SceneBlocks, TooThickSaysTheLargestThicknessThatWorks) {
  Scene scene = barrel_scene(12, 8);  // rise 0.4 over width 2: crown radius 1.25
  SceneBlocksOptions options;
  options.quads = BlockQuadSource::FormDiagram;
  options.thickness = 3.0;
  double largest = 0;
  try {
    blocks_scene(scene, options, "barrel");
    FAIL() << "thickness 3 was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "--thickness");
    const std::string fix = error.fix();
    const size_t at = fix.find("<= ");
    ASSERT_NE(at, std::string::npos) << fix;
    largest = std::stod(fix.substr(at + 3));
    std::printf("thickness 3 refused: %s\n", error.what());
  }
  EXPECT_FALSE(scene.blocks.has_value());
  ASSERT_GT(largest, 0);
  EXPECT_LT(largest, 3.0);
  options.thickness = largest;
  expect_valid(blocks_scene(scene, options, "barrel"), scene);
  Scene again = barrel_scene(12, 8);
  options.thickness = largest * 1.01 + 2e-3 * 3.0;
  EXPECT_THROW(blocks_scene(again, options, "barrel"), InputError);
}

// The default example is a triangulated square vault (from-weights): not
// quad-dominant, so the blocks need the scene's `quad_mesh`, here a plan grid
// over its square supported on the boundary.
TEST(SceneBlocks, QuadMeshFromTheSceneIsLiftedOntoTheSurface) {
  const std::string path = VOUSSOIR_SOURCE_DIR "/examples/square_vault.json";
  Scene scene = read_scene(path);
  SceneBlocksOptions options;
  options.quads = BlockQuadSource::FormDiagram;
  options.thickness = 0.05;
  EXPECT_THROW(blocks_scene(scene, options, path), InputError);
  const int n = 20;
  PlanQuadMesh grid;
  grid.points.resize((n + 1) * (n + 1), 2);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      grid.points.row(i + (n + 1) * j) << -1 + 2.0 * i / n, -1 + 2.0 * j / n;
      if (i == 0 || j == 0 || i == n || j == n) grid.supports.push_back(i + (n + 1) * j);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      grid.faces.push_back({i + (n + 1) * j, i + 1 + (n + 1) * j, i + 1 + (n + 1) * (j + 1), i + (n + 1) * (j + 1)});
  scene.quad_mesh = grid;
  // Through the file, as a user would give it.
  Scene with_grid = parse_scene(scene_to_json_text(scene), path);
  ASSERT_TRUE(with_grid.quad_mesh.has_value());
  EXPECT_EQ(with_grid.quad_mesh->faces, grid.faces);
  const SceneBlocksResult result = blocks_scene(with_grid, options, path);
  EXPECT_EQ(result.quad_faces, n * n);
  expect_valid(result, with_grid);
  EXPECT_EQ(result.sliding_chains, 0);  // supported all round: nothing to slide off
  std::printf("square_vault.json with a %d x %d quad_mesh: %d blocks, volume ratio %.5f\n", n, n,
              result.validation.num_blocks, result.validation.volume_ratio);
  // A 2 x 2 grid folds sharply at the crown: its offsets, scaled to keep the
  // thickness across the faces, still add up to the shell. With the heights
  // doubled its faces turn by more than 120 degrees around the crown, where
  // the scale is capped, and the blocks miss the shell volume by more than
  // 1 %: refused with the fix.
  Scene coarse = with_grid;
  coarse.blocks.reset();
  options.block_size = 0;
  PlanQuadMesh four;
  four.points.resize(9, 2);
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) four.points.row(i + 3 * j) << -1 + i, -1 + j;
  four.faces = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}};
  four.supports = {0, 1, 2, 3, 5, 6, 7, 8};
  coarse.quad_mesh = four;
  Scene steep = coarse;
  EXPECT_NEAR(blocks_scene(coarse, options, path).validation.volume_ratio, 1.0, 0.01);
  steep.vertices.col(2) *= 2;
  try {
    blocks_scene(steep, options, path);
    ADD_FAILURE() << "a 2 x 2 quad mesh of a steep vault was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(error.fix().find("finer quad mesh"), std::string::npos) << error.what();
  }
  // The grid's centre vertex lies on the surface: its intrados and extrados
  // points straddle the lifted height.
  const int centre = n / 2 + (n + 1) * (n / 2);
  const Eigen::MatrixX3d lifted = lift_onto_surface(with_grid, grid.points.row(centre), path);
  const Eigen::Vector3d mid = 0.5 * (with_grid.blocks->points.row(centre) +
                                     with_grid.blocks->points.row((n + 1) * (n + 1) + centre)).transpose();
  EXPECT_NEAR((mid - lifted.row(0).transpose()).norm(), 0.0, 1e-12);
  EXPECT_GT(lifted(0, 2), 0.5);
  // A Q point outside the plan domain is refused.
  with_grid.quad_mesh->points(1, 1) = -1.5;
  with_grid.blocks.reset();
  EXPECT_THROW(blocks_scene(with_grid, options, path), InputError);
  EXPECT_FALSE(with_grid.blocks.has_value());
}

// Five quads around a centre (a valence-5 singularity of Q), each split into
// 4 x 4 by --block-size, on a dome; supported on the rim where y < 0.
TEST(SceneBlocks, SingularQuadMeshGivesValidBlocksAndCountsItsConflicts) {
  Scene scene;
  const int k = 5;
  scene.vertices.resize(1 + 2 * k, 3);
  scene.vertices.row(0) << 0, 0, 1;
  for (int s = 0; s < 2 * k; ++s) {
    const double angle = M_PI * s / k, radius = s % 2 ? 2.0 : 1.6;
    const double x = radius * std::cos(angle), y = radius * std::sin(angle);
    scene.vertices.row(1 + s) << x, y, 1 - 0.2 * (x * x + y * y);
    if (y < 0) scene.supports.push_back(1 + s);
  }
  for (int q = 0; q < k; ++q) scene.faces.push_back({0, 1 + 2 * q, 2 + 2 * q, 1 + (2 * q + 2) % (2 * k)});
  SceneBlocksOptions options;
  options.quads = BlockQuadSource::FormDiagram;
  options.thickness = 0.05;
  options.block_size = 0.3;
  const SceneBlocksResult result = blocks_scene(scene, options, "fan");
  EXPECT_EQ(result.quad_faces, k * 16);
  expect_valid(result, scene);
  EXPECT_GT(result.staggered.removed_edges, 0);
  for (const auto& [a, b] : result.staggered.graph_edges)
    EXPECT_FALSE(result.staggered.pattern.removed[a] && result.staggered.pattern.removed[b]);
  std::printf("valence-5 fan: %d quads -> %d blocks, conflicts %d, kept for conflict %d, kept for shape %d, "
              "sliding chains %d\n",
              result.quad_faces, result.validation.num_blocks, result.staggered.conflicts,
              result.staggered.kept_for_conflict, result.staggered.kept_for_shape, result.sliding_chains);
}

}  // namespace
}  // namespace voussoir
