// Scene format v1: round trips, preserved unknown fields, and a clear error
// for each kind of bad input.

#include "core/scene_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "core/input_error.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

const char* kSquare = R"({
  "vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0.5,0.5,0]],
  "faces": [[0,1,4],[1,2,4],[2,3,4],[3,0,4]],
  "supports": [0,1,2,3],
  "loads": [0,0,0,0,1],
  "force_densities": [1,1,1,1,1,1,1,1],
  "weights": [0,0,0,0,0.01],
  "author": {"name": "test", "tags": [1, 2]},
  "report": {"note": "kept"}
})";

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "bad.json");
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "bad.json");
    return error.what();
  }
  ADD_FAILURE() << "no error for: " << text;
  return "";
}

TEST(SceneIO, ParsesFieldsAndDerivesEdgesFromFaces) {
  const Scene scene = parse_scene(kSquare, "square.json");
  EXPECT_EQ(scene.num_vertices(), 5);
  EXPECT_EQ(scene.faces.size(), 4u);
  EXPECT_EQ(scene.num_edges(), 8);
  EXPECT_FALSE(scene.edges_from_file);
  EXPECT_EQ(scene.supports, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(scene.weights(4), 0.01);
  EXPECT_EQ(scene.extra["author"]["name"], "test");
  EXPECT_EQ(scene.report["note"], "kept");
}

TEST(SceneIO, RoundTripIsExact) {
  Scene scene = parse_scene(kSquare, "square.json");
  scene.vertices(4, 2) = 0.123456789012345678;
  scene.edges_from_file = true;
  const std::string text = scene_to_json_text(scene);
  const Scene again = parse_scene(text, "again.json");
  EXPECT_EQ(again.vertices, scene.vertices);
  EXPECT_EQ(again.faces, scene.faces);
  EXPECT_EQ(again.edges, scene.edges);
  EXPECT_EQ(again.supports, scene.supports);
  EXPECT_EQ(again.loads, scene.loads);
  EXPECT_EQ(again.force_densities, scene.force_densities);
  EXPECT_EQ(again.weights, scene.weights);
  EXPECT_EQ(again.extra, scene.extra);
  EXPECT_EQ(again.report, scene.report);
  EXPECT_EQ(scene_to_json_text(again), text);
}

// parse_scene reads through simdjson, scene_from_json through nlohmann: one
// reader (core/scene_document_reader.h), so the same scene and the same messages.
TEST(SceneIO, BothParsersGiveTheSameSceneAndMessages) {
  const std::string extra = R"({"vertices": [[0,0,0],[1,0],[1,1,0.25]], "edges": [[0,1],[1,2]],
    "supports": [2, 0, 2], "force_densities": [1, 2.5], "loads": [0, 1e-3, 0], "x": {"a": [1, -2, 3.0]},
    "report": {"n": 18446744073709551615, "m": -9223372036854775808}, "x": {"later": true}})";
  for (const std::string& text : {std::string(kSquare), extra}) {
    const Scene fast = parse_scene(text, "a.json");
    const Scene reference = scene_from_json(parse_json_text(text, "a.json"), "a.json");
    EXPECT_EQ(scene_to_json_text(fast), scene_to_json_text(reference));
    EXPECT_EQ(fast.extra, reference.extra);
    EXPECT_EQ(fast.report, reference.report);
  }
  EXPECT_EQ(parse_scene(extra, "a.json").extra["x"], nlohmann::json({{"later", true}}));  // the last of a repeated key
  const std::string v = R"("vertices": [[0,0,0],[1,0,0],[0,1,0]])";
  for (const std::string& bad :
       {"{" + v + R"(, "edges": [[0,1],[1,7]]})", "{" + v + R"(, "edges": [[0,1],[1,1]]})",
        "{" + v + R"(, "edges": [[0,1],[0.5,1]]})", "{" + v + R"(, "faces": [[0,1,1]]})",
        "{" + v + R"(, "faces": [[0,1]]})", "{" + v + R"(, "loads": [0,"1",0]})", "{" + v + R"(, "supports": 3})",
        std::string(R"({"vertices": [[0,0,0],[1,0,0,0]]})"), "{" + v + R"(, "compas": {"vertex_keys": [0, -1]}})",
        "{" + v + R"(, "report": []})"}) {
    std::string reference;
    try {
      scene_from_json(parse_json_text(bad, "bad.json"), "bad.json");
    } catch (const InputError& error) {
      reference = error.what();
    }
    EXPECT_FALSE(reference.empty()) << bad;
    EXPECT_EQ(error_of(bad), reference);
  }
}

// A number simdjson refuses (an integer beyond 64 bits) is read by nlohmann,
// as before simdjson: a double where a number is wanted.
TEST(SceneIO, IntegersBeyondSixtyFourBitsAreStillRead) {
  const Scene scene = parse_scene(R"({"vertices": [[0,0,0],[100000000000000000000,0,0],[0,1,0]]})", "big.json");
  EXPECT_EQ(scene.vertices(1, 0), 1e20);
}

// write -> read -> write gives the same bytes, every double exactly, and the
// large arrays one row a line (docs/scene-format.md, "Layout").
TEST(SceneIO, WrittenTextIsStableAndCompact) {
  Scene scene = parse_scene(kSquare, "square.json");
  scene.vertices(4, 2) = 0.1 + 0.2;
  scene.loads(4) = 1.0 / 3.0;
  scene.report["seconds"] = 2.0;
  const std::string text = scene_to_json_text(scene);
  EXPECT_EQ(scene_to_json_text(parse_scene(text, "a.json")), text);
  EXPECT_EQ(parse_scene(text, "a.json").vertices(4, 2), 0.1 + 0.2);
  EXPECT_NE(text.find("\n  [0.5, 0.5, 0.30000000000000004]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\"loads\": [0.0, 0.0, 0.0, 0.0, 0.3333333333333333],\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\"seconds\": 2.0\n"), std::string::npos) << text;
  EXPECT_TRUE(parse_json_text(text, "a.json")["report"]["seconds"].is_number_float());
}

// Issue 18: /dev/zero as the input was read until memory ran out.
TEST(SceneIO, DevicesAndFoldersAreNotReadAsScenes) {
  for (const std::string path : {"/dev/zero", "/dev/null", "/tmp"}) {
    try {
      read_scene(path);
      ADD_FAILURE() << path << " was read";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("not a regular file"), std::string::npos) << error.what();
    }
  }
}

TEST(SceneIO, MalformedJsonNamesLineAndColumn) {
  const std::string message = error_of("{\n  \"vertices\": [[0,0,0],\n  [1,0,0]]],\n}");
  EXPECT_NE(message.find("bad.json: line 3, column"), std::string::npos) << message;
  EXPECT_NE(message.find("malformed JSON"), std::string::npos) << message;
}

TEST(SceneIO, EachBadInputHasAClearMessage) {
  const std::string v = R"("vertices": [[0,0,0],[1,0,0],[0,1,0]])";
  EXPECT_NE(error_of("{" + v + R"(, "edges": [[0,1],[1,7]]})").find("edges[1][1]: index 7 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of("{" + v + R"(, "faces": [[0,1,5]]})").find("faces[0][2]"), std::string::npos);
  EXPECT_NE(error_of("{" + v + R"(, "supports": [3]})").find("supports[0]"), std::string::npos);
  EXPECT_NE(error_of(R"({"vertices": [[0,0,0],[1,1e999,0]]})").find("line 1, column 26: number 1e999 is not finite"),
            std::string::npos);
  EXPECT_NE(error_of("{" + v + R"(, "edges": [[0,1],[1,2]], "force_densities": [1,-2]})")
                .find("force_densities[1]: is negative"),
            std::string::npos);
  EXPECT_NE(error_of("{" + v + R"(, "edges": [[0,1],[1,0]]})").find("edges[1]: duplicates the edge"),
            std::string::npos);
  EXPECT_NE(error_of("{" + v + R"(, "loads": [1,2]})").find("loads: has 2 entries but there are 3 vertices"),
            std::string::npos);
  EXPECT_NE(error_of("{" + v + R"(, "edges": [[0,1]], "force_densities": [1,1]})")
                .find("force_densities: has 2 entries but there are 1 edges"),
            std::string::npos);
  EXPECT_NE(error_of("{" + v + R"(, "weights": [1,2,"x"]})").find("weights[2]: is not a number"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"faces": []})").find("vertices: is missing"), std::string::npos);
  EXPECT_NE(error_of("[1,2]").find("must be a JSON object"), std::string::npos);
}

// Scales where squared lengths (and the fourth powers of in-circle tests)
// overflow or underflow are refused with the unit to change, not computed
// into a misleading connectivity error; everyday extremes pass.
TEST(SceneIO, CoordinatesAndWeightsOutsideRepresentableScalesAreRefused) {
  EXPECT_NE(error_of(R"({"vertices": [[0,0,0],[1e200,0,0],[0,1,0]]})").find("vertices[1][0]: magnitude above 1e60"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"vertices": [[0,0,0],[1e-200,0,0],[0,1e-200,0]]})").find("vertices: the plan spans only"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"vertices": [[0,0,0],[1,0,0],[0,1,0]], "weights": [0, 1e200, 0]})")
                .find("weights[1]: magnitude above 1e120"),
            std::string::npos);
  for (const double scale : {1e-40, 1e-3, 1.0, 1e5, 1e40}) {
    std::ostringstream text;
    text << R"({"vertices": [[0,0,0],[)" << scale << R"(,0,0],[0,)" << scale << R"(,0]], "weights": [0,)"
         << scale * scale << ",0]}";
    EXPECT_EQ(parse_scene(text.str(), "scaled.json").num_vertices(), 3) << scale;
  }
}

TEST(SceneIO, NonFiniteValuesAreNeverWritten) {
  Scene scene = parse_scene(kSquare, "square.json");
  scene.vertices(2, 2) = std::numeric_limits<double>::quiet_NaN();
  const std::string path = test_support::test_path("nan.json");
  std::remove(path.c_str());
  EXPECT_THROW(write_scene(scene, path), NumericalFailure);
  EXPECT_FALSE(std::ifstream(path).good());
  // Extra fields and the report are checked too (JSON would write NaN as null).
  Scene extra = parse_scene(kSquare, "square.json");
  extra.extra["description"] = {{0.0, std::numeric_limits<double>::infinity()}};
  EXPECT_THROW(write_scene(extra, path), NumericalFailure);
  Scene report = parse_scene(kSquare, "square.json");
  report.report["seconds"] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_scene(report, path), NumericalFailure);
  EXPECT_FALSE(std::ifstream(path).good());
}

TEST(SceneIO, AtomicWriteReplacesWholeFile) {
  const std::string path = test_support::test_path("atomic.json");
  write_file_atomically(path, std::string(10000, 'a'));
  write_file_atomically(path, "short");
  std::ifstream file(path);
  std::string content((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "short");
  EXPECT_THROW(write_file_atomically("/nonexistent-folder/x.json", "x"), InputError);
}

// Replacing a file renames the temporary over it: the old text must be gone
// afterwards, and no temporary left beside.
TEST(SceneIO, ReplacingAFileLeavesNoTemporary) {
  const std::string path = test_support::test_path("replaced.json");
  write_file_atomically(path, "old");
  write_file_atomically(path, "new");
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"replaced.json"});
  std::ifstream file(path);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>()), "new");
}

// A large scene's members are written on two threads into pieces: the file
// must hold exactly the text, and read back to the same scene.
TEST(SceneIO, ALargeScenesPiecesMakeItsText) {
  Scene scene;
  const int n = 120;  // 14,641 vertices, 43,923 coordinates: above the two-thread threshold
  scene.vertices.resize((n + 1) * (n + 1), 3);
  for (int j = 0, v = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i, ++v) scene.vertices.row(v) << i * 0.1, j / 3.0, std::sin(i * j * 0.01);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = j * (n + 1) + i;
      scene.faces.push_back({v, v + 1, v + n + 2, v + n + 1});
    }
  for (int i = 0; i <= n; ++i) scene.supports.push_back(i);
  scene.loads = Eigen::VectorXd::Constant(scene.vertices.rows(), 0.25);
  scene = parse_scene(scene_to_json_text(scene), "grid.json");  // edges derived, defaults set
  const std::vector<std::string> pieces = scene_to_json_pieces(scene);
  std::string joined;
  for (const std::string& piece : pieces) joined += piece;
  const std::string text = scene_to_json_text(scene);
  EXPECT_EQ(joined, text);
  EXPECT_EQ(pieces.front().substr(0, 2), "{\n");
  const std::string path = test_support::test_path("grid.json");
  write_scene(scene, path);
  std::ifstream file(path, std::ios::binary);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>()), text);
  EXPECT_EQ(scene_to_json_text(read_scene(path)), text);
}

// read_scene maps the file (core/mapped_file.h) and parses it in place, simdjson's 64 bytes of padding in the text's capacity, whatever the
// file's size: files that end on a page boundary, just before and just after.
TEST(SceneIO, FilesOfEveryEndingAreRead) {
  const std::string body = scene_to_json_text(parse_scene(kSquare, "square.json"));
  for (const size_t size : {size_t(4096), size_t(4096 - 1), size_t(4096 - 63), size_t(4096 + 1), size_t(8192)}) {
    ASSERT_LT(body.size(), size);
    const std::string text = body.substr(0, body.size() - 2) + std::string(size - body.size(), ' ') + "}\n";
    ASSERT_EQ(text.size(), size);
    const std::string path = test_support::test_path("sized" + std::to_string(size) + ".json");
    std::ofstream(path, std::ios::binary) << text;
    EXPECT_EQ(scene_to_json_text(read_scene(path)), body) << size;
  }
}

// A writer killed before its rename leaves "<name>.tmp-<pid>", the name cut to
// 255 - 15 bytes (room for ".tmp-" and a 10-digit pid) whatever the pids'
// lengths, so the next write of a 250-byte output name finds and removes it.
TEST(SceneIO, LeftoverOfALongOutputNameIsCleaned) {
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string name = std::string(245, 'n') + ".json";
  const std::string path = test_support::test_path(name);
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  const std::string leftover = (folder / (name.substr(0, 240) + ".tmp-" + std::to_string(gone))).string();
  const std::string live = (folder / (name.substr(0, 240) + ".tmp-" + std::to_string(::getppid()))).string();
  std::ofstream(leftover) << "{\"vertices\": [[0, 0";
  std::ofstream(live) << "{";
  ASSERT_TRUE(std::filesystem::exists(leftover));
  write_scene(parse_scene(kSquare, "square.json"), path);
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::vector<std::string> expected{name, name.substr(0, 240) + ".tmp-" + std::to_string(::getppid())};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names, expected);
  EXPECT_EQ(read_scene(path).num_vertices(), 5);
}

}  // namespace
}  // namespace voussoir
