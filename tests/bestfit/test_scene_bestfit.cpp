// The `voussoir bestfit` job (the command: tests/cli/test_cli_bestfit.cpp):
// output fields, report figures, progress and cancelling, input errors, and
// failures that report the figures they reached.

#include "core/bestfit/scene_bestfit.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <vector>

#include "core/input_error.h"
#include "core/scene_io.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

using test_support::test_path;

const char* kDome = R"json({"vertices": [], "bestfit": {
  "target": {"formula": "0.5*(1 - x^2)*(1 - y^2)"},
  "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.25},
  "supports": {"boundary": "all"}, "max_iterations": 60}})json";

TEST(SceneBestFit, WritesSurfaceDiagramsAndReport) {
  Scene scene = parse_scene(kDome, "dome.json");
  const BestFitResult result = solve_scene_bestfit(scene, "dome.json");
  ASSERT_TRUE(result.success);
  EXPECT_EQ(scene.force_densities.size(), scene.num_edges());
  EXPECT_EQ(scene.target_heights.size(), scene.num_vertices());
  ASSERT_TRUE(scene.force_diagram);
  const ForceDiagram& diagram = *scene.force_diagram;
  EXPECT_EQ(diagram.edges.rows(), scene.num_edges());
  for (Eigen::Index e = 0; e < scene.num_edges(); ++e) {
    const bool supported_edge = std::count(scene.supports.begin(), scene.supports.end(), scene.edges(e, 0)) &&
                                std::count(scene.supports.begin(), scene.supports.end(), scene.edges(e, 1));
    EXPECT_EQ(diagram.edges(e, 0) < 0, supported_edge);
    EXPECT_GE(scene.force_densities(e), 0);
  }
  for (const char* key : {"hausdorff_normalized", "max_relative_residual", "reciprocal_max_angle_deg", "iterations", "seconds"})
    EXPECT_TRUE(scene.report.contains(key)) << key;
  EXPECT_LT(scene.report["hausdorff_normalized"].get<double>(), 0.02);
  EXPECT_LT(scene.report["max_relative_residual"].get<double>(), 1e-8);
  // Round trip through the file format.
  const Scene again = parse_scene(scene_to_json_text(scene), "out.json");
  EXPECT_EQ(again.num_vertices(), scene.num_vertices());
}

TEST(SceneBestFit, ProgressCoversTheStagesAndCancelLeavesTheSceneUnchanged) {
  Scene scene = parse_scene(kDome, "dome.json");
  std::vector<std::pair<double, std::string>> reports;
  SceneBestFitOverrides overrides;
  overrides.progress = [&reports](double fraction, const std::string& stage) {
    reports.push_back({fraction, stage});
    return true;
  };
  ASSERT_TRUE(solve_scene_bestfit(scene, "dome.json", overrides).success);
  ASSERT_FALSE(reports.empty());
  std::set<std::string> stages;
  for (size_t k = 0; k < reports.size(); ++k) {
    stages.insert(reports[k].second);
    EXPECT_GE(reports[k].first, 0.0);
    EXPECT_LE(reports[k].first, 1.0);
    if (k > 0) { EXPECT_GE(reports[k].first, reports[k - 1].first) << "progress went back at report " << k; }
  }
  EXPECT_TRUE(stages.count("least-squares reciprocal diagrams"));
  EXPECT_TRUE(stages.count("descent"));
  EXPECT_TRUE(stages.count("last pass"));

  // Cancel at the fifth descent step: a failure that says so, after few
  // iterations, and the scene keeps its input.
  Scene cancelled = parse_scene(kDome, "dome.json");
  const Scene before = cancelled;
  int descent_steps = 0;
  overrides.progress = [&descent_steps](double, const std::string& stage) {
    return stage != "descent" || ++descent_steps < 5;
  };
  try {
    solve_scene_bestfit(cancelled, "dome.json", overrides);
    ADD_FAILURE() << "a cancelled best-fit must not succeed";
  } catch (const NumericalFailure& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(cancelled_message()), std::string::npos) << message;
    // Figures that were never measured are not reported (as zeros).
    EXPECT_EQ(message.find("hausdorff_normalized"), std::string::npos) << message;
    EXPECT_NE(message.find("no figure measured yet"), std::string::npos) << message;
    EXPECT_NE(message.find("descent steps"), std::string::npos) << message;
  }
  EXPECT_EQ(descent_steps, 5);
  EXPECT_EQ(cancelled.num_vertices(), before.num_vertices());
  EXPECT_EQ(cancelled.report.dump(), before.report.dump());
  EXPECT_FALSE(cancelled.force_diagram);
}

TEST(SceneBestFit, MissingBlockAndBadTargetAreInputErrors) {
  Scene plain = parse_scene(R"json({"vertices": []})json", "plain.json");
  EXPECT_THROW(solve_scene_bestfit(plain, "plain.json"), InputError);
  Scene bad = parse_scene(R"json({"vertices": [], "bestfit": {"target": {"formula": "x +"},
      "domain": {"rectangle": [0, 0, 1, 1], "spacing": 0.3}, "supports": {"boundary": "all"}}})json", "bad.json");
  EXPECT_THROW(solve_scene_bestfit(bad, "bad.json"), InputError);
  // Bad form-diagram options are input errors too.
  for (const char* domain_options : {R"("smoothing": -1)", R"("smoothing": 1.5)", R"("point_refinement": 0)",
                                     R"("point_refinement_radius": -2)", R"("boundary_samples": "some")",
                                     R"("boundary_samples": false)"}) {
    Scene options = parse_scene(std::string(R"json({"vertices": [], "bestfit": {"target": {"formula": "0.3"},
        "domain": {"rectangle": [0, 0, 1, 1], "spacing": 0.3, )json") + domain_options +
                                    R"json(}, "supports": {"boundary": "all"}}})json",
                                "options.json");
    try {
      solve_scene_bestfit(options, "options.json");
      ADD_FAILURE() << "accepted: " << domain_options;
    } catch (const InputError& error) {
      const std::string option = std::string(domain_options).substr(1, std::string(domain_options).find('"', 1) - 1);
      EXPECT_NE(std::string(error.what()).find("bestfit.domain." + option), std::string::npos) << error.what();
    }
  }
}

// A spacing asking for more than kMaxGeneratedVertices is refused before any
// work, naming the file, bestfit.domain.spacing and a spacing that would do;
// one asking for somewhat more than 20000 vertices goes through.
TEST(SceneBestFit, TooFineSpacingIsAnInputErrorNamingTheSpacing) {
  const Scene scene = parse_scene(R"json({"vertices": [], "bestfit": {"target": {"formula": "0.3"},
      "domain": {"rectangle": [0, 0, 100, 50], "spacing": 0.01}, "supports": {"boundary": "all"}}})json",
                                  "huge.json");
  try {
    generate_form_diagram(scene, "huge.json");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "huge.json");
    EXPECT_EQ(error.element(), "bestfit.domain.spacing");
    EXPECT_NE(error.problem().find("form-diagram vertices"), std::string::npos) << error.what();
    EXPECT_NE(error.fix().find("spacing of at least"), std::string::npos) << error.what();
    // The suggested spacing is accepted (the estimate is the bounding box's lattice).
    const double suggested = std::stod(error.fix().substr(error.fix().find("at least") + 9));
    EXPECT_NEAR(100 * 50 / (suggested * suggested * std::sqrt(3.0) / 2), kMaxGeneratedVertices, 0.01 * kMaxGeneratedVertices);
  }
  const FormDiagram fine = generate_form_diagram(scene, "huge.json", std::sqrt(100.0 * 50 / (25000 * std::sqrt(3.0) / 2)));
  EXPECT_GT(fine.vertices.rows(), 20000);
}

// A point support becomes a vertex of the generated form diagram exactly at
// the point, and that vertex is supported.
TEST(SceneBestFit, PointSupportIsAVertexAtThePoint) {
  Scene scene = parse_scene(R"json({"vertices": [], "bestfit": {"target": {"formula": "0.5*(1-x^2)*(1-y^2)"},
      "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.3}, "max_iterations": 40,
      "supports": {"boundary": "all", "points": [[0.137, -0.211]], "tolerance": 1e-9}}})json", "pillar.json");
  const BestFitResult result = solve_scene_bestfit(scene, "pillar.json");
  ASSERT_TRUE(result.success) << result.message;
  int at_point = -1;
  for (Eigen::Index v = 0; v < scene.num_vertices(); ++v)
    if (std::hypot(scene.vertices(v, 0) - 0.137, scene.vertices(v, 1) + 0.211) < 1e-12) at_point = static_cast<int>(v);
  ASSERT_GE(at_point, 0);
  EXPECT_TRUE(std::count(scene.supports.begin(), scene.supports.end(), at_point));
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path.c_str()) << text; }

// A vault without mirror symmetry (so a flipped axis shows), below 0.5.
double dome(double x, double y) { return 0.5 * (1 - x * x) * (1 - y * y) * (0.7 + 0.2 * y + 0.1 * x); }

// A PLY height field (ascii, written here: a 16 x 16 grid over [-1, 1]^2, cells
// split along (i, j)-(i+1, j+1)) is read and fitted: the
// target heights are the mesh's own piecewise-linear interpolation at every
// final vertex (computed here independently), and the fit is self-supporting.
TEST(SceneBestFit, PlyHeightFieldTargetLoadsAndFits) {
  const int n = 16;
  const double h = 2.0 / n;
  const std::string ply = test_path("dome.ply");
  {
    std::ostringstream text;
    text << "ply\nformat ascii 1.0\nelement vertex " << (n + 1) * (n + 1)
         << "\nproperty float64 x\nproperty float64 y\nproperty float64 z\nelement face " << 2 * n * n
         << "\nproperty list uchar int vertex_indices\nend_header\n";
    text.precision(17);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) text << -1 + i * h << " " << -1 + j * h << " " << dome(-1 + i * h, -1 + j * h) << "\n";
    auto index = [&](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        text << "3 " << index(i, j) << " " << index(i + 1, j) << " " << index(i + 1, j + 1) << "\n";
        text << "3 " << index(i, j) << " " << index(i + 1, j + 1) << " " << index(i, j + 1) << "\n";
      }
    write_text(ply, text.str());
  }
  auto interpolated = [&](double x, double y) {
    const int i = std::clamp(static_cast<int>(std::floor((x + 1) / h)), 0, n - 1);
    const int j = std::clamp(static_cast<int>(std::floor((y + 1) / h)), 0, n - 1);
    const double u = (x + 1) / h - i, v = (y + 1) / h - j;
    const double x0 = -1 + i * h, y0 = -1 + j * h;
    const double f00 = dome(x0, y0), f10 = dome(x0 + h, y0), f11 = dome(x0 + h, y0 + h), f01 = dome(x0, y0 + h);
    return u >= v ? f00 + u * (f10 - f00) + v * (f11 - f10) : f00 + u * (f11 - f01) + v * (f01 - f00);
  };
  const std::string json = std::string(R"json({"vertices": [], "bestfit": {"target": {"mesh": ")json") + ply +
                           R"json("}, "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.23},
      "supports": {"boundary": "all"}, "max_iterations": 80}})json";
  Scene scene = parse_scene(json, test_path("ply_scene.json"));
  const BestFitResult result = solve_scene_bestfit(scene, test_path("ply_scene.json"));
  std::filesystem::remove(ply);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(scene.report["target"].get<std::string>().rfind("mesh ", 0), 0u);
  const Eigen::VectorXd& targets = scene.target_heights;
  ASSERT_EQ(targets.size(), scene.num_vertices());
  // The PLY reader keeps float64 properties in double precision.
  for (Eigen::Index v = 0; v < scene.num_vertices(); ++v)
    EXPECT_NEAR(targets(v), interpolated(scene.vertices(v, 0), scene.vertices(v, 1)), 1e-12) << v;
  EXPECT_LT(result.max_relative_residual, 1e-9);
  EXPECT_LT(result.reciprocal_max_angle_deg, 0.01);
  // The scale fit alone brings the surface within a few percent of a dome; the
  // descent only lowers f.
  EXPECT_LE(result.final_energy, result.initial_energy * (1 + 1e-9));
  EXPECT_LT(result.hausdorff_normalized, 0.05);
}

}  // namespace
}  // namespace voussoir

namespace voussoir {
namespace {

// The message of a failed fit (NumericalFailure) when `block` is fitted.
std::string failure_message(const std::string& block) {
  Scene scene = parse_scene(R"json({"vertices": [], "bestfit": )json" + block + "}", "failing.json");
  try {
    solve_scene_bestfit(scene, "failing.json");
  } catch (const NumericalFailure& failure) {
    return failure.what();
  }
  return "";
}

// The failure of the 0.3-spaced dome fitted with the block's `fields` added.
std::string dome_failure(const std::string& fields) {
  return failure_message(R"json({"target": {"formula": "0.5*(1 - x^2)*(1 - y^2)"},
      "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.3}, "supports": {"boundary": "all"}, )json" + fields + "}");
}

// The number after `name ` in `text` (NaN when absent).
double figure(const std::string& text, const std::string& name) {
  const size_t at = text.find(name + " ");
  return at == std::string::npos ? std::nan("") : std::stod(text.substr(at + name.size() + 1));
}

// A failure reports the figures it reached and never a zero it did not
// measure: least-squares diagrams that cannot reach 1e-15 degrees stop with
// an angle, and that angle is the one in the figures; there is no surface
// yet, so no d_H and no residual.
TEST(SceneBestFit, FailureReportsTheFiguresItReachedNotZeros) {
  const std::string message = dome_failure(R"("tolerance_deg": 1e-15)");
  ASSERT_NE(message.find("did not converge"), std::string::npos) << message;
  const size_t stated = message.find("corresponding edges is ");
  ASSERT_NE(stated, std::string::npos) << message;
  const double angle = std::stod(message.substr(stated + 23));
  EXPECT_GT(angle, 0);
  EXPECT_EQ(figure(message, "reciprocal_max_angle_deg"), angle) << message;
  EXPECT_EQ(message.find("hausdorff_normalized"), std::string::npos) << message;
  EXPECT_EQ(message.find("max_relative_residual"), std::string::npos) << message;
  EXPECT_NE(message.find("20000 least-squares reciprocal iterations"), std::string::npos) << message;
  for (const char* name : {"hausdorff_normalized", "max_relative_residual", "reciprocal_max_angle_deg"})
    EXPECT_EQ(message.find(std::string(name) + " 0,"), std::string::npos) << message;

  // A fit farther than max_hausdorff_normalized: the d_H it states is the d_H in the figures.
  const std::string far = dome_failure(R"("max_iterations": 5, "max_hausdorff_normalized": 1e-9)");
  const size_t away = far.find("found is ");
  ASSERT_NE(away, std::string::npos) << far;
  const double distance = std::stod(far.substr(away + 9));
  EXPECT_GT(distance, 1e-9);
  EXPECT_EQ(figure(far, "hausdorff_normalized"), distance) << far;
  EXPECT_GT(figure(far, "max_relative_residual"), -1) << far;
  EXPECT_NE(far.find(" descent steps (step_limit)"), std::string::npos) << far;

  // A result whose residual exceeds max_relative_residual is a failure that
  // states the residual it measured, the same figure as in its figures.
  const std::string unbalanced = dome_failure(R"("max_iterations": 5, "max_relative_residual": 1e-300)");
  const size_t stated_residual = unbalanced.find("max relative residual ");
  ASSERT_NE(stated_residual, std::string::npos) << unbalanced;
  const double residual = std::stod(unbalanced.substr(stated_residual + 22));
  EXPECT_GT(residual, 1e-300);
  EXPECT_LT(residual, 1e-6);
  EXPECT_EQ(figure(unbalanced, "max_relative_residual"), residual) << unbalanced;
  EXPECT_NE(unbalanced.find("(tolerance 1e-300)"), std::string::npos) << unbalanced;
}

}  // namespace
}  // namespace voussoir
