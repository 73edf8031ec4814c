// Reading force diagrams compas_tna wrote: ForceDiagram.from_formdiagram's
// dual of a grid, a dome with an oculus after horizontal_nodal (the oculus'
// unloaded face is the dual vertex of Voussoir's open-edge chain), and
// Voussoir's own export after compas_tna's horizontal_nodal. Every pair comes
// in parallel as COMPAS left it; a force diagram of another form is refused
// with the element named.

#include "core/compas/compas_force_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "core/bestfit/force_diagram.h"
#include "core/compas/compas_form_import.h"
#include "core/input_error.h"
#include "core/scene_io.h"
#include "tests/support/both_readers.h"
#include "tests/support/source_paths.h"

namespace voussoir {
namespace {

using nlohmann::json;

using test_support::compas_data_path;

struct Pair {
  Scene scene;
  CompasForceImportSummary summary;
};

Pair read_pair(const std::string& form, const std::string& force) {
  Pair pair;
  pair.scene = read_compas_form_diagram(compas_data_path(form));
  pair.scene.force_diagram = read_compas_force_diagram(pair.scene, compas_data_path(force), &pair.summary);
  return pair;
}

double max_angle(const Scene& scene) {
  const ForceDiagramTopology topology =
      force_diagram_topology(scene.num_vertices(), scene.faces, scene.edges, scene.supported_mask());
  return reciprocal_max_angle_deg(topology, scene.vertices.leftCols<2>(), scene.force_diagram->vertices, scene.edges);
}

TEST(CompasForceImport, FromFormDiagramDualOfAGrid) {
  const Pair pair = read_pair("force_diagram_form.json", "force_diagram.json");
  EXPECT_EQ(pair.summary.vertices, 4);
  EXPECT_EQ(pair.summary.edges, 4);
  // Face centroids of a square grid: the duals are exactly parallel (0 degrees).
  EXPECT_EQ(max_angle(pair.scene), 0.0);
  EXPECT_EQ(pair.summary.max_angle_deg, 0.0);
  // The face keyed 0 is the cell [0, 5]^2: its centroid (2.5, 2.5), turned by +90 degrees.
  EXPECT_EQ(pair.scene.force_diagram->vertices(0, 0), -2.5);
  EXPECT_EQ(pair.scene.force_diagram->vertices(0, 1), 2.5);
}

TEST(CompasForceImport, DomeWithOculusAfterHorizontalNodal) {
  const Pair pair = read_pair("horizontal_form.json", "horizontal_force.json");
  EXPECT_EQ(pair.summary.vertices, 49);  // 48 faces and the oculus' unloaded face
  EXPECT_EQ(pair.summary.edges, 96);
  EXPECT_LT(max_angle(pair.scene), 1e-10);  // measured 8.3e-14 degrees
  // The parallel pair gives positive force densities (compression).
  const ForceDiagramTopology topology = force_diagram_topology(pair.scene.num_vertices(), pair.scene.faces,
                                                               pair.scene.edges, pair.scene.supported_mask());
  const Eigen::VectorXd w = reciprocal_force_densities(topology, pair.scene.vertices.leftCols<2>(),
                                                       pair.scene.force_diagram->vertices, pair.scene.edges);
  for (int e = 0; e < pair.scene.num_edges(); ++e)
    if (topology.in_form[e]) EXPECT_GT(w(e), 0) << "edge " << e;
}

TEST(CompasForceImport, VoussoirExportThroughHorizontalNodal) {
  const Pair pair = read_pair("voussoir_ortho_form.json", "voussoir_ortho_force_compas.json");
  EXPECT_EQ(pair.summary.edges, 31);
  EXPECT_LT(max_angle(pair.scene), 1e-10);
}

TEST(CompasForceImport, RefusesTheForceDiagramOfAnotherForm) {
  const Scene scene = read_compas_form_diagram(compas_data_path("grid_solved.json"));
  try {
    read_compas_force_diagram(scene, compas_data_path("force_diagram.json"));
    FAIL() << "a force diagram of another form accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("data.vertex."), std::string::npos) << error.what();
  }
  try {
    read_compas_force_diagram(scene, compas_data_path("grid_solved.json"));
    FAIL() << "a form diagram accepted as a force diagram";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("dtype"), std::string::npos) << error.what();
  }
  // An extra force edge (a side the form has no edge for) is named by its face.
  const Scene grid = read_compas_form_diagram(compas_data_path("force_diagram_form.json"));
  json force = parse_json_text(read_input_file(compas_data_path("force_diagram.json")), "force.json");
  force["data"]["face"]["4"] = json::array({1, 0, 2});
  try {
    force_diagram_from_compas_json(grid, force, "force.json");
    FAIL() << "a face missing a side accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("side"), std::string::npos) << error.what();
  }
}

TEST(CompasForceImport, RefusesAnOpenBoundaryWithNoFaceOutside) {
  // compas_tna's ortho grid, corners supported, without update_boundaries:
  // the open sides have no face outside, so no dual vertex.
  const Scene scene = read_compas_form_diagram(compas_data_path("pattern_ortho.json"));
  json force = parse_json_text(read_input_file(compas_data_path("force_diagram.json")), "force.json");
  try {
    force_diagram_from_compas_json(scene, force, "force.json");
    FAIL() << "an open boundary accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("update_boundaries"), std::string::npos) << error.what();
  }
}

// Both readers, nlohmann's DOM (force_diagram_from_compas_json) and simdjson's
// (parse_compas_force_diagram), give the same force diagram, bit for bit, for
// every ForceDiagram file in tests/data/compas with the form it goes with.
TEST(CompasForceImport, SimdjsonReaderEqualsNlohmannReader) {
  const std::pair<const char*, const char*> pairs[] = {{"force_diagram_form.json", "force_diagram.json"},
                                                       {"horizontal_form.json", "horizontal_force.json"},
                                                       {"voussoir_ortho_form.json", "voussoir_ortho_force.json"},
                                                       {"voussoir_ortho_form.json", "voussoir_ortho_force_compas.json"}};
  int force_files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(compas_data_path("")))
    if (read_input_file(entry.path().string()).find("compas_tna.diagrams/ForceDiagram") != std::string::npos) ++force_files;
  EXPECT_EQ(force_files, 4) << "a ForceDiagram file in tests/data/compas is not in this test";
  for (const auto& [form, force] : pairs) {
    const Scene scene = read_compas_form_diagram(compas_data_path(form));
    const std::string path = compas_data_path(force);
    const std::string text = read_input_file(path);
    CompasForceImportSummary nlohmann_summary, simdjson_summary;
    const ForceDiagram expected = force_diagram_from_compas_json(scene, parse_json_text(text, path), path, &nlohmann_summary);
    const ForceDiagram diagram = parse_compas_force_diagram(scene, text, path, &simdjson_summary);
    EXPECT_EQ(diagram.vertices, expected.vertices) << force;
    EXPECT_EQ(diagram.edges, expected.edges) << force;
    EXPECT_EQ(simdjson_summary.vertices, nlohmann_summary.vertices) << force;
    EXPECT_EQ(simdjson_summary.edges, nlohmann_summary.edges) << force;
    EXPECT_EQ(simdjson_summary.max_angle_deg, nlohmann_summary.max_angle_deg) << force;
  }
}

// The message of each reader for a bad force file; they must be the same.
std::string force_import_error(const Scene& scene, const json& root) {
  const std::function<void()> readers[2] = {[&] { force_diagram_from_compas_json(scene, root, "bad.json"); },
                                            [&] { parse_compas_force_diagram(scene, root.dump(), "bad.json"); }};
  return test_support::same_refusal(readers, "bad.json", root.dump());
}

TEST(CompasForceImport, BadFilesGiveTheSameMessageFromBothReaders) {
  const Scene grid = read_compas_form_diagram(compas_data_path("force_diagram_form.json"));
  const json good = parse_json_text(read_input_file(compas_data_path("force_diagram.json")), "force.json");
  const std::string first_vertex = good["data"]["vertex"].begin().key();
  auto with = [&](const std::function<void(json&)>& change) {
    json bad = good;
    change(bad);
    return force_import_error(grid, bad);
  };
  EXPECT_NE(with([](json& f) { f["dtype"] = "compas_tna.diagrams/FormDiagram"; }).find("dtype: is"), std::string::npos);
  EXPECT_NE(with([](json& f) { f.erase("dtype"); }).find("dtype: is missing"), std::string::npos);
  EXPECT_NE(with([](json& f) { f["data"].erase("face"); }).find("data.face: is missing"), std::string::npos);
  EXPECT_NE(with([&](json& f) { f["data"]["vertex"][first_vertex] = 3; }).find("is not an object of attributes"),
            std::string::npos);
  EXPECT_NE(with([&](json& f) { f["data"]["vertex"][first_vertex]["x"] = "a"; }).find(".x: is not a number"),
            std::string::npos);
  EXPECT_NE(with([&](json& f) { f["data"]["vertex"][first_vertex]["y"] = 1e70; }).find("above 1e60"),
            std::string::npos);
  EXPECT_NE(with([&](json& f) { f["data"]["vertex"]["0" + first_vertex] = json::object(); }).find("listed twice"),
            std::string::npos);
  EXPECT_NE(with([](json& f) { f["data"]["vertex"]["x1"] = json::object(); }).find("not an integer >= 0"),
            std::string::npos);
  EXPECT_NE(with([](json& f) { f["data"]["face"]["9"] = 1; }).find("data.face.9: is not an array"), std::string::npos);
  EXPECT_NE(with([](json& f) { f["data"]["face"]["9"] = {0, 1.5, 2}; }).find("data.face.9[1]: is not an integer"),
            std::string::npos);
  EXPECT_NE(with([](json& f) { f["data"]["face"]["9"] = {0, 77, 2}; }).find("data.face.9[1]: names vertex 77"),
            std::string::npos);
  EXPECT_NE(with([](json& f) { f["data"]["face"]["9"] = {0, 3, 1}; }).find("which is the dual of no edge"),
            std::string::npos);
  EXPECT_NE(with([](json& f) { f["data"]["vertex"]["99"] = json::object(); }).find("data.vertex.99: is the dual of no face"),
            std::string::npos);
  EXPECT_NE(with([&](json& f) { f["data"]["vertex"].erase(first_vertex); }).find("names vertex " + first_vertex),
            std::string::npos);
  EXPECT_NE(with([](json& f) { f["data"]["face"]["4"] = {1, 0, 2}; }).find("has no side"), std::string::npos);
}

TEST(CompasForceImport, SyntaxErrorIsLocated) {
  const Scene grid = read_compas_form_diagram(compas_data_path("force_diagram_form.json"));
  try {
    parse_compas_force_diagram(grid, "{\"dtype\": \"compas_tna.diagrams/ForceDiagram\",\n \"data\": {,}}", "bad.json");
    FAIL() << "malformed JSON accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("bad.json: line 2, column"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace voussoir
