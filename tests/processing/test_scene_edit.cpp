// core/processing/scene_edit.h on examples/processing/edit_grid.json: a
// vertex edit with its falloff moves the weights by exactly
// falloff_weight_change and writes the report; the kinds' names; a vertex out
// of range or a scene without weights is an InputError naming the file; an
// edit that would hide vertices is a NumericalFailure and leaves no report.

#include "core/processing/scene_edit.h"

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

const std::string kGrid = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/processing/edit_grid.json";

TEST(SceneEdit, VertexEditWithFalloffWritesTheReport) {
  Scene scene = read_scene(kGrid);
  const Eigen::VectorXd before = scene.weights;
  SceneEditSpec spec;
  spec.vertex = 84;
  spec.change = 0.02;
  spec.sigma = 0.02;
  spec.keep_topology = true;
  const SceneEditResult result = edit_scene(scene, spec, "grid.json");
  EXPECT_EQ(result.kind, "weights, topology kept (Liu Eq. 15)");
  EXPECT_TRUE(result.edit.topology_kept);
  EXPECT_EQ(result.edit.edge_flips, 0);
  EXPECT_GT(result.edit.min_interior_star, 0);
  EXPECT_EQ(scene.report["command"], "edit");
  EXPECT_EQ(scene.report["edit"], result.kind);
  EXPECT_EQ(scene.report["edge_flips_from_previous"].get<int>(), 0);

  Scene free_scene = read_scene(kGrid);
  spec.keep_topology = false;
  EXPECT_EQ(edit_scene(free_scene, spec, "grid.json").kind, "weights");
  const Eigen::VectorXd expected = before + falloff_weight_change(free_scene.vertices, 84, 0.02, 0.02);
  EXPECT_LT((free_scene.weights - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(SceneEdit, BadVertexAndMissingWeightsNameTheFile) {
  Scene scene = read_scene(kGrid);
  SceneEditSpec spec;
  spec.vertex = scene.num_vertices();
  try {
    edit_scene(scene, spec, "grid.json");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "grid.json");
    EXPECT_EQ(error.element(), "--vertex " + std::to_string(scene.num_vertices()));
  }
  scene.weights.resize(0);
  spec.vertex = 0;
  try {
    edit_scene(scene, spec, "grid.json");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "grid.json");
    EXPECT_EQ(error.element(), "weights");
  }
}

TEST(SceneEdit, AnEditThatHidesVerticesFailsWithoutAReport) {
  Scene scene = read_scene(kGrid);
  scene.report = nlohmann::json::object();
  SceneEditSpec spec;
  spec.vertex = 84;
  spec.change = -5;
  EXPECT_THROW(edit_scene(scene, spec, "grid.json"), NumericalFailure);
  EXPECT_FALSE(scene.report.contains("edit"));
}

}  // namespace
}  // namespace voussoir
