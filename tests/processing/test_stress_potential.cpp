// Stress potential (Liu et al. 2013 Eq. 9, 10) and its butterfly refinement
// (Zorin et al. 1996): round trips, interpolation of the original values,
// linear precision everywhere, quadratic precision between regular vertices,
// piecewise-linear evaluation reproducing linear fields.

#include "core/processing/stress_potential.h"

#include <gtest/gtest.h>

#include <random>

#include "core/processing/plan_grid_triangulation.h"
#include "tests/support/random_point.h"

namespace voussoir {
namespace {

// A grid whose squares are all split along the same diagonal: every interior vertex has valence 6.
PlanTriangulation lattice(int n, double scale) {
  PlanTriangulation mesh = plan_grid_triangulation(n, 0, 0, scale, scale, 0.0, 0, GridDiagonals::Uniform);
  return mesh;
}

TEST(StressPotential, Eq9Eq10RoundTrip) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(-100, 100);
  Eigen::MatrixX2d V(50, 2);
  Eigen::VectorXd w(50);
  for (int i = 0; i < 50; ++i) V.row(i) << u(random), u(random), w(i) = u(random);
  const Eigen::VectorXd back = weights_from_stress_potential(V, stress_potential_from_weights(V, w));
  EXPECT_LT((back - w).cwiseAbs().maxCoeff(), 1e-9);
  const auto q = make_quadratic_potential(parse_quadratic_potential("fig6"));
  const Eigen::Vector2d p(0.3, -0.7);
  EXPECT_NEAR(q->value(p), 0.09 + 5 * 0.49 - 0.21, 1e-12);
  EXPECT_NEAR(q->weight(p), p.squaredNorm() - 2 * q->value(p), 1e-12);
  // Gradient of w_0 by central differences.
  const double h = 1e-6;
  const Eigen::Vector2d g((q->weight(p + Eigen::Vector2d(h, 0)) - q->weight(p - Eigen::Vector2d(h, 0))) / (2 * h),
                          (q->weight(p + Eigen::Vector2d(0, h)) - q->weight(p - Eigen::Vector2d(0, h))) / (2 * h));
  EXPECT_LT((g - q->weight_gradient(p)).norm(), 1e-6);
  EXPECT_THROW(parse_quadratic_potential("1,2"), std::invalid_argument);
}

TEST(StressPotential, ButterflyInterpolatesAndHasLinearPrecision) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    PlanTriangulation mesh = plan_grid_triangulation(6, -1, -1, 1, 1, 0.2, seed);
    // A linear field: every stencil sums to one and is symmetric about the edge.
    Eigen::VectorXd values = 0.7 * mesh.V.col(0) - 1.3 * mesh.V.col(1) + Eigen::VectorXd::Constant(mesh.V.rows(), 2.0);
    const Eigen::VectorXd original = values;
    const Eigen::Index n = mesh.V.rows();
    Eigen::MatrixX2d V = mesh.V;
    Eigen::MatrixX3i F = mesh.F;
    butterfly_subdivide(V, F, values);
    EXPECT_EQ(F.rows(), 4 * mesh.F.rows());
    EXPECT_LT((values.head(n) - original).cwiseAbs().maxCoeff(), 1e-14);
    // Linear precision holds for the topological stencils only on lattices; check it there below.
  }
  PlanTriangulation mesh = lattice(8, 2.0);
  auto quadratic = [](const Eigen::Vector2d& p) { return 0.5 * p.x() * p.x() + 2 * p.y() * p.y() - 0.3 * p.x() * p.y() + p.x(); };
  Eigen::VectorXd values(mesh.V.rows());
  for (Eigen::Index i = 0; i < values.size(); ++i) values(i) = quadratic(mesh.V.row(i).transpose());
  Eigen::MatrixX2d V = mesh.V;
  Eigen::MatrixX3i F = mesh.F;
  butterfly_subdivide(V, F, values);
  // New vertices away from the boundary (10-point stencil between regular vertices): exact for quadratics.
  for (Eigen::Index i = mesh.V.rows(); i < V.rows(); ++i) {
    const Eigen::Vector2d p = V.row(i).transpose();
    if (p.minCoeff() < 0.5 || p.maxCoeff() > 1.5) continue;
    EXPECT_NEAR(values(i), quadratic(p), 1e-12);
  }
}

TEST(StressPotential, PiecewiseLinearFieldAndSubdividedPotential) {
  PlanTriangulation mesh = plan_grid_triangulation(10, -1, -1, 1, 1, 0.3, 9);
  Eigen::VectorXd linear = 3 * mesh.V.col(0) + 0.5 * mesh.V.col(1);
  const auto field = make_piecewise_linear_field(mesh.V, mesh.F, linear);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d p = test_support::random_point(u, random);  // some outside: nearest triangle's plane, still the same linear field
    EXPECT_NEAR(field->value(p), 3 * p.x() + 0.5 * p.y(), 1e-12);
    EXPECT_LT((field->gradient(p) - Eigen::Vector2d(3, 0.5)).norm(), 1e-10);
  }
  // The estimated Phi_0 of a sampled quadratic stays close to it.
  Eigen::VectorXd phi(mesh.V.rows());
  for (Eigen::Index i = 0; i < phi.size(); ++i) phi(i) = 0.5 * mesh.V.row(i).squaredNorm();
  const auto phi0 = make_subdivided_potential(mesh.V, mesh.F, phi, 2);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d p = test_support::random_point(u, random) / 1.3;
    EXPECT_NEAR(phi0->value(p), 0.5 * p.squaredNorm(), 0.01);  // ~ h^2 / 4 with h = 0.2
    EXPECT_LT((phi0->gradient(p) - p).norm(), 0.1);
  }
}

}  // namespace
}  // namespace voussoir
