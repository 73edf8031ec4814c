// The scale to a height (core/tna/height_scale.h): max_i (a_i + s b_i) = H
// solved exactly, against closed-form roots.

#include <gtest/gtest.h>

#include "core/tna/height_scale.h"

namespace voussoir {
namespace {

TEST(HeightScale, FindsTheRootOfTheUpperEnvelope) {
  // Lines 0 + 2s, 1 + s, 0.5 + 0.5s, and an uncounted 10 + 10s: for H = 3 the
  // envelope's root is at s = 1.5 on line 0 (1 + 1.5 = 2.5 < 3).
  const Eigen::VectorXd a = (Eigen::VectorXd(4) << 0, 1, 0.5, 10).finished();
  const Eigen::VectorXd b = (Eigen::VectorXd(4) << 2, 1, 0.5, 10).finished();
  const std::vector<bool> counted = {true, true, true, false};
  const HeightScaleResult result = solve_height_scale(a, b, counted, 3);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_DOUBLE_EQ(result.s, 1.5);
  EXPECT_EQ(result.highest_vertex, 0);
  // For H = 1.5 line 1 is on top: s = 0.5 (line 0 gives 1).
  const HeightScaleResult low = solve_height_scale(a, b, counted, 1.5);
  ASSERT_TRUE(low.success);
  EXPECT_DOUBLE_EQ(low.s, 0.5);
  EXPECT_EQ(low.highest_vertex, 1);
}

TEST(HeightScale, EndsOnManyLines) {
  // Tangents of the convex 1/s... here lines a_i = -i^2, b_i = 2i: envelope
  // max_i (2 i s - i^2) touches s^2 at s = i; for H = 30.25 the root is on the
  // line of i = 5 or 6 and exact: 2 i s - i^2 = H.
  const int n = 50;
  Eigen::VectorXd a(n), b(n);
  for (int i = 0; i < n; ++i) a(i) = -double(i) * i, b(i) = 2.0 * i;
  const HeightScaleResult result = solve_height_scale(a, b, std::vector<bool>(n, true), 30.25);
  ASSERT_TRUE(result.success) << result.message;
  const int top = result.highest_vertex;
  EXPECT_NEAR(a(top) + b(top) * result.s, 30.25, 1e-12);
  for (int i = 0; i < n; ++i) EXPECT_LE(a(i) + b(i) * result.s, 30.25 + 1e-12);
  EXPECT_LE(result.newton_steps, n);
}

TEST(HeightScale, RefusesHeightsItCannotReach) {
  const Eigen::VectorXd a = (Eigen::VectorXd(2) << 1, 2).finished();
  const std::vector<bool> counted = {true, true};
  EXPECT_FALSE(solve_height_scale(a, Eigen::VectorXd::Ones(2), counted, 1.5).success);  // below z_h
  EXPECT_FALSE(solve_height_scale(a, Eigen::VectorXd::Zero(2), counted, 5).success);    // no load
}

}  // namespace
}  // namespace voussoir
