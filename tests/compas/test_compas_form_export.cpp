// Writing scenes as COMPAS form diagrams: scene -> COMPAS -> scene is exact
// (the same scene text), a file written by compas_tna comes back with its keys,
// unloaded faces and attributes, edges on no face get COMPAS's tree face, and
// a scene that is no COMPAS mesh is refused with the element named.

#include "core/compas/compas_form_export.h"

#include <gtest/gtest.h>

#include "core/compas/compas_form_import.h"
#include "core/compas/form_pattern.h"
#include "core/input_error.h"
#include "core/scene_equilibrium.h"
#include "core/scene_io.h"
#include "tests/support/source_paths.h"

namespace voussoir {
namespace {

using nlohmann::json;

using test_support::compas_data_path;

Scene through_compas_form_diagram(const Scene& scene, CompasExportSummary* summary = nullptr) {
  const std::string text = compas_text_from_scene(scene, "scene.json", summary);
  return scene_from_compas_json(parse_json_text(text, "form.json"), "form.json");
}

// The scene without its `compas` record (which a first export-import adds).
std::string scene_text_without_record(Scene scene) {
  scene.compas.reset();
  return scene_to_json_text(scene);
}

Scene varied_grid() {
  FormPatternOptions options;
  options.ortho.nx = 5;
  options.ortho.ny = 3;
  options.ortho.supports = PatternSupports::All;
  Scene scene = form_pattern_scene(options);
  scene.report = json::object();
  scene.loads.resize(scene.num_vertices());
  for (int i = 0; i < scene.num_vertices(); ++i) scene.loads(i) = 0.1 + 0.37 * i + 1e-13 * i * i;
  for (int e = 0; e < scene.num_edges(); ++e) scene.force_densities(e) = 1.0 / 3.0 + 0.01 * e;
  for (int i = 0; i < scene.num_vertices(); ++i) scene.vertices(i, 2) = std::sin(0.3 * i);
  return scene;
}

// t goes out and comes back exactly; after a self-weight solve pz is the fixed
// loads (compas_tna adds its self-weight to pz), not the loads with it.
TEST(CompasFormExport, ThicknessRoundTripsAndPzIsTheFixedLoads) {
  Scene grid = varied_grid();
  grid.thickness.resize(grid.num_vertices());
  for (int i = 0; i < grid.num_vertices(); ++i) grid.thickness(i) = 0.2 + 0.1 * i + 1e-13 * i * i;
  EXPECT_EQ(scene_text_without_record(through_compas_form_diagram(grid)), scene_to_json_text(grid));

  const std::string path = compas_data_path("grid_thickness_solved.json");
  const json file = parse_json_text(read_input_file(path), path);
  Scene scene = scene_from_compas_json(file, path);
  const Eigen::VectorXd pz = scene.loads, thickness = scene.thickness;
  SceneEquilibriumOptions options;
  options.self_weight = SelfWeightOptions{};
  options.self_weight->density = 2;
  solve_scene_equilibrium(scene, path, options);
  ASSERT_GT((scene.loads - pz).maxCoeff(), 0.1);
  const json written = parse_json_text(compas_text_from_scene(scene, "scene.json"), "form.json");
  for (int i = 0; i < scene.num_vertices(); ++i) {
    const json& attributes = written["data"]["vertex"][std::to_string(scene.compas->vertex_keys[i])];
    EXPECT_EQ(attributes["t"].get<double>(), thickness(i));
    EXPECT_NEAR(attributes["pz"].get<double>(), pz(i), 1e-15);
  }
  const Scene back = scene_from_compas_json(written, "form.json");
  EXPECT_EQ(back.thickness, thickness);
  EXPECT_EQ(back.self_weight_loads.size(), 0);
  EXPECT_EQ(back.vertices, scene.vertices);
}

TEST(CompasFormExport, SceneToCompasToSceneIsExact) {
  const Scene grid = varied_grid();
  EXPECT_EQ(scene_text_without_record(through_compas_form_diagram(grid)), scene_to_json_text(grid));

  // Edges a subset of the face sides (supported boundary edges left out, as
  // compas_tna's update_boundaries does): explicit edges, still exact.
  Scene subset = grid;
  const std::vector<bool> supported = subset.supported_mask();
  std::vector<int> kept;
  for (int e = 0; e < subset.num_edges(); ++e)
    if (!(supported[subset.edges(e, 0)] && supported[subset.edges(e, 1)])) kept.push_back(e);
  Eigen::MatrixX2i edges(static_cast<Eigen::Index>(kept.size()), 2);
  Eigen::VectorXd q(static_cast<Eigen::Index>(kept.size()));
  for (size_t k = 0; k < kept.size(); ++k) {
    edges.row(static_cast<Eigen::Index>(k)) = subset.edges.row(kept[k]);
    q(static_cast<Eigen::Index>(k)) = subset.force_densities(kept[k]);
  }
  subset.edges = edges;
  subset.force_densities = q;
  subset.edges_from_file = true;
  CompasExportSummary summary;
  EXPECT_EQ(scene_text_without_record(through_compas_form_diagram(subset, &summary)), scene_to_json_text(subset));
  EXPECT_EQ(summary.non_edges, grid.num_edges() - subset.num_edges());
  EXPECT_FALSE(summary.kept_record);
}

TEST(CompasFormExport, EdgesOnNoFaceGetTheTreeFaceCompasMakes) {
  FormPatternOptions options;
  options.kind = PatternKind::Arch;
  options.arch.n = 6;
  Scene arch = form_pattern_scene(options);
  arch.report = json::object();
  arch.loads = Eigen::VectorXd::Ones(6);
  CompasExportSummary summary;
  const std::string text = compas_text_from_scene(arch, "arch.json", &summary);
  EXPECT_EQ(summary.tree_faces, 1);
  const json form = json::parse(text);
  EXPECT_EQ(form["data"]["face"]["0"], json({0, 1, 2, 3, 4, 5, 4, 3, 2, 1}));  // as compas_tna's create_arch
  EXPECT_EQ(scene_text_without_record(scene_from_compas_json(form, "arch.json")), scene_to_json_text(arch));
}

TEST(CompasFormExport, CompasFileComesBackWithKeysFacesAndAttributes) {
  for (const char* name : {"grid_solved.json", "dome_oculus_solved.json", "arch_solved.json", "pattern_fan.json"}) {
    SCOPED_TRACE(name);
    const std::string path = compas_data_path(name);
    const json original = parse_json_text(read_input_file(path), path);
    const Scene scene = scene_from_compas_json(original, path);
    CompasExportSummary summary;
    const json written = json::parse(compas_text_from_scene(scene, "scene.json", &summary));
    EXPECT_TRUE(summary.kept_record);
    EXPECT_EQ(written["dtype"], original["dtype"]);
    EXPECT_EQ(written["guid"], original["guid"]);
    const json &a = original["data"], &b = written["data"];
    EXPECT_EQ(b["face"], a["face"]);
    EXPECT_EQ(b["max_vertex"], a["max_vertex"]);
    EXPECT_EQ(b["max_face"], a["max_face"]);
    // Every attribute the file gave is written again with the same value.
    for (const char* table : {"vertex", "edgedata", "facedata"})
      for (auto item = a[table].begin(); item != a[table].end(); ++item)
        for (auto attribute = item.value().begin(); attribute != item.value().end(); ++attribute)
          EXPECT_EQ(b[table][item.key()][attribute.key()], attribute.value()) << table << " " << item.key() << " "
                                                                                << attribute.key();
    // And a second round changes nothing.
    const Scene again = scene_from_compas_json(written, "written.json");
    EXPECT_EQ(scene_to_json_text(again), scene_to_json_text(scene));
  }
}

TEST(CompasFormExport, RecordThatNoLongerFitsIsLeftOut) {
  const std::string path = compas_data_path("grid_solved.json");
  Scene scene = scene_from_compas_json(parse_json_text(read_input_file(path), path), path);
  scene.faces.pop_back();  // the scene changed: one key per face no longer holds
  CompasExportSummary summary;
  const json written = json::parse(compas_text_from_scene(scene, "scene.json", &summary));
  EXPECT_FALSE(summary.kept_record);
  EXPECT_TRUE(written["data"]["vertex"].contains("0"));  // keys are the indices again
  EXPECT_FALSE(written.contains("guid"));
}

std::string export_error(const Scene& scene) {
  try {
    compas_text_from_scene(scene, "bad.json");
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "bad.json");
    return error.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(CompasFormExport, ScenesThatAreNoCompasMeshAreRefused) {
  Scene loop;
  loop.vertices = Eigen::MatrixX3d::Zero(3, 3);
  loop.vertices.col(0) << 0, 1, 0;
  loop.vertices.col(1) << 0, 0, 1;
  loop.edges.resize(3, 2);
  loop.edges << 0, 1, 1, 2, 2, 0;
  loop.edges_from_file = true;
  EXPECT_NE(export_error(loop).find("edges[2]: lies on no face and closes a loop"), std::string::npos);

  Scene folded = varied_grid();
  std::reverse(folded.faces[3].begin(), folded.faces[3].end());
  EXPECT_NE(export_error(folded).find("in the same direction as faces["), std::string::npos);
}

}  // namespace
}  // namespace voussoir
