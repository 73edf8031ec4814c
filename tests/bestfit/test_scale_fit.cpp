// Scale fit (Panozzo et al. 2013 Eq. 15-17): exact on a scaled
// self-supporting target; r <= 0 reported.

#include "core/bestfit/scale_fit.h"

#include <gtest/gtest.h>

#include <random>

#include "core/bestfit/form_diagram_grid.h"
#include "core/network.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

TEST(ScaleFit, ExactOnScaledSelfSupportingTarget) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(0.2, 3.0);
  for (double scale : {1e-3, 0.5, 1.0, 7.0, 1e4}) {
    const FormDiagram grid = rectangle_grid(0, 0, 3, 2, 9, 6);
    const Eigen::MatrixX2i edges = edges_from_faces(grid.faces);
    const int n = static_cast<int>(grid.vertices.rows());
    std::vector<bool> supported(n, false);
    Eigen::VectorXd support_heights = Eigen::VectorXd::Zero(n);
    for (int v : grid.boundary_loops[0]) supported[v] = true, support_heights(v) = 0.3 * grid.vertices(v, 0);
    Eigen::VectorXd w(edges.rows()), loads(n);
    for (Eigen::Index e = 0; e < w.size(); ++e) w(e) = uniform(random);
    for (int v = 0; v < n; ++v) loads(v) = uniform(random);
    // The target stands with densities w / scale.
    const auto target = solve_vertical_equilibrium(edges, supported, w / scale, loads, support_heights);
    ASSERT_TRUE(target.success);
    FitObjective objective(n, edges, supported);
    const ScaleFitResult fit = scale_fit(objective, w, loads, target.heights);
    ASSERT_TRUE(fit.success) << fit.message;
    EXPECT_NEAR(fit.scale, scale, 1e-10 * scale);
    EXPECT_LT((fit.heights - target.heights).cwiseAbs().maxCoeff(), 1e-10 * (1 + target.heights.cwiseAbs().maxCoeff()));
    EXPECT_LT(fit.energy, 1e-20 * (1 + target.heights.squaredNorm()));
  }
}

TEST(ScaleFit, OptimalAmongScales) {
  const FormDiagram grid = rectangle_grid(0, 0, 1, 1, 5, 5);
  const Eigen::MatrixX2i edges = edges_from_faces(grid.faces);
  const int n = static_cast<int>(grid.vertices.rows());
  std::vector<bool> supported(n, false);
  for (int v : grid.boundary_loops[0]) supported[v] = true;
  Eigen::VectorXd targets(n);
  for (int v = 0; v < n; ++v)
    targets(v) = supported[v] ? 0.0 : 0.4 + 0.1 * std::sin(7 * grid.vertices(v, 0));  // not self-supporting
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(edges.rows()), loads = Eigen::VectorXd::Ones(n);
  FitObjective objective(n, edges, supported);
  const ScaleFitResult fit = scale_fit(objective, w, loads, targets);
  ASSERT_TRUE(fit.success);
  for (double factor : {0.9, 0.99, 1.01, 1.1}) {
    const auto other = solve_vertical_equilibrium(edges, supported, w / (fit.scale * factor), loads, targets);
    double energy = 0;
    for (int v = 0; v < n; ++v)
      if (!supported[v]) energy += std::pow(other.heights(v) - targets(v), 2);
    EXPECT_GT(energy, fit.energy);
  }
}

TEST(ScaleFit, TargetBelowSupportsIsReported) {
  const FormDiagram grid = rectangle_grid(0, 0, 1, 1, 4, 4);
  const Eigen::MatrixX2i edges = edges_from_faces(grid.faces);
  const int n = static_cast<int>(grid.vertices.rows());
  std::vector<bool> supported(n, false);
  for (int v : grid.boundary_loops[0]) supported[v] = true;
  Eigen::VectorXd targets = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < n; ++v)
    if (!supported[v]) targets(v) = -1;  // a hanging shape: tension
  FitObjective objective(n, edges, supported);
  const ScaleFitResult fit = scale_fit(objective, Eigen::VectorXd::Ones(edges.rows()), Eigen::VectorXd::Ones(n), targets);
  EXPECT_FALSE(fit.success);
  EXPECT_NE(fit.message.find("not positive"), std::string::npos);
}

}  // namespace
}  // namespace voussoir
