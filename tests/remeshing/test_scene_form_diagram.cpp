// The `voussoir form-diagram` job (core/remeshing/scene_form_diagram.h) on
// the best-fit examples: Gamma_+ is a valid planar graph whose edges follow
// the cross field, whose chains lie on the open edges, with supports
// selected and the field written, and it reads back as a scene.

#include "core/remeshing/scene_form_diagram.h"

#include <gtest/gtest.h>

#include <string>

#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

std::string example(const std::string& name) {
  return std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/" + name + ".json";
}

struct ExampleCase {
  const char* name;
  // Issue 12 item 7's quad share of at least 90 % over every cell of Gamma_+
  // holds on this example with these settings (docs/form-diagrams.md, Edge
  // lengths and the faces of Gamma). Measured at the defaults: Stairs (t)
  // 99.8, saddle 98.9, Stairs (b) 98.4, Tristar 93.4 % (the last two since
  // the anticlastic part ratio, docs/form-diagrams.md, The Stairs:
  // anticlastic parts); short: Spiral 88.5, Db. torus 83.2, Teaser 80.5,
  // Jeronimos 76.5, Bumps 73.6 %.
  bool quad_share_holds;
  double supported_edge_weight = 0;
  double anticlastic_threshold = 1e-4;
  // The headline figure, the share over the faces of Gamma (the cells on
  // supported edges left out, Panozzo Sec. 4.2), is at least 90 %: at the
  // defaults on all but Bumps (85.2 %) and the Db. torus (88.0 %), with the
  // T-junction retraction (docs/form-diagrams.md, T-junction retraction).
  bool gamma_share_holds = true;
  // 90 % of the edges are 0.6-1.5 h long: at the defaults on all but Bumps
  // (85.3 %), the Db. torus (88.9 %) and Jeronimos (88.7 %).
  bool lengths_hold = true;
};

class FormDiagramOnExample : public testing::TestWithParam<ExampleCase> {};

TEST_P(FormDiagramOnExample, IsAValidFieldAlignedDiagram) {
  const std::string path = example(GetParam().name);
  Scene scene = read_scene(path);
  SceneFormDiagramOverrides overrides;
  overrides.pattern = FormDiagramPattern::ForceFlow;
  overrides.supported_edge_weight = GetParam().supported_edge_weight;
  overrides.anticlastic_threshold = GetParam().anticlastic_threshold;
  const SceneFormDiagramResult result = solve_scene_form_diagram(scene, path, overrides);
  const QuadMeshQuality& q = result.quality;
  EXPECT_EQ(q.crossing_edges, 0);
  EXPECT_GT(q.smallest_face_area, 0);
  EXPECT_LE(q.chain_distance, 1e-12);
  // Panozzo Sec. 4.2 goals for the edges' alignment with the field (away from singularities).
  EXPECT_LE(q.angle_mean_degrees, 5.0);
  EXPECT_LE(q.angle_p95_degrees, 12.0);
  if (GetParam().quad_share_holds) EXPECT_GE(q.quad_share, 0.9);
  else EXPECT_GT(q.quad_share, 0.7);
  // The faces of Gamma are the cells with no supported edge.
  EXPECT_LT(result.gamma_faces.faces, q.faces);
  EXPECT_LE(result.gamma_faces.quads, q.quads);
  if (GetParam().gamma_share_holds) EXPECT_GE(result.gamma_faces.quad_share, 0.9);
  else EXPECT_GT(result.gamma_faces.quad_share, 0.8);
  if (GetParam().lengths_hold) EXPECT_GE(q.length_share_in_range, 0.9);
  else EXPECT_GT(q.length_share_in_range, 0.8);
  EXPECT_EQ(result.spec.supported_edge_weight, GetParam().supported_edge_weight);
  EXPECT_EQ(result.spec.anticlastic_threshold, GetParam().anticlastic_threshold);
  // About the paper's 500 vertices.
  EXPECT_GT(result.vertices, 350);
  EXPECT_LT(result.vertices, 700);
  EXPECT_FALSE(scene.supports.empty());
  ASSERT_TRUE(scene.field.has_value());
  EXPECT_EQ(scene.field->symmetry, 4);
  EXPECT_EQ(scene.field->points.rows(), result.field.mesh.triangles.rows());
  EXPECT_EQ(static_cast<int>(scene.field->singularities.size()), result.field.report.singularities);
  // Every vertex of Gamma_+ lies in the plan, its z on the target; faces CCW.
  const Eigen::VectorXd heights = read_target_spec(bestfit_block(scene, path), path).target->heights(scene.vertices.leftCols<2>());
  EXPECT_LE((scene.vertices.col(2) - heights).cwiseAbs().maxCoeff(), 1e-12);
  for (const auto& face : scene.faces) {
    double twice = 0;
    for (size_t k = 0; k < face.size(); ++k) {
      const auto a = scene.vertices.row(face[k]), b = scene.vertices.row(face[(k + 1) % face.size()]);
      twice += a.x() * b.y() - a.y() * b.x();
    }
    EXPECT_GT(twice, 0);
  }
  // Round trip through the scene format keeps the diagram and the field.
  const Scene again = parse_scene(scene_to_json_text(scene), "again.json");
  EXPECT_EQ(again.faces, scene.faces);
  ASSERT_TRUE(again.field.has_value());
  EXPECT_EQ(again.field->angles, scene.field->angles);
  EXPECT_EQ(again.report["form_diagram"]["pattern"], "force-flow");
}

INSTANTIATE_TEST_SUITE_P(Examples, FormDiagramOnExample,
                         testing::Values(ExampleCase{"saddle_open_edges", true}, ExampleCase{"stairs_straight", true},
                                         ExampleCase{"stairs_smooth", true}, ExampleCase{"tristar", true},
                                         ExampleCase{"spiral", false}, ExampleCase{"teaser", false},
                                         ExampleCase{"bumps", false, 0, 1e-4, false, false},
                                         ExampleCase{"double_torus", false, 0, 1e-4, false, false},
                                         ExampleCase{"jeronimos", false, 0, 1e-4, true, false}),
                         [](const testing::TestParamInfo<ExampleCase>& info) { return std::string(info.param.name); });

// The supported-edge heuristic at weight 1: Stairs (b) 90.4 % of the cells
// quads; Spiral 88.3 % of the cells and 88.0 % of the faces of Gamma.
INSTANTIATE_TEST_SUITE_P(SupportedEdges, FormDiagramOnExample,
                         testing::Values(ExampleCase{"stairs_smooth", true, 1.0},
                                         ExampleCase{"spiral", false, 1.0, 1e-4, false}),
                         [](const testing::TestParamInfo<ExampleCase>& info) { return std::string(info.param.name); });

// With weight 1 and heuristic 2 only where K < -0.03 (largest |k|)^2: 90 %
// of the cells are quads on six examples (short: Spiral 89.9, Bumps 87.1,
// Teaser 85.6 %), 90 % of the faces of Gamma on seven (short: Spiral 89.5,
// Bumps 88.0 %), and the lengths hold on all nine.
INSTANTIATE_TEST_SUITE_P(
    StrongAnticlasticOnly, FormDiagramOnExample,
    testing::Values(ExampleCase{"saddle_open_edges", true, 1.0, 0.03}, ExampleCase{"stairs_straight", true, 1.0, 0.03},
                    ExampleCase{"stairs_smooth", true, 1.0, 0.03}, ExampleCase{"tristar", true, 1.0, 0.03},
                    ExampleCase{"spiral", false, 1.0, 0.03, false}, ExampleCase{"teaser", false, 1.0, 0.03},
                    ExampleCase{"bumps", false, 1.0, 0.03, false}, ExampleCase{"double_torus", true, 1.0, 0.03},
                    ExampleCase{"jeronimos", true, 1.0, 0.03}),
    [](const testing::TestParamInfo<ExampleCase>& info) { return std::string(info.param.name); });

TEST(FormDiagram, ARectangleWithTwoParallelOpenEdgesIsARegularGrid) {
  Scene scene = parse_scene(R"json({"vertices": [], "bestfit": {
    "target": {"formula": "0.5*(1 - y^2)"},
    "domain": {"rectangle": [-1, -1, 1, 1]},
    "supports": {"segments": [[[-1, -1], [1, -1]], [[-1, 1], [1, 1]]]}}})json", "rectangle.json");
  SceneFormDiagramOverrides overrides;
  overrides.pattern = FormDiagramPattern::ForceFlow;
  overrides.heuristics = FieldHeuristics::OpenEdges;
  const SceneFormDiagramResult result = solve_scene_form_diagram(scene, "rectangle.json", overrides);
  EXPECT_EQ(result.field.report.singularities, 0);
  EXPECT_GT(result.quality.quad_share, 0.95);
  EXPECT_LE(result.quality.angle_p95_degrees, 1.0);
  EXPECT_GT(result.quality.valence4_share, 0.95);
}

// Heuristic 2 by part (core/fields/anticlastic_parts.h) at form-diagram's
// default P = 2/3: both ends of Stairs (t) are weakly anticlastic parts and
// are left free, so only its specks (< 0.1 % of M) stay soft; at P = 0 every
// anticlastic triangle is soft, as the paper lists them.
TEST(FormDiagram, TheStairsWeaklyAnticlasticEndsAreLeftFreeByDefault) {
  const std::string path = example("stairs_straight");
  Scene scene = read_scene(path);
  SceneFormDiagramOverrides overrides;
  overrides.pattern = FormDiagramPattern::ForceFlow;
  const SceneFormDiagramResult by_part = solve_scene_form_diagram(scene, path, overrides);
  EXPECT_EQ(by_part.spec.anticlastic_part_ratio, 2.0 / 3);
  const auto& report = scene.report["form_diagram"];
  EXPECT_EQ(report["anticlastic_part_ratio"].get<double>(), 2.0 / 3);
  EXPECT_GE(report["anticlastic_parts"].get<int>(), 2);
  EXPECT_EQ(report["anticlastic_parts_left_free"].get<int>(), 2);
  EXPECT_LT(by_part.field.report.soft, 10);
  Scene every = read_scene(path);
  overrides.anticlastic_part_ratio = 0;
  const SceneFormDiagramResult paper = solve_scene_form_diagram(every, path, overrides);
  EXPECT_EQ(every.report["form_diagram"]["anticlastic_parts_left_free"].get<int>(), 0);
  EXPECT_GT(paper.field.report.soft, 10000);  // half of M's triangles
}

TEST(FormDiagram, BadOptionsAreInputErrorsNamingTheElement) {
  // The saddle with bestfit.domain.KEY = value must be refused naming the element.
  auto refused = [](const char* key, const nlohmann::json& value) {
    Scene bad = read_scene(example("saddle_open_edges"));
    bad.extra["bestfit"]["domain"][key] = value;
    try {
      solve_scene_form_diagram(bad, "saddle.json");
      ADD_FAILURE() << key << " = " << value << " was accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(std::string("bestfit.domain.") + key), std::string::npos)
          << error.what();
    }
  };
  refused("pattern", "spiderweb");
  refused("anticlastic_threshold", 1.5);
  refused("anticlastic_part_ratio", 1.5);
  Scene huge = read_scene(example("saddle_open_edges"));
  try {
    SceneFormDiagramOverrides overrides;
    overrides.pattern = FormDiagramPattern::ForceFlow;
    overrides.edge_length = 1e-5;
    solve_scene_form_diagram(huge, "saddle.json", overrides);
    ADD_FAILURE() << "an edge length making more than 1M vertices was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("use an edge length of at least"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace voussoir
