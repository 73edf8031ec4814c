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

// What opening gave through nlohmann's DOM alone: the scene's text, or the
// refusal's message.
std::string opened_with_nlohmann(const std::string& path) {
  try {
    const nlohmann::json root = parse_json_text(read_input_file(path), path);
    return scene_to_json_text(is_compas_document(root) ? scene_from_compas_json(root, path) : scene_from_json(root, path));
  } catch (const InputError& error) {
    return error.what();
  }
}

std::string opened(const std::string& path) {
  try {
    return scene_to_json_text(open_scene_file(path).scene);
  } catch (const InputError& error) {
    return error.what();
  }
}

// open_scene_file parses with simdjson: the same scene, or the same message,
// as nlohmann's DOM gives, for every file in tests/data/compas (the ForceDiagrams
// are refused by name) and for text simdjson refuses.
TEST(SceneFile, SimdjsonOpeningEqualsNlohmannOpening) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/compas")) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const std::string path = entry.path().string();
    EXPECT_EQ(opened(path), opened_with_nlohmann(path)) << path;
    EXPECT_EQ(is_compas_file(path), true) << path;
  }
  EXPECT_GE(files, 19);
  const std::filesystem::path bad = voussoir::test_support::test_path("syntax.json");
  std::ofstream(bad) << "{\"dtype\": \"compas_tna.diagrams/FormDiagram\",\n \"data\": {,}}";
  EXPECT_NE(opened(bad.string()).find("line 2, column"), std::string::npos) << opened(bad.string());
  EXPECT_EQ(opened(bad.string()), opened_with_nlohmann(bad.string()));
  std::ofstream(bad) << R"({"vertices": [[0, 0, 0], [1, 0, 0]], "edges": [[0, 1]], "supports": [0], "x": 1e999})";
  EXPECT_EQ(opened(bad.string()), opened_with_nlohmann(bad.string()));
  std::filesystem::remove(bad);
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
