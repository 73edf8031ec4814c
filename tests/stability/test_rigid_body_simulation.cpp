// The Bullet simulation (core/stability/rigid_body_simulation.h) against the
// rigid-block LP and exact statics: what the LP says stands stays put, what
// it says falls moves, on assemblies on both sides of their limits. Arches
// sag in Bullet by a few % of their thickness before holding: the verdict is
// "falls" past fall_fraction (a quarter) of the thickness.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/blocks/extrude_blocks.h"
#include "core/input_error.h"
#include "core/option_error.h"
#include "core/scene_io.h"
#include "core/stability/block_assembly_generators.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_block_margins.h"
#include "core/stability/rigid_body_simulation.h"

namespace voussoir {
namespace {

RigidBodySimulationResult simulate(const BlockAssembly& assembly, double mu, double seconds = 2) {
  RigidBodySimulationOptions options;
  options.friction = mu;
  options.max_seconds = seconds;
  return simulate_rigid_blocks(assembly, options);
}

TEST(RigidBodySimulation, BoxOnSupportStaysPutAndIsConvex) {
  const BlockAssembly assembly = box_on_support();
  const RigidBodySimulationResult result = simulate(assembly, 0.7);
  EXPECT_TRUE(result.stands);
  EXPECT_TRUE(result.settled);
  EXPECT_EQ(result.moved_blocks, 0);
  EXPECT_LT(result.max_displacement[1], 0.01 * result.thickness);
  for (double excess : result.hull_excess) EXPECT_NEAR(excess, 0, 1e-12);
  // Frames: first at rest, support never moves.
  ASSERT_GE(result.times.size(), 2u);
  EXPECT_EQ(result.displacements.front().norm(), 0);
  EXPECT_EQ(result.max_displacement[0], 0);
}

TEST(RigidBodySimulation, StackOnSlopeSlidesPastTanSlope) {
  const double mu = 0.5;
  const RigidBodySimulationResult holds = simulate(stack_on_slope(std::atan(0.9 * mu), 2), mu);
  EXPECT_TRUE(holds.stands) << "moved " << holds.max_displacement[1];
  EXPECT_EQ(holds.moved_blocks, 0);
  const RigidBodySimulationResult slides = simulate(stack_on_slope(std::atan(1.1 * mu), 2), mu);
  EXPECT_FALSE(slides.stands);
  EXPECT_EQ(slides.moved_blocks, 2);
  // Sliding, not tipping: the blocks travel far but barely turn.
  EXPECT_GT(slides.max_displacement[1], 0.1);
  EXPECT_LT(slides.max_rotation[1], 0.05);
}

TEST(RigidBodySimulation, AgreesWithTheLpOnBothSidesOfTheLimits) {
  struct Case {
    std::string name;
    BlockAssembly assembly;
    double mu;
  };
  const double mu = 0.5;
  std::vector<Case> cases = {
      {"box", box_on_support(), 0.7},
      {"slope 0.9 mu", stack_on_slope(std::atan(0.9 * mu), 2), mu},
      {"slope 1.1 mu", stack_on_slope(std::atan(1.1 * mu), 2), mu},
      {"one block, slope 0.9 x 0.7", stack_on_slope(std::atan(0.9 * 0.7), 1), 0.7},
      {"one block, slope 1.1 x 0.7", stack_on_slope(std::atan(1.1 * 0.7), 1), 0.7},
      {"overhang 3 x 0.85 L/3", overhanging_stack(3, 0.85 / 3), 0.7},
      {"overhang 3 x 1.15 L/3", overhanging_stack(3, 1.15 / 3), 0.7},
      {"overhang 4 x 0.85 L/4", overhanging_stack(4, 0.85 / 4), 0.7},
      {"overhang 4 x 1.15 L/4", overhanging_stack(4, 1.15 / 4), 0.7},
      {"arch 40, t/R 0.13", semicircular_arch(40, 0.13), 0.8},
      {"arch 40, t/R 0.09", semicircular_arch(40, 0.09), 0.8},
  };
  int agree = 0;
  for (const Case& c : cases) {
    RigidBlockOptions lp;
    lp.friction = c.mu;
    lp.find_failing_blocks = false;
    const bool lp_stands = rigid_block_equilibrium(c.assembly, lp).stands;
    const RigidBodySimulationResult sim = simulate(c.assembly, c.mu);
    double largest = 0;
    for (double d : sim.max_displacement) largest = std::max(largest, d);
    std::printf("%-28s LP %-6s simulation %-6s (largest displacement %.2e of thickness %.3g, %d moved, %.2f s)\n",
                c.name.c_str(), lp_stands ? "stands" : "falls", sim.stands ? "stands" : "falls", largest,
                sim.thickness, sim.moved_blocks, sim.simulated_seconds);
    EXPECT_EQ(lp_stands, sim.stands) << c.name;
    agree += lp_stands == sim.stands;
  }
  EXPECT_EQ(agree, static_cast<int>(cases.size()));
}

// Two bent bricks (two planar quads each, folded into a valley z = 0.3 |x|),
// 0.2 thick, the upper one resting in the lower one (a support), in the
// blocks field's layout: row v intrados, row #V + v extrados.
BlockAssembly stacked_bent_bricks() {
  BlockAssembly assembly;
  const int V = 12;
  assembly.points.resize(2 * V, 3);
  for (int brick = 0; brick < 2; ++brick)
    for (int v = 0; v < 6; ++v) {
      const double x = v % 3 - 1.0, y = v / 3, z = 0.3 * std::abs(x) + 0.2 * (brick - 1);
      assembly.points.row(6 * brick + v) << x, y, z;
      assembly.points.row(V + 6 * brick + v) << x, y, z + 0.2;
    }
  for (int brick = 0; brick < 2; ++brick) {
    auto in = [&](int v) { return 6 * brick + v; };
    auto out = [&](int v) { return V + 6 * brick + v; };
    BlockAssembly::Block block;
    block.faces = {{out(0), out(1), out(4), out(3)}, {out(1), out(2), out(5), out(4)},
                   {in(3), in(4), in(1), in(0)},     {in(4), in(5), in(2), in(1)}};
    for (auto [u, v] : {std::pair{0, 1}, {1, 2}, {2, 5}, {5, 4}, {4, 3}, {3, 0}})
      block.faces.push_back({in(u), in(v), out(v), out(u)});
    polyhedron_volume_centroid(assembly.points, block.faces, block.volume, block.centroid);
    block.mass = 2000 * block.volume;
    block.support = brick == 0;
    assembly.blocks.push_back(block);
  }
  assembly.interfaces.push_back({0, 1, {V + 0, V + 1, V + 2, V + 5, V + 4, V + 3}});
  assembly.thickness = 0.2;
  return assembly;
}

TEST(RigidBodySimulation, NonConvexBlocksAreExactCompounds) {
  const BlockAssembly bricks = stacked_bent_bricks();
  RigidBodySimulationOptions options;
  options.max_seconds = 1;
  const RigidBodySimulationResult exact = simulate_rigid_blocks(bricks, options);
  EXPECT_GT(exact.hull_excess[1], 0.1);
  EXPECT_EQ(exact.compound_blocks, 2);
  EXPECT_LT(exact.max_piece_volume_error, 1e-12);
  EXPECT_TRUE(exact.stands);
  EXPECT_EQ(exact.moved_blocks, 0);
  // As single hulls, the lower brick's hull fills its valley: the upper
  // brick starts inside it and is thrown off.
  options.convex_tolerance = 1e9;
  const RigidBodySimulationResult hulls = simulate_rigid_blocks(bricks, options);
  EXPECT_EQ(hulls.compound_blocks, 0);
  EXPECT_FALSE(hulls.stands);
}

// A sideways push on a box, in the LP's terms: the load margin's factor
// (mu W / |P|, sliding) times 0.8 holds, times 1.2 slides the box off.
TEST(RigidBodySimulation, PointLoadSlidesABoxPastTheLpFactor) {
  const BlockAssembly assembly = box_on_support();
  const double mu = 0.5, weight = assembly.blocks[1].mass * 9.81;
  PointLoad load;
  load.block = 1;
  load.force = Eigen::Vector3d(weight, 0, 0);
  RigidBlockOptions lp;
  lp.friction = mu;
  const LoadMarginResult margin = load_margin(precompute_rigid_blocks(assembly), load, lp);
  ASSERT_EQ(margin.status, "bounded");
  EXPECT_NEAR(margin.factor, mu, 1e-6);
  RigidBodySimulationOptions options;
  options.friction = mu;
  options.max_seconds = 1;
  options.load = load;
  options.load_factor = 0.8 * margin.factor;
  const RigidBodySimulationResult holds = simulate_rigid_blocks(assembly, options);
  EXPECT_TRUE(holds.stands) << holds.largest_displacement;
  EXPECT_EQ(holds.moved_blocks, 0);
  options.load_factor = 1.2 * margin.factor;
  const RigidBodySimulationResult slides = simulate_rigid_blocks(assembly, options);
  EXPECT_FALSE(slides.stands);
  // Sliding along the push at (1.2 - 1) mu g: x = a t^2 / 2 over 1 s.
  EXPECT_GT(slides.largest_displacement, 0.5 * 0.2 * mu * 9.81 * 0.5);
  EXPECT_LT(slides.max_rotation[1], 0.05);
}

// Issue 14: the README's Teaser cut (241 blocks; tests/data/blocks_teaser.json,
// its blocks field as `form-diagram`, `bestfit`, `blocks --thickness 0.07`
// wrote it at 919107b), which the LP shows standing at mu 0.7 (least mu
// 0.016), stands under the defaults. With Bullet's split-impulse threshold
// (split_impulse_depth < 0: penetrations shallower than 16 % of the thickness
// corrected by a velocity bias that stays in the motion) it held at 0.12 t
// until 0.93 s, then blocks dropped out (2.04 t at 1.25 s, 3.7 t at 1.5 s);
// with every depth by split impulse it holds at 0.12 t (docs/stability.md,
// "Split impulse for every depth"). About a minute of CPU: 1,250 steps of
// 241 blocks, 236 of them compounds.
TEST(RigidBodySimulation, UnloadedTeaserStandsPastWhereTheVelocityBiasDroppedIt) {
  const Scene scene = read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/blocks_teaser.json");
  ASSERT_TRUE(scene.blocks.has_value());
  ASSERT_EQ(scene.blocks->blocks.size(), 241u);
  RigidBodySimulationOptions options;
  EXPECT_EQ(options.split_impulse_depth, 0);
  options.max_seconds = 1.25;
  options.settle_seconds = 1e9;  // past 1.2 s, even if it comes to rest before
  const RigidBodySimulationResult result = simulate_rigid_blocks(*scene.blocks, options, "blocks_teaser.json");
  EXPECT_GT(result.compound_blocks, 200);
  EXPECT_TRUE(result.stands) << "largest displacement " << result.largest_displacement / result.thickness << " t";
  EXPECT_LT(result.largest_displacement, 0.2 * result.thickness);
}

// The contact cache (contact_cache.h): a box at rest keeps its contacts and
// skips nearly every narrow phase; a sliding stack runs it as it moves, and
// slides as far as without the cache (a = g (sin - mu cos) whichever block
// slides).
TEST(RigidBodySimulation, ContactCacheSkipsRestingPairsOnly) {
  RigidBodySimulationOptions options;
  options.max_seconds = 1;
  options.settle_seconds = 1e9;
  options.contact_cache_fraction = 1e-3;
  const RigidBodySimulationResult resting = simulate_rigid_blocks(box_on_support(), options);
  EXPECT_TRUE(resting.stands);
  EXPECT_EQ(resting.contact_points, 4);
  EXPECT_GT(resting.narrow_phase_reuses, 0.95 * resting.steps);
  EXPECT_LT(resting.narrow_phase_runs, 0.05 * resting.steps);
  const double mu = 0.5;
  options.friction = mu;
  const BlockAssembly slope = stack_on_slope(std::atan(1.1 * mu), 2);
  const RigidBodySimulationResult cached = simulate_rigid_blocks(slope, options);
  options.contact_cache_fraction = 0;
  const RigidBodySimulationResult every_step = simulate_rigid_blocks(slope, options);
  EXPECT_EQ(every_step.narrow_phase_runs + every_step.narrow_phase_reuses, 0);
  EXPECT_GT(cached.narrow_phase_runs, 0.5 * cached.steps);
  EXPECT_FALSE(cached.stands);
  EXPECT_FALSE(every_step.stands);
  EXPECT_NEAR(cached.largest_displacement, every_step.largest_displacement, 0.05 * every_step.largest_displacement);
}

// The floor slab (the default) pairs only with what comes near it; Bullet's
// infinite plane pairs with every free body, whose empty manifolds change the
// order of the solver's rows.
TEST(RigidBodySimulation, FloorSlabPairsOnlyWithWhatComesNearIt) {
  RigidBodySimulationOptions options;
  options.max_seconds = 0.1;
  const RigidBodySimulationResult slab = simulate_rigid_blocks(box_on_support(), options);
  options.floor_slab = false;
  const RigidBodySimulationResult plane = simulate_rigid_blocks(box_on_support(), options);
  EXPECT_EQ(slab.overlapping_pairs, 1);  // the box and its support
  EXPECT_EQ(plane.overlapping_pairs, 2);  // and the plane
  EXPECT_TRUE(slab.stands);
  EXPECT_EQ(slab.contact_points, plane.contact_points);
}

// Bullet's profile zones (bullet_step_profile.h): recorded only on request,
// each within the step that contains it.
TEST(RigidBodySimulation, StepProfileZonesLieWithinTheStep) {
  RigidBodySimulationOptions options;
  options.max_seconds = 0.1;
  EXPECT_TRUE(simulate_rigid_blocks(box_on_support(), options).step_profile.empty());
  options.profile_steps = true;
  const RigidBodySimulationResult result = simulate_rigid_blocks(box_on_support(), options);
  double step = -1;
  for (const auto& [zone, seconds] : result.step_profile)
    if (zone == "internalSingleStepSimulation") step = seconds;
  ASSERT_GT(step, 0);
  for (const char* zone : {"performDiscreteCollisionDetection", "dispatchAllCollisionPairs", "solveConstraints"}) {
    bool found = false;
    for (const auto& [name, seconds] : result.step_profile)
      if (name == zone) {
        found = true;
        EXPECT_LE(seconds, step) << name;
        EXPECT_GE(seconds, 0) << name;
      }
    EXPECT_TRUE(found) << zone;
  }
  EXPECT_LE(step, result.cpu_seconds + 1e-6);  // this thread's share of the process's CPU time
}

// A gravity ramp holds the settle test back until the full weight acts.
TEST(RigidBodySimulation, LoadRampDelaysTheSettleTest) {
  RigidBodySimulationOptions options;
  options.load_ramp_seconds = 0.3;
  const RigidBodySimulationResult result = simulate_rigid_blocks(box_on_support(), options);
  EXPECT_TRUE(result.settled);
  EXPECT_TRUE(result.stands);
  EXPECT_GE(result.simulated_seconds, options.load_ramp_seconds + options.settle_seconds - 1.5 * options.time_step);
}

TEST(RigidBodySimulation, RejectsBadInput) {
  EXPECT_THROW(simulate(box_on_support(), 0), InputError);
  EXPECT_THROW(simulate(BlockAssembly{}, 0.7), InputError);
  RigidBodySimulationOptions options;
  options.load = PointLoad{0, Eigen::Vector3d(1, 0, 0)};
  EXPECT_THROW(simulate_rigid_blocks(box_on_support(), options), InputError);  // a support
  options.load = PointLoad{2, Eigen::Vector3d(1, 0, 0)};
  EXPECT_THROW(simulate_rigid_blocks(box_on_support(), options), InputError);  // no such block
  options.load = PointLoad{1, Eigen::Vector3d::Zero()};
  EXPECT_THROW(simulate_rigid_blocks(box_on_support(), options), InputError);
}

// Every option outside its range is refused before any step, naming the
// option and the range ("outside its range" for the numbers and counts).
TEST(RigidBodySimulation, OptionsOutOfRangeNameTheOption) {
  struct Bad {
    const char* element;
    void (*set)(RigidBodySimulationOptions&);
  };
  const Bad cases[] = {
      {"seconds", [](RigidBodySimulationOptions& o) { o.max_seconds = 0; }},
      {"seconds", [](RigidBodySimulationOptions& o) { o.max_seconds = std::nan(""); }},
      {"time step", [](RigidBodySimulationOptions& o) { o.time_step = -1e-3; }},
      {"time step", [](RigidBodySimulationOptions& o) { o.time_step = 4; }},
      {"time step", [](RigidBodySimulationOptions& o) { o.time_step = 1e-12; }},
      {"start_time_step", [](RigidBodySimulationOptions& o) { o.start_time_step = -1; }},
      {"start_seconds", [](RigidBodySimulationOptions& o) { o.start_seconds = -1; }},
      {"load_ramp_seconds", [](RigidBodySimulationOptions& o) { o.load_ramp_seconds = -0.5; }},
      {"gravity", [](RigidBodySimulationOptions& o) { o.gravity = -9.81; }},
      {"solver_iterations", [](RigidBodySimulationOptions& o) { o.solver_iterations = -1; }},
      {"solver_iterations", [](RigidBodySimulationOptions& o) { o.solver_iterations = 0; }},
      {"solver_residual_fraction", [](RigidBodySimulationOptions& o) { o.solver_residual_fraction = -1; }},
      {"settle_seconds", [](RigidBodySimulationOptions& o) { o.settle_seconds = -1; }},
      {"frames_per_second", [](RigidBodySimulationOptions& o) { o.frames_per_second = 0; }},
      {"margin_fraction", [](RigidBodySimulationOptions& o) { o.margin_fraction = -0.01; }},
      {"multipoint_iterations", [](RigidBodySimulationOptions& o) { o.multipoint_iterations = -3; }},
      {"world_thickness", [](RigidBodySimulationOptions& o) { o.world_thickness = -0.25; }},
      {"warmstarting_factor", [](RigidBodySimulationOptions& o) { o.warmstarting_factor = 1.5; }},
      {"contact_cache_fraction", [](RigidBodySimulationOptions& o) { o.contact_cache_fraction = -1; }},
      {"split_impulse_depth", [](RigidBodySimulationOptions& o) { o.split_impulse_depth = std::nan(""); }},
      {"erp", [](RigidBodySimulationOptions& o) { o.erp = -0.2; }},
      {"over_relaxation", [](RigidBodySimulationOptions& o) { o.over_relaxation = 2; }},
  };
  for (const Bad& bad : cases) {
    RigidBodySimulationOptions options;
    bad.set(options);
    try {
      simulate_rigid_blocks(box_on_support(), options, "box.json");
      ADD_FAILURE() << bad.element << ": accepted";
    } catch (const OptionError& error) {
      EXPECT_EQ(error.element(), bad.element) << error.what();
      EXPECT_EQ(error.source(), "options") << error.what();
    }
  }
  BlockAssembly negative = box_on_support();
  negative.thickness = -1;
  try {
    simulate_rigid_blocks(negative, {}, "box.json");
    ADD_FAILURE() << "a negative thickness was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "box.json");
    EXPECT_EQ(error.element(), "blocks.thickness");
  }
}

}  // namespace
}  // namespace voussoir
