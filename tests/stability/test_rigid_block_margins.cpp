// The load factor of the rigid-block LP (core/stability/rigid_block_margins.h)
// on cases with known answers: a semicircular arch under a point load against
// an independent kinematic computation (the least collapse factor over its
// four-hinge mechanisms, by virtual work: Heyman 1966, the upper-bound
// theorem; sliding excluded), a box pushed sideways (mu W), and blocks wedged
// between two supports, where a straight strut fits and the factor is truly
// unbounded.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>
#include <vector>

#include "core/input_error.h"
#include "core/stability/block_assembly_generators.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_block_margins.h"
#include "core/stability/rigid_block_self_stress.h"

namespace voussoir {
namespace {

// A point in the arch's x-z plane rotated by omega about `centre`
// (counter-clockwise seen with x right, z up) moves at omega perp(p - centre).
Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

// The semicircular_arch's voussoirs in its x-z plane: joint j (0 at the
// right springing, n at the left) at angle pi j / n; voussoir k (block k + 2)
// between joints k and k + 1.
struct ArchGeometry {
  int voussoirs = 0;
  double r_in = 0, r_out = 0;
  std::vector<double> mass;
  std::vector<Eigen::Vector2d> centroid;
  Eigen::Vector2d hinge(int joint, int extrados) const {
    const double theta = M_PI * joint / voussoirs, r = extrados ? r_out : r_in;
    return {r * std::cos(theta), r * std::sin(theta)};
  }
};

ArchGeometry arch_geometry(const BlockAssembly& arch, int voussoirs, double thickness_over_radius, double radius) {
  ArchGeometry g;
  g.voussoirs = voussoirs;
  g.r_in = radius * (1 - thickness_over_radius / 2);
  g.r_out = radius * (1 + thickness_over_radius / 2);
  for (int k = 0; k < voussoirs; ++k) {
    const auto& block = arch.blocks[k + 2];
    g.mass.push_back(block.mass);
    g.centroid.emplace_back(block.centroid.x(), block.centroid.z());
  }
  return g;
}

// The least factor on a downward load `load` at voussoir `loaded`'s centroid
// over every mechanism of three rigid bodies A, B, C between four hinges
// (joints i1 < i2 < i3 < i4, each hinge at the intrados or the extrados):
// A turns about H1, C about H4, B follows; a hinge must open the joint (no
// interpenetration). The work of the weights plus lambda times the load's is
// zero at collapse (no-tension hinges dissipate nothing).
double four_hinge_collapse_factor(const ArchGeometry& g, int loaded, double load, double gravity) {
  const int n = g.voussoirs;
  double best = std::numeric_limits<double>::infinity();
  for (int i1 = 0; i1 <= n; ++i1)
    for (int i2 = i1 + 1; i2 <= n; ++i2)
      for (int i3 = i2 + 1; i3 <= n; ++i3)
        for (int i4 = i3 + 1; i4 <= n; ++i4)
          for (int sides = 0; sides < 16; ++sides) {
            const int joints[4] = {i1, i2, i3, i4};
            Eigen::Vector2d h[4];
            for (int j = 0; j < 4; ++j) h[j] = g.hinge(joints[j], (sides >> j) & 1);
            // omega_A = 1; at H3: v_A(H2) + omega_B perp(H3 - H2) = omega_C perp(H3 - H4).
            const Eigen::Vector2d v_h2 = perp(h[1] - h[0]);
            Eigen::Matrix2d m;
            m << perp(h[2] - h[1]), -perp(h[2] - h[3]);
            if (std::abs(m.determinant()) < 1e-12) continue;
            const Eigen::Vector2d w = m.partialPivLu().solve(-v_h2);
            const double omega[3] = {1, w(0), w(1)};
            // Vertical velocity of voussoir k's centroid, and its body.
            auto vertical_velocity = [&](int k) {
              const double x = g.centroid[k].x();
              if (k >= i1 && k < i2) return omega[0] * (x - h[0].x());
              if (k >= i2 && k < i3) return v_h2.y() + omega[1] * (x - h[1].x());
              if (k >= i3 && k < i4) return omega[2] * (x - h[3].x());
              return 0.0;
            };
            // Relative rotation (higher-angle body minus lower) at each hinge.
            const double relative[4] = {omega[0], omega[1] - omega[0], omega[2] - omega[1], -omega[2]};
            for (double sign : {1.0, -1.0}) {
              bool opens = true;
              for (int j = 0; j < 4; ++j) {
                const double d = sign * relative[j];
                // An intrados hinge opens the joint at the extrados (d >= 0).
                if ((((sides >> j) & 1) ? d > 1e-12 : d < -1e-12)) opens = false;
              }
              if (!opens) continue;
              double weight_work = 0;
              for (int k = 0; k < n; ++k) weight_work -= g.mass[k] * gravity * sign * vertical_velocity(k);
              const double load_work = -load * sign * vertical_velocity(loaded);
              if (load_work > 1e-12) best = std::min(best, -weight_work / load_work);
            }
          }
  return best;
}

TEST(RigidBlockMargins, ArchPointLoadMatchesFourHingeMechanism) {
  const double radius = 2.0, gravity = 9.81;
  for (auto [voussoirs, thickness, loaded] : {std::tuple{12, 0.15, 3}, std::tuple{16, 0.2, 5}, std::tuple{16, 0.12, 8}}) {
    const BlockAssembly arch = semicircular_arch(voussoirs, thickness, radius);
    const ArchGeometry g = arch_geometry(arch, voussoirs, thickness, radius);
    const RigidBlockSystem system = precompute_rigid_blocks(arch, gravity);
    RigidBlockOptions options;
    options.friction = 100;  // sliding excluded, as in Heyman's analysis
    PointLoad load;
    load.block = loaded + 2;
    const double weight = g.mass[loaded] * gravity;
    load.force = {0, 0, -weight};
    const LoadMarginResult lp = load_margin(system, load, options);
    const double kinematic = four_hinge_collapse_factor(g, loaded, weight, gravity);
    std::printf("%d voussoirs, t/R %.2f, load at voussoir %d: LP %.6f, four hinges %.6f\n", voussoirs, thickness,
                loaded, lp.factor, kinematic);
    EXPECT_EQ(lp.status, "bounded");
    EXPECT_TRUE(lp.path_blocks.empty());
    ASSERT_TRUE(std::isfinite(kinematic));
    EXPECT_NEAR(lp.factor, kinematic, 1e-6 * kinematic);
  }
}

TEST(RigidBlockMargins, BoxPushedSidewaysSlidesAtMuW) {
  const BlockAssembly box = box_on_support(1.0, 1.0, 0.5, 2000);
  const RigidBlockSystem system = precompute_rigid_blocks(box);
  for (double mu : {0.2, 0.5, 0.9}) {
    RigidBlockOptions options;
    options.friction = mu;
    PointLoad load;
    load.block = 1;
    load.force = {0, box.blocks[1].mass * options.gravity, 0};  // along y: the other pyramid axis
    const LoadMarginResult result = load_margin(system, load, options);
    EXPECT_EQ(result.status, "bounded");
    EXPECT_NEAR(result.factor, mu, 1e-9) << "mu " << mu;
  }
}

TEST(RigidBlockMargins, BlockWedgedBetweenSupportsCarriesAnyLoad) {
  RigidBlockOptions options;
  options.friction = 0.7;
  for (int count : {1, 5}) {
    const BlockAssembly lintel = flat_lintel(count, 1.0, 0.3);
    const RigidBlockSystem system = precompute_rigid_blocks(lintel);
    ASSERT_TRUE(solve_rigid_block_equilibrium(system, options).stands);
    for (const Eigen::Vector3d& direction : {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 1, 0),
                                             Eigen::Vector3d(0, 0, 1)}) {
      PointLoad load;
      load.block = 2 + count / 2;
      load.force = lintel.blocks[load.block].mass * options.gravity * direction;
      const LoadMarginResult result = load_margin(system, load, options);
      // The straight strut: every block between the load and the two
      // supports carries it (by friction at the vertical joints).
      EXPECT_EQ(result.status, "unbounded") << count << " blocks";
      ASSERT_FALSE(result.path_blocks.empty());
      EXPECT_EQ(result.path_blocks.front(), load.block);
      EXPECT_EQ(result.path_supports, (std::vector<int>{0, 1}));
      EXPECT_EQ(static_cast<int>(result.path_blocks.size()), count);
    }
  }
}

TEST(RigidBlockMargins, SelfStressOnlyWhereAStrutFits) {
  RigidBlockOptions options;
  options.friction = 0.7;
  // The lintel: the straight strut through every block, support to support.
  const RigidBlockSystem lintel_system = precompute_rigid_blocks(flat_lintel(5, 1.0, 0.3));
  const SelfStressResult lintel = rigid_block_self_stress(lintel_system, options);
  EXPECT_TRUE(lintel.exists);
  EXPECT_EQ(lintel.blocks.size(), 5u);
  EXPECT_EQ(lintel.supports, (std::vector<int>{0, 1}));
  EXPECT_TRUE(rigid_block_self_stress(lintel_system, options, 4).exists);
  EXPECT_THROW(rigid_block_self_stress(lintel_system, options, 0), InputError);
  EXPECT_THROW(rigid_block_self_stress(lintel_system, options, -5), InputError);
  // No straight line from springing to springing stays in a semicircular
  // arch, and a box on one support has nothing to push against.
  EXPECT_FALSE(rigid_block_self_stress(precompute_rigid_blocks(semicircular_arch(20, 0.12)), options).exists);
  EXPECT_FALSE(rigid_block_self_stress(precompute_rigid_blocks(box_on_support()), options).exists);
  // A staggered barrel vault springs from horizontal joints: a self-stress
  // would push its highest block up from every side.
  EXPECT_FALSE(rigid_block_self_stress(precompute_rigid_blocks(staggered_barrel_vault(3, 10)), options).exists);
}

TEST(RigidBlockMargins, ThinArchLoadIsBoundedWhereNoStrutFits) {
  // The same load on a thin semicircular arch: no straight strut from the
  // load to a springing stays inside the voussoirs, so the factor is finite,
  // and small.
  const BlockAssembly arch = semicircular_arch(20, 0.12);
  const RigidBlockSystem system = precompute_rigid_blocks(arch);
  RigidBlockOptions options;
  options.friction = 0.7;
  PointLoad load;
  load.block = 2 + 5;
  load.force = {0, 0, -arch.blocks[load.block].mass * options.gravity};
  const LoadMarginResult result = load_margin(system, load, options);
  EXPECT_EQ(result.status, "bounded");
  EXPECT_GT(result.factor, 0);
  EXPECT_LT(result.factor, 10);
}

}  // namespace
}  // namespace voussoir
