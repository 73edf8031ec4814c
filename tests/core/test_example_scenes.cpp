// Every scene in examples/ (one test per file, named after its path): it
// reads, its text reads back to the same scene, and writing that scene
// again gives the same text (core/scene_io.h's round trip).

#include "core/scene_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/param_name.h"

namespace voussoir {
namespace {

// Paths below examples/ of every .json file, sorted.
std::vector<std::string> example_scenes() {
  const std::filesystem::path root = std::filesystem::path(VOUSSOIR_SOURCE_DIR) / "examples";
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.path().extension() == ".json") paths.push_back(entry.path().lexically_relative(root).string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

class ExampleScene : public testing::TestWithParam<std::string> {};

TEST_P(ExampleScene, ReadsAndRoundTripsToTheSameText) {
  const std::string path = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/" + GetParam();
  const Scene scene = read_scene(path);
  const std::string text = scene_to_json_text(scene);
  const Scene again = parse_scene(text, GetParam());
  EXPECT_EQ(scene_to_json_text(again), text);
  EXPECT_EQ(again.num_vertices(), scene.num_vertices());
  EXPECT_EQ(again.faces, scene.faces);
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleScene, testing::ValuesIn(example_scenes()),
                         test_support::ParamName());

TEST(ExampleScenes, ThereAreExamplesInEveryFolder) {
  const std::vector<std::string> paths = example_scenes();
  for (const char* folder : {"bestfit/", "blocks/", "power/", "processing/"})
    EXPECT_TRUE(std::any_of(paths.begin(), paths.end(), [&](const std::string& p) { return p.rfind(folder, 0) == 0; }))
        << folder;
}

}  // namespace
}  // namespace voussoir
