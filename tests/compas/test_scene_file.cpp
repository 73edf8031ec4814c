// Opening a file that may be a scene or a COMPAS FormDiagram (core/compas/scene_file.h):
// told apart by the "dtype" field, a COMPAS file converted exactly as `import-compas`
// converts it, a scene read exactly as read_scene reads it, and COMPAS's refusals kept.

#include "core/compas/scene_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/input_error.h"
#include "core/scene_io.h"
#include "tests/support/param_name.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

std::string compas_file(const std::string& name) { return std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/compas/" + name; }
std::string example(const std::string& name) { return std::string(VOUSSOIR_SOURCE_DIR) + "/examples/" + name; }

TEST(SceneFile, DetectsCompasByTheDtypeField) {
  EXPECT_TRUE(is_compas_document(nlohmann::json::parse(R"({"dtype": "compas_tna.diagrams/FormDiagram", "data": {}})")));
  EXPECT_TRUE(is_compas_document(nlohmann::json::parse(R"({"dtype": "compas_tna.diagrams/ForceDiagram"})")));
  EXPECT_FALSE(is_compas_document(nlohmann::json::parse(R"({"vertices": [[0, 0, 0]]})")));
  EXPECT_FALSE(is_compas_document(nlohmann::json::parse(R"([{"dtype": 1}])")));
  EXPECT_TRUE(is_compas_file(compas_file("grid_solved.json")));
  EXPECT_TRUE(is_compas_file(compas_file("force_diagram.json")));
  EXPECT_FALSE(is_compas_file(example("square_vault.json")));
  EXPECT_FALSE(is_compas_file(compas_file("no_such_file.json")));
  EXPECT_FALSE(is_compas_file(std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/compas"));  // a folder
  const std::filesystem::path text = voussoir::test_support::test_path("text.json");
  std::ofstream(text) << "\"dtype\": not JSON";
  EXPECT_FALSE(is_compas_file(text.string()));
  std::filesystem::remove(text);
}

TEST(SceneFile, CompasFileIsConvertedAsImportCompasConvertsIt) {
  for (const char* name : {"grid_solved.json", "dome_oculus_solved.json", "arch_solved.json"}) {
    const std::string path = compas_file(name);
    const OpenedSceneFile opened = open_scene_file(path);
    EXPECT_TRUE(opened.from_compas) << name;
    CompasImportSummary summary;
    const Scene imported = read_compas_form_diagram(path, &summary);
    EXPECT_EQ(scene_to_json_text(opened.scene), scene_to_json_text(imported)) << name;
    EXPECT_EQ(opened.compas.vertices, summary.vertices);
    EXPECT_EQ(opened.compas.edges, summary.edges);
    EXPECT_EQ(opened.compas.other_faces, summary.other_faces);
    EXPECT_TRUE(opened.scene.compas.has_value()) << name;
  }
}

class SceneFileOfExample : public testing::TestWithParam<const char*> {};

TEST_P(SceneFileOfExample, IsReadAsReadSceneReadsIt) {
  const OpenedSceneFile opened = open_scene_file(example(GetParam()));
  EXPECT_FALSE(opened.from_compas);
  EXPECT_EQ(opened.compas.vertices, 0);
  EXPECT_EQ(scene_to_json_text(opened.scene), scene_to_json_text(read_scene(example(GetParam()))));
}

INSTANTIATE_TEST_SUITE_P(Examples, SceneFileOfExample,
                         testing::Values("square_vault.json", "bestfit/bumps.json", "power/vault_hidden_vertices.json"),
                         test_support::ParamName());

TEST(SceneFile, CompasRefusalsAndSceneErrorsNameTheFile) {
  const std::string force = compas_file("force_diagram.json");
  try {
    open_scene_file(force);
    FAIL() << "a ForceDiagram was opened";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), force);
    EXPECT_EQ(error.element(), "dtype");
  }
  const std::filesystem::path bad = voussoir::test_support::test_path("bad.json");
  std::ofstream(bad) << R"({"vertices": [[0, 0, 0], [1, 0, 0]], "edges": [[0, 2]]})";
  try {
    open_scene_file(bad.string());
    FAIL() << "an edge to a missing vertex was read";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), bad.string());
    EXPECT_NE(error.element().find("edges"), std::string::npos) << error.what();
  }
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace voussoir
