// The typed network fields of a scene (core/scene_fields.h: `force_diagram`,
// `boundary`, `segments`, `initial_triangles`, `target_heights`): read once
// by core/scene_io.h, written back to the same text, and each wrong type or
// size refused with the file, the element and the fix.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

// A square of four supported corners around one free vertex, with every
// network field set.
const char* kFull = R"({
  "vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0.5,0.5,0]],
  "faces": [[0,1,4],[1,2,4],[2,3,4],[3,0,4]],
  "supports": [0,1,2,3],
  "force_diagram": {"vertices": [[0.5,0.25],[0.75,0.5],[0.5,0.75],[0.25,0.5]],
                    "edges": [[-1,-1],[0,1],[3,0],[-1,-1],[1,2],[-1,-1],[2,3],[-1,-1]]},
  "boundary": {"outer": [0,1,2,3,0], "holes": []},
  "segments": [{"vertices": [0,1,2], "a": 0.5, "b": -1.5, "h": 0.25},
               {"vertices": [2,3], "a": 0.5, "b": 2.0, "h": -1.0, "closed": false, "plane_misfit": 1e-17, "fitted": true},
               {"vertices": [3,0,1], "closed": true}],
  "initial_triangles": [[0,1,4],[1,2,4],[2,3,4],[3,0,4]],
  "target_heights": [0,0,0,0,0.5]
})";

// kFull with `field` replaced by `value` (JSON text).
std::string with(const std::string& field, const std::string& value) {
  std::string text = kFull;
  const size_t at = text.find("\"" + field + "\":");
  EXPECT_NE(at, std::string::npos) << field;
  size_t begin = text.find(':', at) + 1, depth = 0, end = begin;
  for (; end < text.size(); ++end) {
    const char c = text[end];
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') {
      if (depth == 0) break;
      --depth;
    }
    if (c == ',' && depth == 0) break;
  }
  return text.substr(0, begin) + " " + value + text.substr(end);
}

InputError input_error_of(const std::string& text) {
  try {
    parse_scene(text, "bad.json");
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no error for: " << text;
  return InputError("", "", "", "");
}

TEST(SceneNetworkFields, ReadTyped) {
  const Scene scene = parse_scene(kFull, "full.json");
  ASSERT_TRUE(scene.force_diagram);
  EXPECT_EQ(scene.force_diagram->vertices.rows(), 4);
  EXPECT_EQ(scene.force_diagram->edges.rows(), scene.num_edges());
  EXPECT_EQ(scene.force_diagram->edges.row(1), Eigen::RowVector2i(0, 1));
  ASSERT_TRUE(scene.boundary);
  EXPECT_EQ(scene.boundary->outer, (std::vector<int>{0, 1, 2, 3}));  // the repeated closing vertex dropped
  ASSERT_TRUE(scene.segments);
  ASSERT_EQ(scene.segments->size(), 3u);
  EXPECT_TRUE((*scene.segments)[0].has_plane);
  EXPECT_FALSE((*scene.segments)[0].fitted);
  EXPECT_DOUBLE_EQ((*scene.segments)[0].b, -1.5);
  EXPECT_TRUE((*scene.segments)[1].fitted);
  EXPECT_FALSE((*scene.segments)[2].has_plane);
  EXPECT_TRUE((*scene.segments)[2].closed);
  ASSERT_TRUE(scene.initial_triangles);
  EXPECT_EQ(scene.initial_triangles->rows(), 4);
  EXPECT_EQ(scene.target_heights.size(), 5);
  EXPECT_DOUBLE_EQ(scene.target_heights(4), 0.5);
  EXPECT_TRUE(scene.extra.empty());
}

TEST(SceneNetworkFields, WriteAndReadBackToTheSameText) {
  const std::string written = scene_to_json_text(parse_scene(kFull, "full.json"));
  EXPECT_EQ(scene_to_json_text(parse_scene(written, "again.json")), written);
  // An empty `segments` stays (fit-weights writes tuples when the input had the field).
  const Scene empty = parse_scene(with("segments", "[]"), "empty.json");
  ASSERT_TRUE(empty.segments);
  EXPECT_TRUE(empty.segments->empty());
  EXPECT_NE(scene_to_json_text(empty).find("\"segments\": []"), std::string::npos);
  // Absent fields stay absent.
  const Scene none = parse_scene(R"({"vertices": [[0,0,0],[1,0,0],[0,1,0]]})", "none.json");
  EXPECT_FALSE(none.force_diagram || none.boundary || none.segments || none.initial_triangles);
  EXPECT_EQ(none.target_heights.size(), 0);
  for (const char* field : {"force_diagram", "boundary", "segments", "initial_triangles", "target_heights"})
    EXPECT_EQ(scene_to_json_text(none).find(field), std::string::npos) << field;
}

TEST(SceneNetworkFields, WrongTypesAndSizesNameTheElement) {
  struct Case {
    std::string field, value, element, problem;
  };
  const std::vector<Case> cases = {
      {"force_diagram", "7", "force_diagram", "needs arrays"},
      {"force_diagram", R"({"vertices": [[0,0]], "edges": [[-1,-1]]})", "force_diagram.edges", "has 1 rows for 8"},
      {"force_diagram", R"({"vertices": [[0,"x"]], "edges": []})", "force_diagram.vertices[0][1]", "not a number"},
      {"force_diagram", R"({"vertices": [[0,0,0]], "edges": []})", "force_diagram.vertices[0]", "[x, y]"},
      {"force_diagram", R"({"vertices": [[0,0],[1,1]], "edges": [[0,1],[0,2],[0,1],[0,1],[0,1],[0,1],[0,1],[0,1]]})",
       "force_diagram.edges[1][1]", "out of range"},
      {"force_diagram", R"({"vertices": [[0,0],[1,1]], "edges": [[-1,1],[0,1],[0,1],[0,1],[0,1],[0,1],[0,1],[0,1]]})",
       "force_diagram.edges[0][0]", "out of range"},
      {"force_diagram", R"({"vertices": [[0,0],[1,1]], "edges": [[0.5,1],[0,1],[0,1],[0,1],[0,1],[0,1],[0,1],[0,1]]})",
       "force_diagram.edges[0][0]", "integer"},
      {"force_diagram", R"({"vertices": [], "edges": [7,[],[],[],[],[],[],[]]})", "force_diagram.edges[0]", "pair"},
      {"boundary", "[0,1,2]", "boundary", "must be an object"},
      {"boundary", R"({"outer": [0,1]})", "boundary.outer", "at least 3"},
      {"boundary", R"({"outer": [0,1,9]})", "boundary.outer[2]", "out of range"},
      {"boundary", R"({"holes": {"a": 1}})", "boundary.holes", "array of vertex loops"},
      {"boundary", R"({"holes": [[0,1,"2"]]})", "boundary.holes[0][2]", "integer"},
      {"segments", R"({"vertices": [0,1]})", "segments", "must be an array"},
      {"segments", "[3]", "segments[0]", "needs \"vertices\""},
      {"segments", R"([{"vertices": 3}])", "segments[0].vertices", "array"},
      {"segments", R"([{"vertices": [0]}])", "segments[0].vertices", "at least 2"},
      {"segments", R"([{"vertices": [0,5]}])", "segments[0].vertices[1]", "out of range"},
      {"segments", R"([{"vertices": [0,1], "a": 1, "b": 2}])", "segments[0]", "only some of"},
      {"segments", R"([{"vertices": [0,1], "a": 1, "b": "2", "h": 0}])", "segments[0].b", "not a number"},
      {"segments", R"([{"vertices": [0,1], "fitted": 1}])", "segments[0].fitted", "true or false"},
      {"segments", R"([{"vertices": [0,1], "closed": "no"}])", "segments[0].closed", "true or false"},
      {"segments", R"([{"vertices": [0,1], "plane_misfit": null}])", "segments[0].plane_misfit", "not a number"},
      {"initial_triangles", "{}", "initial_triangles", "array of [i, j, k]"},
      {"initial_triangles", "[[0,1]]", "initial_triangles[0]", "three vertex indices"},
      {"initial_triangles", "[[0,1,4294967296]]", "initial_triangles[0][2]", "4294967296 is out of range"},
      {"initial_triangles", "[[0,1,true]]", "initial_triangles[0][2]", "integer"},
      {"target_heights", "[0,0,0]", "target_heights", "has 3 entries but there are 5 vertices"},
      {"target_heights", "0.5", "target_heights", "must be an array"},
      {"target_heights", "[0,0,0,0,\"high\"]", "target_heights[4]", "not a number"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.field + " = " + c.value);
    const InputError error = input_error_of(with(c.field, c.value));
    EXPECT_EQ(error.source(), "bad.json");
    EXPECT_EQ(error.element(), c.element) << error.what();
    EXPECT_NE(error.problem().find(c.problem), std::string::npos) << error.what();
    EXPECT_FALSE(error.fix().empty()) << error.what();
  }
}

TEST(SceneNetworkFields, NonFiniteValuesAreNeverWritten) {
  const Scene scene = parse_scene(kFull, "full.json");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Scene diagram = scene, segment = scene, heights = scene;
  diagram.force_diagram->vertices(2, 1) = nan;
  (*segment.segments)[1].h = nan;
  heights.target_heights(4) = nan;
  for (const Scene* bad : {&diagram, &segment, &heights})
    EXPECT_THROW(check_scene_finite(*bad, "out.json"), NumericalFailure);
  EXPECT_NO_THROW(check_scene_finite(scene, "out.json"));
}

}  // namespace
}  // namespace voussoir
