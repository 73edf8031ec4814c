// core/power/augmented_lagrangian_fit.h on a QP small enough to solve by
// hand: min 1/2 ((u0 + u1 - 1)^2 + (u0 - u1)^2) s.t. u1 >= 0.8, u0 >= 0.1.
// Its solution is u = (0.5, 0.8) with multipliers (0.6, 0): the first
// inequality active, the second not.

#include "core/power/augmented_lagrangian_fit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace voussoir {
namespace {

AffineRow row(double constant, std::vector<int> vertices, std::vector<double> coefficients) {
  return {constant, std::move(vertices), std::move(coefficients)};
}

ScaledFit small_qp() {
  ScaledFit fit;
  fit.num_parameters = 2;
  fit.equilibrium_rows = {row(-1, {0, 1}, {1, 1}), row(0, {0, 1}, {1, -1})};
  // The third row is an edge without a constraint (a boundary edge).
  fit.constraint_rows = {row(-0.8, {1}, {1}), row(-0.1, {0}, {1}), row(5, {0}, {1})};
  fit.is_constraint = {1, 1, 0};
  fit.is_equality = {0, 0, 0};
  fit.load_scale = 1;
  fit.star_scale = fit.weight_unit = fit.point_unit = fit.mean_squared_length = 1;
  return fit;
}

AugmentedLagrangianPoint origin(double penalty) {
  AugmentedLagrangianPoint point;
  point.parameters = {0, 0};
  point.anchors = {0, 0};
  point.multipliers = {0, 0, 0};
  point.free = {1, 1};
  point.penalty = penalty;
  return point;
}

TEST(AugmentedLagrangianFit, SolvesTheSmallQpWithItsActiveSetAndMultipliers) {
  const ScaledFit fit = small_qp();
  WeightsFromMeshResult result;
  const AugmentedLagrangianSolution solution = augmented_lagrangian_fit(fit, {0, 0}, {}, 1e-14, {}, result);
  ASSERT_TRUE(solution.converged) << result.message;
  const AugmentedLagrangianPoint& point = solution.point;
  EXPECT_NEAR(point.parameters[0], 0.5, 1e-9);
  EXPECT_NEAR(point.parameters[1], 0.8, 1e-9);
  // Active: u1 >= 0.8 holds with equality and carries lambda = d f / d u1 = 0.6.
  EXPECT_NEAR(point.multipliers[0], 0.6, 1e-7);
  // Inactive: u0 = 0.5 > 0.1, so its multiplier is exactly zero.
  EXPECT_EQ(point.multipliers[1], 0.0);
  EXPECT_EQ(point.multipliers[2], 0.0);
  // KKT stationarity: grad f = (r1 + r2, r1 - r2) = (0, 0.6) = lambda_0 (0, 1).
  EXPECT_LE(result.kkt_residual, 1e-7);
  EXPECT_NEAR(kkt_residual(fit, point, 1e-12), result.kkt_residual, 1e-15);
  EXPECT_GT(result.outer_iterations, 0);
  EXPECT_EQ(result.newton_steps, result.inner_iterations);
}

TEST(AugmentedLagrangianFit, PinnedParametersKeepTheirStart) {
  const ScaledFit fit = small_qp();
  WeightsFromMeshResult result;
  const AugmentedLagrangianSolution solution = augmented_lagrangian_fit(fit, {0.3, 0}, {0}, 1e-14, {}, result);
  ASSERT_TRUE(solution.converged) << result.message;
  EXPECT_EQ(solution.point.parameters[0], 0.3);
  EXPECT_EQ(solution.point.free, (std::vector<char>{0, 1}));
  // With u0 = 0.3: f(u1) = 1/2 ((u1 - 0.7)^2 + (0.3 - u1)^2) is least at u1 = 0.5 < 0.8,
  // so u1 = 0.8 with lambda = (0.8 - 0.7) - (0.3 - 0.8) = 0.6.
  EXPECT_NEAR(solution.point.parameters[1], 0.8, 1e-9);
  EXPECT_NEAR(solution.point.multipliers[0], 0.6, 1e-7);
}

// Along u = t (1, 1) from 0 with rho = 10:
//   L(t) = 1/2 (2t - 1)^2 + 5 max(0, 0.8 - t)^2 + 5 max(0, 0.1 - t)^2,
// and on [0.1, 0.8] L'(t) = 14 t - 10, so the minimiser is t = 5/7.
TEST(AugmentedLagrangianFit, LineSearchIsExact) {
  const ScaledFit fit = small_qp();
  const AugmentedLagrangianPoint point = origin(10);
  const double t = exact_line_search(fit, point, {1, 1});
  EXPECT_NEAR(t, 5.0 / 7.0, 1e-14);
  auto along = [&](double s, double scale) {
    AugmentedLagrangianPoint moved = point;
    moved.parameters = {s * scale, s * scale};
    return augmented_lagrangian(fit, moved);
  };
  EXPECT_NEAR(along(t, 1), 0.5 * std::pow(2 * t - 1, 2) + 5 * std::pow(0.8 - t, 2), 1e-15);
  EXPECT_LT(along(t, 1), along(t - 1e-4, 1));
  EXPECT_LT(along(t, 1), along(t + 1e-4, 1));
  // A direction four times shorter: the minimiser past the Newton point, 20/7.
  EXPECT_NEAR(exact_line_search(fit, point, {0.25, 0.25}), 20.0 / 7.0, 1e-13);
  // A direction that does not descend: no step.
  EXPECT_EQ(exact_line_search(fit, point, {-1, -1}), 0.0);
  // Still descending at t = 16: the cap.
  EXPECT_EQ(exact_line_search(fit, point, {1e-3, 1e-3}), 16.0);
}

}  // namespace
}  // namespace voussoir
