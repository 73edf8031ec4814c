#include "core/fields/nrosy_field.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <random>

#include "core/fields/force_flow_constraints.h"
#include "core/fields/plan_mesh_of_domain.h"
#include "core/input_error.h"
#include "tests/fields/field_test_support.h"

namespace voussoir {
namespace {

using testing::angle_difference;

struct FieldSetup {
  PlanMeshResult meshed;
  MeshEdges edges;
  FieldConstraints constraints;
};

// M of `domain` with its open edges hard-constrained (heuristic 1).
FieldSetup open_edge_setup(const PlanDomain& domain, const PlanMeshConstraints& pc, int samples, int N = 4) {
  FieldSetup s;
  PlanMeshOptions options;
  options.min_samples = samples;
  s.meshed = plan_mesh_of_domain(domain, pc, options);
  s.edges = mesh_edges(s.meshed.mesh.triangles, s.meshed.mesh.vertices.rows());
  ForceFlowOptions flow;
  flow.heuristics = FieldHeuristics::OpenEdges;
  flow.symmetry = N;
  const testing::FunctionTarget flat([](double, double) { return 0.0; });
  s.constraints = force_flow_constraints(s.meshed.mesh, s.edges, s.meshed.chains, flat, flow).constraints;
  return s;
}

PlanDomain rectangle() {
  PlanDomain d;
  d.outer = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  return d;
}

PlanDomain disk() {
  PlanDomain d;
  d.outer = circle_polygon({0, 0}, 1, 96);
  return d;
}

// Panozzo Eq. 8 + 9 recomputed here from the angles alone.
double recomputed_energy(const FieldSetup& s, const DirectionField& f, double alpha) {
  const double period = 2 * M_PI / f.symmetry;
  double smooth = 0, soft = 0;
  for (Eigen::Index e = 0; e < s.edges.faces.rows(); ++e) {
    const int a = s.edges.faces(e, 0), b = s.edges.faces(e, 1);
    if (a < 0 || b < 0) continue;
    const double d = angle_difference(f.angles[a], f.angles[b], period);
    smooth += d * d;
  }
  for (size_t k = 0; k < s.constraints.soft_triangles.size(); ++k) {
    const double d = angle_difference(s.constraints.soft_angles[k], f.angles[s.constraints.soft_triangles[k]], period);
    soft += s.constraints.soft_weights[k] * d * d;
  }
  return (1 - alpha) * smooth + alpha * soft;
}

TEST(NRosyField, RectangleWithTwoParallelOpenEdgesIsConstant) {
  PlanMeshConstraints pc;
  pc.supports.boundary_polylines = {{{0, 0}, {0, 1}}, {{2, 0}, {2, 1}}};
  const FieldSetup s = open_edge_setup(rectangle(), pc, 3000);
  ASSERT_GT(s.constraints.hard_triangles.size(), 50u);
  const DirectionField f = solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints);
  double spread = 0;
  for (Eigen::Index t = 0; t < f.angles.size(); ++t)
    spread = std::max(spread, std::abs(angle_difference(0, f.angles[t], M_PI / 2)));
  EXPECT_LT(spread, 1e-6);
  EXPECT_TRUE(f.singularities.empty());
  EXPECT_LT(f.energy, 1e-12);
}

TEST(NRosyField, HardConstraintsHoldExactly) {
  const FieldSetup s = open_edge_setup(disk(), {}, 2000);
  const DirectionField f = solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints);
  ASSERT_FALSE(s.constraints.hard_triangles.empty());
  for (size_t k = 0; k < s.constraints.hard_triangles.size(); ++k)
    EXPECT_NEAR(angle_difference(s.constraints.hard_angles[k], f.angles[s.constraints.hard_triangles[k]], M_PI / 2), 0,
                1e-12);
  for (Eigen::Index t = 0; t < f.angles.size(); ++t) {
    EXPECT_GE(f.angles[t], 0);
    EXPECT_LT(f.angles[t], M_PI / 2);
  }
}

TEST(NRosyField, OpenDiskHasTotalIndexOne) {
  for (int N : {4, 2}) {
    const FieldSetup s = open_edge_setup(disk(), {}, 2000, N);
    NRosyOptions options;
    options.symmetry = N;
    const DirectionField f = solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints, options);
    int total = 0;
    for (const auto& singularity : f.singularities) {
      total += singularity.index_numerator;
      EXPECT_LT(singularity.position.norm(), 1.0);
    }
    EXPECT_EQ(total, N) << "Poincare-Hopf on a disk, N = " << N;
    if (N == 4) {
      EXPECT_EQ(f.singularities.size(), 4u);  // four +1/4
      for (const auto& singularity : f.singularities) EXPECT_EQ(singularity.index_numerator, 1);
    }
  }
}

TEST(NRosyField, AnnulusWithOpenBoundariesHasTotalIndexZero) {
  PlanDomain annulus = disk();
  annulus.holes = {circle_polygon({0.1, 0}, 0.4, 32)};
  const FieldSetup s = open_edge_setup(annulus, {}, 2000);
  const DirectionField f = solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints);
  int total = 0;
  for (const auto& singularity : f.singularities) total += singularity.index_numerator;
  EXPECT_EQ(total, 0);
}

TEST(NRosyField, EnergyIsEquationEightOfTheAnglesAndAMinimum) {
  FieldSetup s = open_edge_setup(disk(), {}, 1500);
  // Soft constraints too: a spiral of directions on a ring of triangles.
  for (Eigen::Index t = 0; t < s.meshed.mesh.triangles.rows(); t += 7) {
    const Eigen::Vector2d c = testing::barycentre(s.meshed.mesh, t);
    if (c.norm() > 0.6) continue;
    s.constraints.soft_triangles.push_back(static_cast<int>(t));
    s.constraints.soft_angles.push_back(std::atan2(c.y(), c.x()) + 0.3);
    s.constraints.soft_weights.push_back(0.05);
  }
  const double alpha = 0.5;
  const DirectionField f = solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints);
  EXPECT_GT(f.soft_energy, 0);
  EXPECT_NEAR(f.energy, recomputed_energy(s, f, alpha), 1e-12 * std::max(1.0, f.energy));
  EXPECT_NEAR(f.energy, f.smoothness_energy + f.soft_energy, 1e-15);
  // A minimiser of Panozzo Eq. 8-9: moving any free angle a little raises the energy.
  std::vector<char> hard(f.angles.size(), 0);
  for (int t : s.constraints.hard_triangles) hard[t] = 1;
  std::mt19937 random(7);
  int tried = 0;
  for (Eigen::Index t = 0; t < f.angles.size() && tried < 40; t += 13) {
    if (hard[t]) continue;
    ++tried;
    for (double step : {-1e-3, 1e-3}) {
      DirectionField moved = f;
      moved.angles[t] += step;
      EXPECT_GT(recomputed_energy(s, moved, alpha), f.energy) << "triangle " << t;
    }
  }
  EXPECT_EQ(tried, 40);
}

TEST(NRosyField, RotatingTheDomainRotatesTheField) {
  FieldSetup s = open_edge_setup(disk(), {}, 1500);
  for (Eigen::Index t = 0; t < s.meshed.mesh.triangles.rows(); t += 11) {
    s.constraints.soft_triangles.push_back(static_cast<int>(t));
    s.constraints.soft_angles.push_back(0.1 * t);
    s.constraints.soft_weights.push_back(0.05);
  }
  const DirectionField f = solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints);
  const double phi = 0.7;
  FieldSetup r = s;
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(phi).toRotationMatrix();
  r.meshed.mesh.vertices = (rotation * s.meshed.mesh.vertices.transpose()).transpose();
  for (double& a : r.constraints.hard_angles) a += phi;
  for (double& a : r.constraints.soft_angles) a += phi;
  const DirectionField g = solve_nrosy_field(r.meshed.mesh, r.edges, r.constraints);
  for (Eigen::Index t = 0; t < f.angles.size(); ++t)
    ASSERT_NEAR(angle_difference(f.angles[t] + phi, g.angles[t], M_PI / 2), 0, 1e-8) << "triangle " << t;
  EXPECT_NEAR(f.energy, g.energy, 1e-9 * std::max(1.0, f.energy));
  ASSERT_EQ(f.singularities.size(), g.singularities.size());
  for (size_t k = 0; k < f.singularities.size(); ++k) {
    EXPECT_EQ(f.singularities[k].vertex, g.singularities[k].vertex);
    EXPECT_EQ(f.singularities[k].index_numerator, g.singularities[k].index_numerator);
  }
}

TEST(NRosyField, WithoutConstraintsTheFieldIsConstant) {
  const FieldSetup s = open_edge_setup(rectangle(), {}, 300);
  const DirectionField f = solve_nrosy_field(s.meshed.mesh, s.edges, FieldConstraints{});
  EXPECT_TRUE(f.relaxation_only);
  EXPECT_EQ(f.angles.cwiseAbs().maxCoeff(), 0);
  EXPECT_EQ(f.energy, 0);
  EXPECT_TRUE(f.singularities.empty());
}

TEST(NRosyField, SoftOnlyFollowsAUniformTarget) {
  const FieldSetup s = open_edge_setup(rectangle(), {}, 300);
  FieldConstraints soft;
  for (Eigen::Index t = 0; t < s.meshed.mesh.triangles.rows(); ++t) {
    soft.soft_triangles.push_back(static_cast<int>(t));
    soft.soft_angles.push_back(1.0);
    soft.soft_weights.push_back(0.05);
  }
  const DirectionField f = solve_nrosy_field(s.meshed.mesh, s.edges, soft);
  for (Eigen::Index t = 0; t < f.angles.size(); ++t) EXPECT_NEAR(angle_difference(1.0, f.angles[t], M_PI / 2), 0, 1e-12);
}

TEST(NRosyField, BadInputIsAnInputError) {
  const FieldSetup s = open_edge_setup(rectangle(), {}, 300);
  NRosyOptions one;
  one.alpha = 1;
  EXPECT_THROW(solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints, one), InputError);
  FieldConstraints out;
  out.hard_triangles = {static_cast<int>(s.meshed.mesh.triangles.rows())};
  out.hard_angles = {0};
  EXPECT_THROW(solve_nrosy_field(s.meshed.mesh, s.edges, out), InputError);
  FieldConstraints twice;
  twice.hard_triangles = {3, 3};
  twice.hard_angles = {0, 1};
  EXPECT_THROW(solve_nrosy_field(s.meshed.mesh, s.edges, twice), InputError);
}

// The two solvers (NRosyOptions::iterative_above) on the same meshes: the
// same jumps and singularities, angles within 1e-7 rad, energies within 1e-9
// relative (CG stops at relative residual 1e-10).
TEST(NRosyField, ConjugateGradientsMatchTheFactorisation) {
  PlanDomain holed = rectangle();
  holed.holes.push_back(circle_polygon({0.6, 0.5}, 0.2, 32));
  PlanMeshConstraints sides;
  sides.supports.boundary_polylines = {{{0, 0}, {0, 1}}, {{2, 0}, {2, 1}}};
  std::vector<FieldSetup> setups = {open_edge_setup(disk(), {}, 4000), open_edge_setup(holed, sides, 6000),
                                    open_edge_setup(rectangle(), sides, 2000)};
  for (Eigen::Index t = 0; t < setups[1].meshed.mesh.triangles.rows(); t += 3) {
    const Eigen::Vector2d c = setups[1].meshed.mesh.vertices.row(setups[1].meshed.mesh.triangles(t, 0)).transpose();
    setups[1].constraints.soft_triangles.push_back(static_cast<int>(t));
    setups[1].constraints.soft_angles.push_back(0.8 * c.x() + 0.3 * c.y());
    setups[1].constraints.soft_weights.push_back(0.05);
  }
  for (size_t k = 0; k < setups.size(); ++k) {
    const FieldSetup& s = setups[k];
    NRosyOptions iterative;
    iterative.iterative_above = 0;
    const DirectionField direct = solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints);
    const DirectionField cg = solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints, iterative);
    EXPECT_FALSE(direct.iterative);
    ASSERT_TRUE(cg.iterative) << "setup " << k;
    EXPECT_GT(cg.cg_iterations, 0);
    EXPECT_EQ(cg.period_jumps, direct.period_jumps) << "setup " << k;
    EXPECT_EQ(cg.rounding_passes, direct.rounding_passes);
    for (Eigen::Index t = 0; t < direct.angles.size(); ++t)
      ASSERT_NEAR(angle_difference(direct.angles[t], cg.angles[t], M_PI / 2), 0, 1e-7) << "setup " << k << " triangle " << t;
    EXPECT_NEAR(cg.energy, direct.energy, 1e-9 * std::max(1.0, direct.energy)) << "setup " << k;
    ASSERT_EQ(cg.singularities.size(), direct.singularities.size()) << "setup " << k;
    for (size_t i = 0; i < direct.singularities.size(); ++i) {
      EXPECT_EQ(cg.singularities[i].vertex, direct.singularities[i].vertex);
      EXPECT_EQ(cg.singularities[i].index_numerator, direct.singularities[i].index_numerator);
    }
  }
  // The rectangle with two parallel open edges: constant without singularities on the CG path too.
  NRosyOptions iterative;
  iterative.iterative_above = 0;
  const DirectionField constant = solve_nrosy_field(setups[2].meshed.mesh, setups[2].edges, setups[2].constraints, iterative);
  EXPECT_TRUE(constant.singularities.empty());
  for (Eigen::Index t = 0; t < constant.angles.size(); ++t)
    ASSERT_NEAR(angle_difference(constant.angles[0], constant.angles[t], M_PI / 2), 0, 1e-7) << "triangle " << t;
}

// A pattern analysed from the hard triangles alone (analyse_nrosy_pattern,
// as form-diagram makes it beside the curvature) gives the angles of the
// plain solve bit for bit; one of other hard triangles is not used, and the
// angles are still those.
TEST(NRosyField, AnalysedPatternGivesTheSameAnglesBitForBit) {
  PlanDomain holed = rectangle();
  holed.holes.push_back(circle_polygon({0.6, 0.5}, 0.2, 32));
  FieldSetup s = open_edge_setup(holed, {}, 3000);
  for (Eigen::Index t = 0; t < s.meshed.mesh.triangles.rows(); t += 2) {
    const Eigen::Vector2d c = s.meshed.mesh.vertices.row(s.meshed.mesh.triangles(t, 0)).transpose();
    s.constraints.soft_triangles.push_back(static_cast<int>(t));
    s.constraints.soft_angles.push_back(0.8 * c.x() + 0.3 * c.y());
    s.constraints.soft_weights.push_back(0.05);
  }
  ASSERT_FALSE(s.constraints.hard_triangles.empty());
  const DirectionField plain = solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints);
  std::vector<int> other = s.constraints.hard_triangles;
  other.pop_back();
  for (const std::vector<int>& hard : {s.constraints.hard_triangles, other}) {
    NRosyPatternPtr pattern = analyse_nrosy_pattern(s.meshed.mesh, s.edges, hard);
    ASSERT_TRUE(pattern);
    const DirectionField analysed = solve_nrosy_field(s.meshed.mesh, s.edges, s.constraints, {}, pattern.get());
    ASSERT_EQ(analysed.angles.size(), plain.angles.size());
    int differ = 0;
    for (Eigen::Index t = 0; t < plain.angles.size(); ++t)
      differ += std::memcmp(&analysed.angles[t], &plain.angles[t], sizeof(double)) != 0;
    EXPECT_EQ(differ, 0);
    EXPECT_EQ(analysed.period_jumps, plain.period_jumps);
    EXPECT_EQ(analysed.rounding_passes, plain.rounding_passes);
    EXPECT_EQ(analysed.analysed_pattern_used, hard == s.constraints.hard_triangles);
    EXPECT_FALSE(plain.analysed_pattern_used);
  }
  // Too large for the simplicial LDLT, or out of range: no pattern.
  NRosyOptions supernodal;
  supernodal.supernodal_above = 10;
  EXPECT_FALSE(analyse_nrosy_pattern(s.meshed.mesh, s.edges, s.constraints.hard_triangles, supernodal));
  EXPECT_FALSE(analyse_nrosy_pattern(s.meshed.mesh, s.edges, {-1}));
}

}  // namespace
}  // namespace voussoir
