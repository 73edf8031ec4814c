// What best-fit starts from (core/bestfit/bestfit_start.h): the generated
// form diagram, the supports and the target's heights on it are the ones the
// fit itself uses, and a malformed block is an InputError naming its element.

#include "core/bestfit/bestfit_start.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/bestfit/scene_bestfit.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

const char* kPointSupportedDome = R"json({"vertices": [], "bestfit": {
  "target": {"formula": "0.5*(1 - x^2)*(1 - y^2)"},
  "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.25},
  "supports": {"boundary": "all", "points": [[0.3, 0.2]], "tolerance": 1e-9}, "max_iterations": 30}})json";

TEST(BestFitStart, PreviewIsTheFitsDiagramWithTheTargetsHeights) {
  const Scene scene = parse_scene(kPointSupportedDome, "dome.json");
  const BestFitPreview preview = preview_scene_bestfit(scene, "dome.json");
  const FormDiagram generated = generate_form_diagram(scene, "dome.json");
  ASSERT_GT(preview.start.plan.rows(), 20);
  EXPECT_TRUE(preview.start.plan == generated.vertices);
  EXPECT_EQ(preview.start.faces, generated.faces);
  ASSERT_EQ(preview.target_heights.size(), preview.start.plan.rows());
  for (Eigen::Index v = 0; v < preview.start.plan.rows(); ++v) {
    const double x = preview.start.plan(v, 0), y = preview.start.plan(v, 1);
    EXPECT_NEAR(preview.target_heights[v], 0.5 * (1 - x * x) * (1 - y * y), 1e-15) << v;
  }
  // "boundary": "all" supports every boundary vertex, and the pillar is a supported vertex at its point.
  std::set<int> boundary;
  for (const auto& loop : preview.start.boundary_loops) boundary.insert(loop.begin(), loop.end());
  const std::set<int> supports(preview.start.supports.begin(), preview.start.supports.end());
  for (int v : boundary) EXPECT_TRUE(supports.count(v)) << v;
  ASSERT_EQ(supports.size(), boundary.size() + 1);
  for (int v : supports)
    if (!boundary.count(v)) EXPECT_LT(std::hypot(preview.start.plan(v, 0) - 0.3, preview.start.plan(v, 1) - 0.2), 1e-12);
  EXPECT_NE(preview.target.find("0.5*(1 - x^2)"), std::string::npos) << preview.target;

  // The fit starts from the same diagram and supports (its plan stays on a triangle lattice).
  Scene fitted = scene;
  ASSERT_TRUE(solve_scene_bestfit(fitted, "dome.json").success);
  EXPECT_EQ(fitted.faces, preview.start.faces);
  EXPECT_EQ(fitted.supports, preview.start.supports);
}

TEST(BestFitStart, MeshTargetIsReadBesideTheSceneFile) {
  const std::string path = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/mesh_target.json";
  const BestFitPreview preview = preview_scene_bestfit(read_scene(path), path);
  ASSERT_GT(preview.target_heights.size(), 0);
  EXPECT_GT(preview.target_heights.maxCoeff(), 0.1);
  EXPECT_TRUE(preview.target_heights.allFinite());
}

TEST(BestFitStart, MissingOrMalformedBlocksAreInputErrors) {
  EXPECT_THROW(preview_scene_bestfit(parse_scene(R"({"vertices": []})", "plain.json"), "plain.json"), InputError);
  try {
    preview_scene_bestfit(parse_scene(R"json({"vertices": [], "bestfit": {"target": {"formula": "x +"},
        "domain": {"rectangle": [0, 0, 1, 1], "spacing": 0.3}, "supports": {"boundary": "all"}}})json", "bad.json"),
                          "bad.json");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "bad.json");
    EXPECT_EQ(error.element(), "bestfit.target.formula");
  }
  // Vertices without faces: the given form diagram is incomplete.
  EXPECT_THROW(preview_scene_bestfit(parse_scene(R"json({"vertices": [[0, 0], [1, 0], [0, 1]], "bestfit": {
      "target": {"formula": "0"}, "supports": {"boundary": "all"}}})json", "nofaces.json"), "nofaces.json"),
               InputError);
}

}  // namespace
}  // namespace voussoir
