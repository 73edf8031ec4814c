#include "core/fields/plan_mesh_of_domain.h"

#include <gtest/gtest.h>

#include <set>

#include "core/fields/mesh_edges.h"
#include "core/input_error.h"
#include "tests/fields/field_test_support.h"

namespace voussoir {
namespace {

using testing::signed_area;

PlanDomain square(double size = 1) {
  PlanDomain d;
  d.outer = {{0, 0}, {size, 0}, {size, size}, {0, size}};
  return d;
}

// V - E + T of M.
int euler_characteristic(const PlanTriangleMesh& mesh) {
  const MeshEdges edges = mesh_edges(mesh.triangles, mesh.vertices.rows());
  return static_cast<int>(mesh.vertices.rows() - edges.vertices.rows() + mesh.triangles.rows());
}

TEST(PlanMeshOfDomain, SquareHasAtLeastTheSamplesAskedForAndCoversTheArea) {
  PlanMeshOptions options;
  options.min_samples = 10000;
  const PlanMeshResult r = plan_mesh_of_domain(square(3), {}, options);
  EXPECT_GE(r.mesh.vertices.rows(), 10000);
  double area = 0;
  for (Eigen::Index t = 0; t < r.mesh.triangles.rows(); ++t) {
    const double a = signed_area(r.mesh, t);
    ASSERT_GT(a, 0) << "triangle " << t << " is not counter-clockwise";
    area += a;
  }
  EXPECT_NEAR(area, 9.0, 1e-9);
  EXPECT_EQ(euler_characteristic(r.mesh), 1);  // a disk
  ASSERT_EQ(r.boundary_loops.size(), 1u);
  // No supports: the whole boundary is open, split at the four corners.
  ASSERT_EQ(r.chains.size(), 4u);
  for (const auto& chain : r.chains) {
    EXPECT_EQ(chain.kind, ConstraintKind::OpenEdge);
    EXPECT_FALSE(chain.closed);
    EXPECT_TRUE(chain.boundary);
    // A straight side: every vertex on the line through its ends.
    const Eigen::Vector2d a = r.mesh.vertices.row(chain.vertices.front());
    const Eigen::Vector2d b = r.mesh.vertices.row(chain.vertices.back());
    for (int v : chain.vertices) {
      const Eigen::Vector2d p = r.mesh.vertices.row(v);
      EXPECT_NEAR((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x(), 0, 1e-9);
    }
  }
}

TEST(PlanMeshOfDomain, FewSamplesAreStillReached) {
  PlanMeshOptions options;
  options.min_samples = 300;
  const PlanMeshResult r = plan_mesh_of_domain(square(), {}, options);
  EXPECT_GE(r.mesh.vertices.rows(), 300);
  EXPECT_LT(r.mesh.vertices.rows(), 3000);
}

TEST(PlanMeshOfDomain, SupportedSidesAndOpenSidesAreSeparateChains) {
  PlanMeshConstraints constraints;
  constraints.supports.boundary_polylines = {{{0, 0}, {0, 1}}, {{2, 0}, {2, 1}}};  // left, right supported
  PlanDomain domain;
  domain.outer = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  PlanMeshOptions options;
  options.min_samples = 1000;
  const PlanMeshResult r = plan_mesh_of_domain(domain, constraints, options);
  int open = 0, supported = 0;
  for (const auto& chain : r.chains) {
    const bool is_open = chain.kind == ConstraintKind::OpenEdge;
    (is_open ? open : supported)++;
    for (int v : chain.vertices) {
      const Eigen::Vector2d p = r.mesh.vertices.row(v);
      if (is_open) EXPECT_TRUE(std::abs(p.y()) < 1e-12 || std::abs(p.y() - 1) < 1e-12);
      else EXPECT_TRUE(std::abs(p.x()) < 1e-12 || std::abs(p.x() - 2) < 1e-12);
    }
  }
  EXPECT_EQ(open, 2);
  EXPECT_EQ(supported, 2);
  for (int v : r.supported) {
    const double x = r.mesh.vertices(v, 0);
    EXPECT_TRUE(std::abs(x) < 1e-12 || std::abs(x - 2) < 1e-12);
  }
}

TEST(PlanMeshOfDomain, OpenDiskIsOneClosedChain) {
  PlanDomain disk;
  disk.outer = circle_polygon({0, 0}, 1, 64);
  PlanMeshOptions options;
  options.min_samples = 2000;
  const PlanMeshResult r = plan_mesh_of_domain(disk, {}, options);
  ASSERT_EQ(r.chains.size(), 1u);
  EXPECT_TRUE(r.chains[0].closed);
  EXPECT_EQ(r.chains[0].kind, ConstraintKind::OpenEdge);
  EXPECT_EQ(r.chains[0].vertices, r.boundary_loops[0]);
}

TEST(PlanMeshOfDomain, HoleIsLeftEmptyAndIsALoop) {
  PlanDomain annulus;
  annulus.outer = circle_polygon({0, 0}, 2, 48);
  annulus.holes = {circle_polygon({0, 0}, 0.7, 24)};
  PlanMeshOptions options;
  options.min_samples = 2000;
  PlanMeshConstraints constraints;
  constraints.supports.outer_boundary = true;
  const PlanMeshResult r = plan_mesh_of_domain(annulus, constraints, options);
  EXPECT_EQ(euler_characteristic(r.mesh), 0);
  ASSERT_EQ(r.boundary_loops.size(), 2u);
  for (Eigen::Index t = 0; t < r.mesh.triangles.rows(); ++t)
    EXPECT_GT(testing::barycentre(r.mesh, t).norm(), 0.69 * std::cos(M_PI / 24));
  // Outer loop supported (closed chain), hole open (closed chain).
  ASSERT_EQ(r.chains.size(), 2u);
  EXPECT_EQ(r.chains[0].kind, ConstraintKind::SupportedEdge);
  EXPECT_EQ(r.chains[1].kind, ConstraintKind::OpenEdge);
  EXPECT_TRUE(r.chains[0].closed && r.chains[1].closed);
}

TEST(PlanMeshOfDomain, FeaturePolylineIsAChainOfMeshEdges) {
  PlanMeshConstraints constraints;
  constraints.features = {{{0.1, 0.1}, {0.5, 0.5}, {0.9, 0.5}}};
  constraints.supported_curves = {{{0.2, 0.8}, {0.8, 0.8}}};
  PlanMeshOptions options;
  options.min_samples = 1500;
  const PlanMeshResult r = plan_mesh_of_domain(square(), constraints, options);
  const MeshEdges edges = mesh_edges(r.mesh.triangles, r.mesh.vertices.rows());
  ASSERT_EQ(r.chains.size(), 6u);  // four sides, one feature, one supported curve
  const ConstraintChain& feature = r.chains[4];
  EXPECT_EQ(feature.kind, ConstraintKind::Feature);
  EXPECT_FALSE(feature.boundary);
  EXPECT_GT(feature.vertices.size(), 10u);  // refined along the way
  EXPECT_NEAR((r.mesh.vertices.row(feature.vertices.front()) - Eigen::RowVector2d(0.1, 0.1)).norm(), 0, 1e-12);
  EXPECT_NEAR((r.mesh.vertices.row(feature.vertices.back()) - Eigen::RowVector2d(0.9, 0.5)).norm(), 0, 1e-12);
  for (size_t k = 0; k + 1 < feature.vertices.size(); ++k) {
    EXPECT_GE(find_edge(edges, feature.vertices[k], feature.vertices[k + 1]), 0);
    const Eigen::Vector2d p = r.mesh.vertices.row(feature.vertices[k]);
    const bool on_first = std::abs(p.x() - p.y()) < 1e-9 && p.x() <= 0.5 + 1e-12;
    const bool on_second = std::abs(p.y() - 0.5) < 1e-9 && p.x() >= 0.5 - 1e-12;
    EXPECT_TRUE(on_first || on_second) << p.transpose();
  }
  const ConstraintChain& curve = r.chains[5];
  EXPECT_EQ(curve.kind, ConstraintKind::SupportedEdge);
  const std::set<int> supported(r.supported.begin(), r.supported.end());
  for (int v : curve.vertices) {
    EXPECT_NEAR(r.mesh.vertices(v, 1), 0.8, 1e-12);
    EXPECT_TRUE(supported.count(v));
  }
}

TEST(PlanMeshOfDomain, DomainWithoutInteriorIsAnInputError) {
  PlanDomain line;
  line.outer = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_THROW(plan_mesh_of_domain(line), InputError);
  PlanDomain two;
  two.outer = {{0, 0}, {1, 0}};
  EXPECT_THROW(plan_mesh_of_domain(two), InputError);
  PlanDomain covered = square();
  covered.holes = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  EXPECT_THROW(plan_mesh_of_domain(covered), InputError);
  PlanMeshConstraints outside;
  outside.features = {{{0.5, 0.5}, {1.5, 0.5}}};
  try {
    plan_mesh_of_domain(square(), outside);
    FAIL() << "a feature leaving the domain was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.element(), "features[0][1]");
  }
}

}  // namespace
}  // namespace voussoir
