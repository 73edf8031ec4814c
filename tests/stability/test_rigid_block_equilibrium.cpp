// The rigid-block LP (core/stability/rigid_block_equilibrium.h, _margins.h)
// against exact statics: a box carries exactly its weight, a stack on a slope
// slides at mu = tan(slope), an overhanging stack tips at shift = L / n, and a
// semicircular arch needs t/R = 0.1075 (Milankovitch 1907, Heyman 1969).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "core/input_error.h"
#include "core/stability/block_assembly_checks.h"
#include "core/stability/block_assembly_generators.h"
#include "core/stability/block_geometry.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_block_margins.h"

namespace voussoir {
namespace {

bool stands(const BlockAssembly& assembly, double mu) {
  RigidBlockOptions options;
  options.friction = mu;
  options.find_failing_blocks = false;
  return rigid_block_equilibrium(assembly, options).stands;
}

TEST(RigidBlockEquilibrium, BoxCarriesExactlyItsWeightThroughItsCentroid) {
  const BlockAssembly assembly = box_on_support(1.0, 0.8, 0.5, 2000);
  const RigidBlockResult result = rigid_block_equilibrium(assembly);
  ASSERT_TRUE(result.stands);
  EXPECT_EQ(result.equations, 6);
  EXPECT_LT(result.max_relative_residual, 1e-9);
  const double weight = assembly.blocks[1].mass * 9.81;
  ASSERT_EQ(result.interfaces.size(), 1u);
  const InterfaceForces& f = result.interfaces[0];
  EXPECT_NEAR(result.total_normal_force, weight, 1e-9 * weight);
  EXPECT_NEAR(f.resultant.z(), weight, 1e-9 * weight);
  EXPECT_NEAR(f.resultant.head<2>().norm(), 0, 1e-9 * weight);
  // No moment about the centroid: the centre of pressure is under it.
  EXPECT_NEAR(f.point.x(), assembly.blocks[1].centroid.x(), 1e-9);
  EXPECT_NEAR(f.point.y(), assembly.blocks[1].centroid.y(), 1e-9);
  EXPECT_GE(f.corner_forces.col(0).minCoeff(), -1e-9 * weight);
}

TEST(RigidBlockEquilibrium, StackOnSlopeSlidesExactlyPastTanSlope) {
  const double mu = 0.5, slope = std::atan(mu);
  for (double factor : {0.999, 1.001}) {
    const BlockAssembly assembly = stack_on_slope(std::atan(factor * mu), 2);
    EXPECT_EQ(stands(assembly, mu), factor < 1) << "tan(slope) = " << factor << " mu";
  }
  const BlockAssembly assembly = stack_on_slope(slope * 1.05, 2);
  RigidBlockOptions options;
  options.friction = mu;
  const RigidBlockResult result = rigid_block_equilibrium(assembly, options);
  EXPECT_FALSE(result.stands);
  // The relaxed LP blames the free blocks (1, 2), never the support.
  ASSERT_FALSE(result.failing_blocks.empty());
  for (int b : result.failing_blocks) EXPECT_NE(b, 0);
  EXPECT_GT(result.total_slack, 0);
  EXPECT_EQ(result.block_slack[0], 0);
}

TEST(RigidBlockEquilibrium, SmallestFrictionIsTanSlope) {
  for (double degrees : {10.0, 25.0, 35.0}) {
    const double slope = degrees * M_PI / 180;
    const RigidBlockSystem system = precompute_rigid_blocks(stack_on_slope(slope, 2));
    FrictionMarginOptions margin;
    margin.tolerance = 1e-6;
    const FrictionMarginResult result = smallest_friction(system, {}, margin);
    ASSERT_TRUE(result.stands);
    EXPECT_NEAR(result.friction, std::tan(slope), 2e-6) << degrees << " degrees";
    EXPECT_LT(result.failing_friction, std::tan(slope));
  }
}

// The two pyramids bracket Coulomb's cone: a horizontal load at 45 degrees
// to the interface frame slides the box at sqrt(2) mu W (the square pyramid
// |f_t1|, |f_t2| <= mu f_n) and at mu W / sqrt(2) (inscribed, |f_t1| + |f_t2|
// <= mu f_n); along t1 both are exact, and the slope's least mu is tan(slope).
TEST(RigidBlockEquilibrium, InscribedPyramidBracketsTheCone) {
  const BlockAssembly box = box_on_support(1.0, 1.0, 0.5, 2000);
  const RigidBlockSystem system = precompute_rigid_blocks(box);
  const double weight = box.blocks[1].mass * 9.81, mu = 0.5;
  PointLoad load;
  load.block = 1;
  load.force = weight * Eigen::Vector3d(1, 1, 0).normalized();
  RigidBlockOptions options;
  options.friction = mu;
  EXPECT_NEAR(load_margin(system, load, options).factor, std::sqrt(2.0) * mu, 1e-8);
  options.inscribed_pyramid = true;
  EXPECT_NEAR(load_margin(system, load, options).factor, mu / std::sqrt(2.0), 1e-8);
  load.force = {weight, 0, 0};
  EXPECT_NEAR(load_margin(system, load, options).factor, mu, 1e-8);
  const double slope = 25 * M_PI / 180;
  FrictionMarginOptions margin;
  margin.tolerance = 1e-6;
  const FrictionMarginResult result = smallest_friction(precompute_rigid_blocks(stack_on_slope(slope, 2)), options, margin);
  ASSERT_TRUE(result.stands);
  EXPECT_NEAR(result.friction, std::tan(slope), 2e-6);
}

// A failing probe's dual certificate only skips LPs whose verdict it proves:
// the bisection ends on the same dyadic mu with no more LPs.
TEST(RigidBlockEquilibrium, FrictionCertificatesKeepTheBisectionsAnswer) {
  for (const BlockAssembly& assembly : {stack_on_slope(25 * M_PI / 180, 2), semicircular_arch(20, 0.2),
                                        staggered_barrel_vault(3, 10)}) {
    const RigidBlockSystem system = precompute_rigid_blocks(assembly);
    FrictionMarginOptions margin;
    margin.certificates = false;
    const FrictionMarginResult plain = smallest_friction(system, {}, margin);
    margin.certificates = true;
    const FrictionMarginResult certified = smallest_friction(system, {}, margin);
    ASSERT_TRUE(plain.stands);
    ASSERT_TRUE(certified.stands);
    EXPECT_EQ(certified.friction, plain.friction);
    EXPECT_EQ(certified.failing_friction, plain.failing_friction);
    EXPECT_LE(certified.lp_solves, plain.lp_solves);
  }
}

TEST(RigidBlockEquilibrium, OverhangingStackTipsPastLengthOverCount) {
  for (int count : {2, 3, 5})
    for (double factor : {0.98, 1.02}) {
      const BlockAssembly assembly = overhanging_stack(count, factor * 1.0 / count);
      EXPECT_EQ(stands(assembly, 0.7), factor < 1) << count << " blocks, shift " << factor << " L/n";
    }
}

TEST(RigidBlockEquilibrium, LoadMarginIsSlidingOrLifting) {
  const BlockAssembly assembly = box_on_support(1.0, 1.0, 0.5, 2000);
  const RigidBlockSystem system = precompute_rigid_blocks(assembly);
  const double weight = assembly.blocks[1].mass * 9.81;
  PointLoad load;
  load.block = 1;
  load.force = {weight, 0, 0};  // sliding at mu W (tipping would need 2 W)
  RigidBlockOptions options;
  options.friction = 0.7;
  LoadMarginResult result = load_margin(system, load, options);
  EXPECT_EQ(result.status, "bounded");
  EXPECT_NEAR(result.factor, 0.7, 1e-9);
  options.friction = 5;  // now it tips about the bottom edge: P 0.25 = W 0.5
  EXPECT_NEAR(load_margin(system, load, options).factor, 2.0, 1e-9);
  load.force = {0, 0, weight};  // lifted off at its weight
  EXPECT_NEAR(load_margin(system, load, options).factor, 1.0, 1e-9);
  load.force = {0, 0, -weight};  // pressed down: no limit
  EXPECT_EQ(load_margin(system, load, options).status, "unbounded");
  load.force = {0, 0, weight};
  load.at_centroid = false;  // lifting at the box's edge: it pivots about the opposite edge
  load.point = {0.5, 0, 0.25};
  EXPECT_NEAR(load_margin(system, load, options).factor, 0.5, 1e-9);
  load.block = 0;
  EXPECT_THROW(load_margin(system, load, options), InputError);
}

// Bisection on t/R: the least thickness of a semicircular arch.
double least_arch_thickness(int voussoirs) {
  double lo = 0.08, hi = 0.14;
  EXPECT_FALSE(stands(semicircular_arch(voussoirs, lo), 100));
  EXPECT_TRUE(stands(semicircular_arch(voussoirs, hi), 100));
  while (hi - lo > 1e-4) {
    const double mid = (lo + hi) / 2;
    (stands(semicircular_arch(voussoirs, mid), 100) ? hi : lo) = mid;
  }
  return hi;
}

TEST(RigidBlockEquilibrium, SemicircularArchNeedsMilankovitchThickness) {
  for (int voussoirs : {40, 100}) {
    const double t = least_arch_thickness(voussoirs);
    EXPECT_NEAR(t, 0.1075, 0.02 * 0.1075) << voussoirs << " voussoirs";
    std::printf("%d voussoirs: least t/R = %.4f\n", voussoirs, t);
  }
}

TEST(RigidBlockEquilibrium, ArchFailureNamesBlocks) {
  RigidBlockOptions options;
  options.friction = 100;
  const RigidBlockResult result = rigid_block_equilibrium(semicircular_arch(60, 0.09), options);
  EXPECT_FALSE(result.stands);
  EXPECT_FALSE(result.failing_blocks.empty());
  const RigidBlockResult standing = rigid_block_equilibrium(semicircular_arch(60, 0.13), options);
  ASSERT_TRUE(standing.stands);
  EXPECT_LT(standing.max_relative_residual, 1e-7);
  // Every corner force is compressive and inside its pyramid.
  for (const auto& f : standing.interfaces)
    for (Eigen::Index k = 0; k < f.corner_forces.rows(); ++k) {
      const double fn = f.corner_forces(k, 0), tol = 1e-7 * standing.total_normal_force;
      EXPECT_GE(fn, -tol);
      EXPECT_LE(std::abs(f.corner_forces(k, 1)), 100 * fn + tol);
      EXPECT_LE(std::abs(f.corner_forces(k, 2)), 100 * fn + tol);
    }
}

TEST(RigidBlockEquilibrium, GeneratedBlocksAreClosedAndOutward) {
  for (const BlockAssembly& assembly : {box_on_support(), stack_on_slope(0.3), overhanging_stack(4, 0.2),
                                        semicircular_arch(40, 0.12), staggered_barrel_vault(3, 10)}) {
    EXPECT_NO_THROW(check_block_assembly(assembly, "generated"));
    for (const auto& block : assembly.blocks) {
      double volume;
      Eigen::Vector3d centroid;
      polyhedron_volume_centroid(assembly.points, block.faces, volume, centroid);
      EXPECT_GT(volume, 0);
      // Every edge of a closed 2-manifold is used once in each direction.
      std::map<std::pair<int, int>, int> edges;
      for (const auto& face : block.faces)
        for (size_t k = 0; k < face.size(); ++k) ++edges[{face[k], face[(k + 1) % face.size()]}];
      for (const auto& [edge, uses] : edges) {
        EXPECT_EQ(uses, 1);
        EXPECT_EQ(edges.count({edge.second, edge.first}), 1u);
      }
    }
    for (const auto& interface : assembly.interfaces) {
      const Eigen::Vector3d n = polygon_area_vector(assembly.points, interface.polygon);
      EXPECT_GT(n.dot(assembly.blocks[interface.b].centroid - assembly.blocks[interface.a].centroid), 0);
    }
  }
}

TEST(RigidBlockEquilibrium, OverlapNamesTheDeepestPointsDepth) {
  // The 1 x 1 x 0.5 box sunk 0.2 into its 2 x 2 x 0.5 support: the support's
  // top triangles have their centres at (+-1/3, -+1/3, 0), inside the box,
  // 1/2 - 1/3 = 1/6 from its side faces (0.2 from its bottom); every other
  // probe of the support lies outside the box.
  BlockAssembly overlapping = box_on_support();
  for (int p = 8; p < 16; ++p) overlapping.points(p, 2) -= 0.2;
  for (auto& block : overlapping.blocks)
    polyhedron_volume_centroid(overlapping.points, block.faces, block.volume, block.centroid);
  try {
    check_block_assembly(overlapping, "overlap.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "blocks.blocks[0] and blocks.blocks[1]");
    EXPECT_NE(error.problem().find("lies " + std::to_string(1.0 / 6) + " inside block 1"), std::string::npos)
        << error.problem();
  }
}

TEST(RigidBlockEquilibrium, BadAssembliesAreNamed) {
  EXPECT_THROW(check_block_assembly(BlockAssembly{}, "empty.json"), InputError);
  BlockAssembly floating = box_on_support();
  floating.interfaces.clear();
  try {
    check_block_assembly(floating, "floating.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "blocks.blocks[1]");
  }
  BlockAssembly overlapping = box_on_support();
  for (int p = 8; p < 16; ++p) overlapping.points(p, 2) -= 0.2;  // the box sinks into its support
  for (auto& block : overlapping.blocks)
    polyhedron_volume_centroid(overlapping.points, block.faces, block.volume, block.centroid);
  EXPECT_THROW(check_block_assembly(overlapping, "overlap.json"), InputError);
  RigidBlockOptions options;
  options.friction = 0;
  EXPECT_THROW(rigid_block_equilibrium(box_on_support(), options), InputError);
}

}  // namespace
}  // namespace voussoir
