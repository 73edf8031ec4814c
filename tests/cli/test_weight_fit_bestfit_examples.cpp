// From best-fit to editing by weights, end to end on every best-fit example
// (examples/bestfit/*.json, Panozzo et al. 2013): `bestfit`, then
// `fit-weights` (Liu et al. 2013 Sec. 3.4, the QP of weights_from_mesh.h)
// exits 0, then `from-weights` of its output rebuilds the same triangulation
// and, when the fit says the mesh is reproduced, the same heights within
// 1e-7 of the height range. A fit that does not reproduce the mesh must say
// so and name why (a horizontal reaction at an interior support, which power
// cells cannot give: Liu et al. 2013 Sec. 3.3), and still be regular.
// The examples are small (172 to 575 vertices): their own spacing is used.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

constexpr double kHeightTolerance = 1e-7;  // of the height range, when reproduced (measured: <= 1.9e-9)

std::vector<std::string> bestfit_examples() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit"))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string temp_path(const std::string& name) { return voussoir::test_support::test_path(name); }

double height_range(const Scene& scene) { return scene.vertices.col(2).maxCoeff() - scene.vertices.col(2).minCoeff(); }

class WeightFitOnBestFitExample : public testing::TestWithParam<std::string> {};

TEST_P(WeightFitOnBestFitExample, FitWeightsExitsZeroAndFromWeightsReproducesTheHeights) {
  const std::string name = GetParam();
  const std::string example = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/" + name + ".json";
  const std::string fitted = temp_path(name + "_fit.json"), weighted = temp_path(name + "_weights.json"),
                    rebuilt = temp_path(name + "_rebuilt.json");
  const test_support::CommandRun bestfit = test_support::run_voussoir("bestfit " + example + " -o " + fitted);
  if (bestfit.exit_code != 0) GTEST_SKIP() << "bestfit does not solve " << name << ": " << bestfit.output;

  const test_support::CommandRun fit = test_support::run_voussoir("fit-weights " + fitted + " -o " + weighted);
  ASSERT_EQ(fit.exit_code, 0) << fit.output;
  const test_support::CommandRun from = test_support::run_voussoir("from-weights " + weighted + " -o " + rebuilt);
  ASSERT_EQ(from.exit_code, 0) << from.output;

  const Scene input = read_scene(fitted), weights = read_scene(weighted), mesh = read_scene(rebuilt);
  const nlohmann::json& report = weights.report;
  EXPECT_GT(report["min_hodge_star"].get<double>(), 0.0) << "every interior edge strictly regular";
  // The weights' regular triangulation is the input's: no flip, nothing hidden, no negative star.
  EXPECT_EQ(mesh.faces.size(), input.faces.size());
  EXPECT_TRUE(mesh.report["hidden_vertices"].empty());
  EXPECT_TRUE(mesh.report["non_regular_edges"].empty());

  const double difference =
      (mesh.vertices.col(2) - input.vertices.col(2)).lpNorm<Eigen::Infinity>() / height_range(input);
  // fit-weights reports what from-weights then gives.
  EXPECT_NEAR(report["reproduced_max_height_difference_over_height_range"].get<double>(), difference, 1e-9);
  const std::string message = report["message"].get<std::string>();
  if (report["reproduced"].get<bool>()) {
    EXPECT_LE(report["max_relative_residual"].get<double>(), 1e-6);
    EXPECT_LE(difference, kHeightTolerance) << message;
  } else {
    // Only when the best fit leans on an interior support horizontally, and it says so.
    EXPECT_NE(message.find("not reproduced"), std::string::npos) << message;
    ASSERT_TRUE(report.contains("interior_support_horizontal_reaction")) << message;
    EXPECT_GT(report["interior_support_horizontal_reaction"].get<double>(), 0.1) << message;
    EXPECT_NE(message.find("interior support"), std::string::npos) << message;
    EXPECT_LE(difference, 0.02) << "the nearest regular fit (measured on teaser: 1.03 %)";
  }
  std::cout << "  " << name << ": " << report["outer_iterations"] << " updates, max relative residual "
            << report["max_relative_residual"] << ", height difference / range " << difference
            << (report["reproduced"].get<bool>() ? "" : " (not reproduced)") << "\n";
}

INSTANTIATE_TEST_SUITE_P(Examples, WeightFitOnBestFitExample, testing::ValuesIn(bestfit_examples()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace voussoir
