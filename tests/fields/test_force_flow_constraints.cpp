#include "core/fields/force_flow_constraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/fields/plan_mesh_of_domain.h"
#include "core/input_error.h"
#include "tests/fields/field_test_support.h"

namespace voussoir {
namespace {

using testing::angle_difference;
using testing::FunctionTarget;

PlanDomain square_of_half_width(double half = 1) {
  PlanDomain d;
  d.outer = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  return d;
}

struct Meshed {
  PlanMeshResult r;
  MeshEdges edges;
};

Meshed mesh(const PlanDomain& domain, const PlanMeshConstraints& pc, int samples = 1500) {
  Meshed m;
  PlanMeshOptions options;
  options.min_samples = samples;
  m.r = plan_mesh_of_domain(domain, pc, options);
  m.edges = mesh_edges(m.r.mesh.triangles, m.r.mesh.vertices.rows());
  return m;
}

const FunctionTarget flat([](double, double) { return 0.0; });

TEST(ForceFlowConstraints, OpenEdgesHardConstrainTheirTrianglesAlongTheEdge) {
  PlanMeshConstraints pc;
  pc.supports.boundary_polylines = {{{-1, -1}, {-1, 1}}, {{1, -1}, {1, 1}}};  // x = +-1 supported
  const Meshed m = mesh(square_of_half_width(), pc);
  ForceFlowOptions options;
  options.heuristics = FieldHeuristics::OpenEdges;
  const ForceFlowConstraints c = force_flow_constraints(m.r.mesh, m.edges, m.r.chains, flat, options);
  // Exactly the triangles with an edge on y = +-1.
  std::set<int> expected;
  for (Eigen::Index e = 0; e < m.edges.vertices.rows(); ++e) {
    const int f = m.edges.faces(e, 0) >= 0 ? m.edges.faces(e, 0) : m.edges.faces(e, 1);
    if (m.edges.faces(e, 0) >= 0 && m.edges.faces(e, 1) >= 0) continue;
    const double y0 = m.r.mesh.vertices(m.edges.vertices(e, 0), 1), y1 = m.r.mesh.vertices(m.edges.vertices(e, 1), 1);
    if (std::abs(std::abs(y0) - 1) < 1e-12 && std::abs(std::abs(y1) - 1) < 1e-12) expected.insert(f);
  }
  const std::set<int> hard(c.constraints.hard_triangles.begin(), c.constraints.hard_triangles.end());
  EXPECT_EQ(hard, expected);
  EXPECT_EQ(c.open_edge_triangles, static_cast<int>(expected.size()));
  for (double angle : c.constraints.hard_angles) EXPECT_NEAR(angle_difference(0, angle, M_PI / 2), 0, 1e-12);
  EXPECT_TRUE(c.constraints.soft_triangles.empty());

  options.heuristics = FieldHeuristics::None;
  const ForceFlowConstraints none = force_flow_constraints(m.r.mesh, m.edges, m.r.chains, flat, options);
  EXPECT_TRUE(none.constraints.hard_triangles.empty());
  EXPECT_TRUE(none.constraints.soft_triangles.empty());
}

TEST(ForceFlowConstraints, AnticlasticTrianglesAreSoftAlongMinimalCurvature) {
  PlanMeshConstraints pc;
  pc.supports.whole_boundary = true;
  const Meshed m = mesh(square_of_half_width(0.5), pc);
  const FunctionTarget saddle([](double x, double y) { return 0.2 * (x * x - y * y); });
  ForceFlowOptions options;
  options.supported_edge_weight = 0;  // only heuristic 2's soft triangles
  const ForceFlowConstraints c = force_flow_constraints(m.r.mesh, m.edges, m.r.chains, saddle, options);
  EXPECT_TRUE(c.constraints.hard_triangles.empty());  // no open edge, no feature
  EXPECT_EQ(c.anticlastic_triangles, m.r.mesh.triangles.rows());
  for (size_t k = 0; k < c.constraints.soft_triangles.size(); ++k) {
    EXPECT_DOUBLE_EQ(c.constraints.soft_weights[k], 0.05);
    EXPECT_DOUBLE_EQ(c.constraints.soft_angles[k], c.curvature.min_direction[c.constraints.soft_triangles[k]]);
  }
  // A dome has none.
  const FunctionTarget dome([](double x, double y) { return 1 - x * x - y * y; });
  EXPECT_EQ(force_flow_constraints(m.r.mesh, m.edges, m.r.chains, dome).anticlastic_triangles, 0);
}

// Heuristic 2 only where k_max > anticlastic_ratio |k_min| (Panozzo Fig. 5:
// the constraint is there so that a direction of the pattern arches). On a
// barrel with a slight sag across, z = 0.5 - 0.5 x^2 + 0.05 y^2 (K < 0
// everywhere, k_max / |k_min| about 0.1), every orientation arches: no
// triangle is constrained at 1/3, all of them at the default 0.
TEST(ForceFlowConstraints, WeaklyAnticlasticTrianglesStayFree) {
  PlanMeshConstraints pc;
  pc.supports.whole_boundary = true;
  const Meshed m = mesh(square_of_half_width(0.5), pc);
  const FunctionTarget barrel([](double x, double y) { return 0.5 - 0.5 * x * x + 0.05 * y * y; });
  ForceFlowOptions options;
  options.anticlastic_ratio = 1.0 / 3;
  const ForceFlowConstraints weak = force_flow_constraints(m.r.mesh, m.edges, m.r.chains, barrel, options);
  for (Eigen::Index t = 0; t < m.r.mesh.triangles.rows(); ++t) {
    ASSERT_LT(weak.curvature.gaussian[t], 0);
    ASSERT_LT(weak.curvature.k_max[t], 0.2 * -weak.curvature.k_min[t]);
  }
  EXPECT_EQ(weak.anticlastic_triangles, 0);
  EXPECT_TRUE(weak.constraints.soft_triangles.empty());
  options.anticlastic_ratio = 0;  // every anticlastic triangle, as Panozzo Sec. 4.2 lists them
  EXPECT_EQ(force_flow_constraints(m.r.mesh, m.edges, m.r.chains, barrel, options).anticlastic_triangles,
            m.r.mesh.triangles.rows());
  options.anticlastic_ratio = 1.5;
  EXPECT_THROW(force_flow_constraints(m.r.mesh, m.edges, m.r.chains, barrel, options), InputError);
}

// Heuristic 4 (beyond Panozzo Sec. 4.1): each triangle on a supported
// boundary edge is soft-constrained along that edge with its own weight.
TEST(ForceFlowConstraints, SupportedEdgesAreSoftAlongTheEdge) {
  PlanMeshConstraints pc;
  pc.supports.boundary_polylines = {{{-1, -1}, {-1, 1}}, {{1, -1}, {1, 1}}};  // x = +-1 supported
  const Meshed m = mesh(square_of_half_width(), pc);
  std::multiset<int> expected;  // one entry per supported boundary edge
  for (Eigen::Index e = 0; e < m.edges.vertices.rows(); ++e) {
    if (m.edges.faces(e, 0) >= 0 && m.edges.faces(e, 1) >= 0) continue;
    const double x0 = m.r.mesh.vertices(m.edges.vertices(e, 0), 0), x1 = m.r.mesh.vertices(m.edges.vertices(e, 1), 0);
    if (std::abs(std::abs(x0) - 1) < 1e-12 && std::abs(x1 - x0) < 1e-12)
      expected.insert(m.edges.faces(e, 0) >= 0 ? m.edges.faces(e, 0) : m.edges.faces(e, 1));
  }
  ForceFlowOptions options;
  options.supported_edge_weight = 2.5;
  const ForceFlowConstraints c = force_flow_constraints(m.r.mesh, m.edges, m.r.chains, flat, options);
  const std::set<int> hard(c.constraints.hard_triangles.begin(), c.constraints.hard_triangles.end());
  std::multiset<int> soft;
  for (size_t k = 0; k < c.constraints.soft_triangles.size(); ++k) {
    soft.insert(c.constraints.soft_triangles[k]);
    EXPECT_EQ(c.constraints.soft_weights[k], 2.5);
    EXPECT_NEAR(angle_difference(0, c.constraints.soft_angles[k], M_PI / 2), 0, 1e-12);
  }
  for (int t : hard) expected.erase(t);  // a corner triangle hard on its open edge keeps the hard constraint
  EXPECT_EQ(soft, expected);
  EXPECT_EQ(c.supported_edge_triangles, static_cast<int>(expected.size()));
  EXPECT_EQ(c.anticlastic_triangles, 0);  // flat
  options.supported_edge_weight = 0;
  EXPECT_TRUE(force_flow_constraints(m.r.mesh, m.edges, m.r.chains, flat, options).constraints.soft_triangles.empty());
  options.heuristics = FieldHeuristics::OpenEdges;  // Panozzo's heuristic 1 alone
  options.supported_edge_weight = 2.5;
  EXPECT_TRUE(force_flow_constraints(m.r.mesh, m.edges, m.r.chains, flat, options).constraints.soft_triangles.empty());
  options.heuristics = FieldHeuristics::All;
  options.supported_edge_weight = -1;
  EXPECT_THROW(force_flow_constraints(m.r.mesh, m.edges, m.r.chains, flat, options), InputError);
}

TEST(ForceFlowConstraints, RidgeIsDetectedAsAFeatureAndConstrainsAlongIt) {
  PlanMeshConstraints pc;
  pc.supports.whole_boundary = true;
  pc.features = {{{0, -1}, {0, 1}}};  // M has edges on the ridge
  Meshed m = mesh(square_of_half_width(), pc);
  const FunctionTarget ridge([](double x, double) { return 1 - 0.5 * std::abs(x); });  // 53 degree crease
  const std::vector<ConstraintChain> found = sharp_feature_chains(m.r.mesh, m.edges, ridge, 10);
  ASSERT_EQ(found.size(), 1u);
  for (int v : found[0].vertices) EXPECT_NEAR(m.r.mesh.vertices(v, 0), 0, 1e-12);
  EXPECT_EQ(found[0].vertices.size(), m.r.chains.back().vertices.size());
  // Without the given chain, detection alone constrains both sides of the ridge to +y.
  std::vector<ConstraintChain> boundary_only(m.r.chains.begin(), m.r.chains.end() - 1);
  const ForceFlowConstraints c = force_flow_constraints(m.r.mesh, m.edges, boundary_only, ridge);
  EXPECT_EQ(c.detected_features.size(), 1u);
  EXPECT_EQ(c.feature_triangles, 2 * (static_cast<int>(found[0].vertices.size()) - 1));
  for (double angle : c.constraints.hard_angles) EXPECT_NEAR(angle_difference(M_PI / 2, angle, M_PI / 2), 0, 1e-12);
  // A gentler crease (5 degrees) stays below the 10 degree threshold.
  const FunctionTarget gentle([](double x, double) { return 1 - 0.04 * std::abs(x); });
  EXPECT_TRUE(sharp_feature_chains(m.r.mesh, m.edges, gentle, 10).empty());
}

// A smooth bump narrow enough to bend M's triangles past 10 degrees is no
// crease: its dihedral angles double when the triangles do, a crease's stay.
// The Jeronimos and double-torus targets were refused or broke the remesher
// this way at 10,000 samples.
TEST(ForceFlowConstraints, StronglyCurvedSmoothTargetIsNoFeatureACreaseStillIs) {
  PlanMeshConstraints pc;
  pc.supports.whole_boundary = true;
  const Meshed m = mesh(square_of_half_width(), pc);
  const FunctionTarget bump([](double x, double y) { return 0.35 * std::exp(-(x * x + y * y) / 0.1); });
  const std::vector<ConstraintChain> bends = sharp_feature_chains(m.r.mesh, m.edges, bump, 10, 0);
  ASSERT_FALSE(bends.empty());  // without the scale test the bump's flanks are "features"
  EXPECT_TRUE(sharp_feature_chains(m.r.mesh, m.edges, bump, 10).empty());
  EXPECT_TRUE(force_flow_constraints(m.r.mesh, m.edges, m.r.chains, bump).detected_features.empty());
  // A 53 degree crease along x = 0 beside the same bump: the crease is found, the bend is not.
  PlanMeshConstraints on_ridge = pc;
  on_ridge.features = {{{0, -1}, {0, 1}}};
  const Meshed r = mesh(square_of_half_width(), on_ridge);
  const FunctionTarget creased([](double x, double y) {
    return 1 - 0.5 * std::abs(x) + 0.35 * std::exp(-((x - 0.5) * (x - 0.5) + y * y) / 0.1);
  });
  const std::vector<ConstraintChain> found = sharp_feature_chains(r.r.mesh, r.edges, creased, 10);
  ASSERT_FALSE(found.empty());
  for (const ConstraintChain& chain : found)
    for (int v : chain.vertices) EXPECT_NEAR(r.r.mesh.vertices(v, 0), 0, 1e-12);
}

TEST(ForceFlowConstraints, FeaturesCrossingAtRightAnglesAgreeObliqueOnesAreAnInputError) {
  PlanMeshConstraints pc;
  pc.supports.whole_boundary = true;
  pc.features = {{{-0.8, 0}, {0.8, 0}}, {{0, -0.8}, {0, 0.8}}};
  const Meshed right = mesh(square_of_half_width(), pc);
  const ForceFlowConstraints c = force_flow_constraints(right.r.mesh, right.edges, right.r.chains, flat);
  EXPECT_GT(c.feature_triangles, 0);
  for (double angle : c.constraints.hard_angles) EXPECT_NEAR(angle_difference(0, angle, M_PI / 2), 0, 1e-9);

  pc.features = {{{-0.8, 0}, {0.8, 0}}, {{-0.4, -0.7}, {0.4, 0.7}}};  // 60 degrees
  const Meshed oblique = mesh(square_of_half_width(), pc);
  try {
    force_flow_constraints(oblique.r.mesh, oblique.edges, oblique.r.chains, flat);
    FAIL() << "features crossing at 60 degrees were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.element().find("triangle"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cross"), std::string::npos);
  }
}

TEST(ForceFlowConstraints, FeatureMeetingAnOpenEdgeObliquelyIsAnInputError) {
  PlanMeshConstraints pc;  // whole boundary open
  pc.features = {{{-0.5, -1}, {0.5, 0}}};  // meets y = -1 at 45 degrees
  const Meshed m = mesh(square_of_half_width(), pc);
  EXPECT_THROW(force_flow_constraints(m.r.mesh, m.edges, m.r.chains, flat), InputError);
  pc.features = {{{0, -1}, {0, 0}}};  // at right angles: fine
  const Meshed ok = mesh(square_of_half_width(), pc);
  EXPECT_NO_THROW(force_flow_constraints(ok.r.mesh, ok.edges, ok.r.chains, flat));
}

TEST(ForceFlowConstraints, HeuristicsParse) {
  EXPECT_EQ(parse_field_heuristics("none", "s"), FieldHeuristics::None);
  EXPECT_EQ(parse_field_heuristics("open-edges", "s"), FieldHeuristics::OpenEdges);
  EXPECT_EQ(parse_field_heuristics("all", "s"), FieldHeuristics::All);
  EXPECT_STREQ(to_string(FieldHeuristics::OpenEdges), "open-edges");
  EXPECT_THROW(parse_field_heuristics("some", "s"), InputError);
}

}  // namespace
}  // namespace voussoir
