// Reading COMPAS form diagrams written by compas_tna 0.9 itself
// (tests/data/compas/, scripts/make-compas-test-data.py): the mapping of keys,
// supports, loads, thickness, force densities and faces, COMPAS's own heights
// reproduced by the vertical equilibrium solve (with self-weight too), and a
// clear error for each bad file.

#include "core/compas/compas_form_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "core/input_error.h"
#include "core/scene_equilibrium.h"
#include "core/scene_io.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/both_readers.h"
#include "tests/support/source_paths.h"

namespace voussoir {
namespace {

using nlohmann::json;

using test_support::compas_data_path;

json data_file(const std::string& name) {
  const std::string path = compas_data_path(name);
  return parse_json_text(read_input_file(path), path);
}

// The first free vertex's z is replaced, so a solve that kept the file's
// heights would not pass; COMPAS's z is read from the file itself.
double max_height_difference_after_solve(const std::string& name) {
  const json file = data_file(name);
  Scene scene = scene_from_compas_json(file, name);
  const Eigen::VectorXd compas_z = scene.vertices.col(2);
  const std::vector<bool> supported = scene.supported_mask();
  Eigen::VectorXd start = compas_z;
  for (int i = 0; i < scene.num_vertices(); ++i)
    if (!supported[i]) start(i) = 0;
  const VerticalEquilibriumResult result =
      solve_vertical_equilibrium(scene.edges, supported, scene.force_densities, scene.loads, start);
  EXPECT_TRUE(result.success) << result.message;
  return (result.heights - compas_z).cwiseAbs().maxCoeff();
}

TEST(CompasFormImport, HeightsEqualCompasVerticalFromQ) {
  // vertical_from_q(density=0) solves C_i^T Q C z = pz: the scene's equation with F = pz.
  for (const char* name : {"grid_solved.json", "dome_oculus_solved.json", "arch_solved.json"}) {
    SCOPED_TRACE(name);
    EXPECT_LE(max_height_difference_after_solve(name), 1e-9);
  }
}

// compas_tna's vertical_from_q(density=2) with a thickness t varying per vertex
// (loads pz + 2 t A, A its tributary areas on the surface; barycentric thirds
// on the triangles of the cut corners): `equilibrium --self-weight 2 --area
// barycentric` on the imported file, from a flat start, gives its heights.
TEST(CompasFormImport, ThicknessAndSelfWeightEqualCompasVerticalFromQ) {
  const json file = data_file("grid_thickness_solved.json");
  Scene scene = scene_from_compas_json(file, "grid_thickness_solved.json");
  ASSERT_EQ(scene.thickness.size(), scene.num_vertices());
  for (int i = 0; i < scene.num_vertices(); ++i) {
    const json& attributes = file["data"]["vertex"][std::to_string(scene.compas->vertex_keys[i])];
    EXPECT_EQ(scene.thickness(i), attributes["t"].get<double>());
    EXPECT_EQ(scene.loads(i), attributes["pz"].get<double>());
  }
  const Eigen::VectorXd compas_z = scene.vertices.col(2), pz = scene.loads;
  const std::vector<bool> supported = scene.supported_mask();
  for (int i = 0; i < scene.num_vertices(); ++i)
    if (!supported[i]) scene.vertices(i, 2) = 0;
  SceneEquilibriumOptions options;
  options.self_weight = SelfWeightOptions{};
  options.self_weight->density = 2;
  options.self_weight->area_kind = DualArea::Barycentric;
  options.self_weight->tolerance = 1e-12;  // COMPAS's file is solved to a residual of 4e-13
  solve_scene_equilibrium(scene, "grid_thickness_solved.json", options);
  EXPECT_LE((scene.vertices.col(2) - compas_z).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_GT(scene.report["self_weight"]["iterations"].get<int>(), 2);
  EXPECT_LE((scene.loads - scene.self_weight_loads - pz).cwiseAbs().maxCoeff(), 1e-15);
  // A file without t has no thickness (COMPAS's t = 1: RHO alone).
  EXPECT_EQ(scene_from_compas_json(data_file("grid_solved.json"), "grid_solved.json").thickness.size(), 0);
}

TEST(CompasFormImport, MapsKeysSupportsLoadsAndForceDensities) {
  const json file = data_file("grid_solved.json");
  CompasImportSummary summary;
  const Scene scene = scene_from_compas_json(file, "grid_solved.json", &summary);
  const json& vertex = file["data"]["vertex"];
  ASSERT_EQ(scene.num_vertices(), static_cast<int>(vertex.size()));
  ASSERT_TRUE(scene.compas);
  const CompasDiagramRecord& record = *scene.compas;
  // update_boundaries deleted the four corners: the keys have gaps, the indices do not.
  EXPECT_EQ(record.vertex_keys.front(), 1);
  EXPECT_GT(record.vertex_keys.back(), scene.num_vertices() - 1);
  const std::vector<bool> supported = scene.supported_mask();
  for (int i = 0; i < scene.num_vertices(); ++i) {
    const json& attributes = vertex[std::to_string(record.vertex_keys[i])];
    EXPECT_EQ(scene.vertices(i, 0), attributes["x"].get<double>());
    EXPECT_EQ(scene.vertices(i, 2), attributes["z"].get<double>());
    EXPECT_EQ(scene.loads(i), attributes["pz"].get<double>());
    EXPECT_EQ(static_cast<bool>(supported[i]), attributes.value("is_support", false));
  }
  // Every edge is a face side with _is_edge true, q as in the file (its edge
  // data also holds the edges of the deleted corners, which are no sides).
  const json& edgedata = file["data"]["edgedata"];
  std::set<std::string> sides;
  for (const auto& face : file["data"]["face"])
    for (size_t k = 0; k < face.size(); ++k) {
      const long long u = face[k], v = face[(k + 1) % face.size()];
      sides.insert("(" + std::to_string(std::min(u, v)) + ", " + std::to_string(std::max(u, v)) + ")");
    }
  int non_edges = 0;
  for (const std::string& side : sides) non_edges += edgedata.contains(side) && !edgedata[side].value("_is_edge", true);
  EXPECT_EQ(summary.non_edges, non_edges);
  EXPECT_GT(non_edges, 0);
  EXPECT_EQ(scene.num_edges() + non_edges, static_cast<int>(sides.size()));
  for (int e = 0; e < scene.num_edges(); ++e) {
    const long long u = record.vertex_keys[scene.edges(e, 0)], v = record.vertex_keys[scene.edges(e, 1)];
    const std::string key = "(" + std::to_string(std::min(u, v)) + ", " + std::to_string(std::max(u, v)) + ")";
    ASSERT_TRUE(edgedata.contains(key)) << key;
    EXPECT_EQ(scene.force_densities(e), edgedata[key]["q"].get<double>());
  }
  EXPECT_EQ(summary.faces, static_cast<int>(file["data"]["face"].size()));
  EXPECT_FALSE(summary.reversed);
}

TEST(CompasFormImport, UnloadedOpeningFaceStaysOutOfTheSceneFaces) {
  const json file = data_file("dome_oculus_solved.json");
  const Scene scene = scene_from_compas_json(file, "dome_oculus_solved.json");
  ASSERT_EQ(scene.compas->other_faces.size(), 1u);
  const auto& oculus = scene.compas->other_faces[0];
  EXPECT_FALSE(oculus.loaded);
  EXPECT_EQ(oculus.vertices.size(), 12u);  // the oculus ring of the 12 parallels
  EXPECT_EQ(scene.faces.size() + 1, file["data"]["face"].size());
  // The oculus ring's sides are edges of the network (they border loaded quads).
  const std::vector<bool> supported = scene.supported_mask();
  for (long long key : oculus.vertices) {
    const auto at = std::lower_bound(scene.compas->vertex_keys.begin(), scene.compas->vertex_keys.end(), key);
    EXPECT_FALSE(supported[at - scene.compas->vertex_keys.begin()]);
  }
}

TEST(CompasFormImport, ArchWalkFaceKeepsTheChainAsEdges) {
  const Scene scene = scene_from_compas_json(data_file("arch_solved.json"), "arch_solved.json");
  EXPECT_TRUE(scene.faces.empty());
  ASSERT_EQ(scene.compas->other_faces.size(), 1u);
  EXPECT_TRUE(scene.compas->other_faces[0].loaded);
  EXPECT_EQ(scene.compas->other_faces[0].vertices.size(), 12u);  // 0..6 and back
  ASSERT_EQ(scene.num_edges(), 6);
  EXPECT_TRUE(scene.edges_from_file);
  for (int e = 0; e < 6; ++e) EXPECT_EQ(scene.edges(e, 1) - scene.edges(e, 0), 1);
  EXPECT_EQ(scene.supports, (std::vector<int>{0, 6}));
}

json small_form() {
  return json::parse(R"json({"dtype": "compas_tna.diagrams/FormDiagram", "data": {
    "attributes": {}, "default_vertex_attributes": {"pz": 5.0}, "default_edge_attributes": {},
    "default_face_attributes": {},
    "vertex": {"0": {"x": 0, "y": 0, "is_support": true}, "1": {"x": 1, "y": 0, "is_support": true},
               "2": {"x": 1, "y": 1, "is_support": true}, "3": {"x": 0, "y": 1, "is_support": true},
               "7": {"x": 0.5, "y": 0.5, "pz": 2.0, "t": 0.3}},
    "face": {"0": [0, 1, 7], "1": [1, 2, 7], "2": [2, 3, 7], "3": [3, 0, 7]},
    "facedata": {}, "edgedata": {"(0, 7)": {"q": 3.0, "lmin": 0.1}}, "max_vertex": 7, "max_face": 3},
    "name": "FormDiagram", "guid": "00000000-0000-0000-0000-000000000001"})json");
}

TEST(CompasFormImport, DefaultsAreCompasTnaOwnAsCompasLoadsThem) {
  // compas_tna's FormDiagram replaces a file's default pz (5 here) by its own 0 on loading.
  const Scene scene = scene_from_compas_json(small_form(), "small.json");
  EXPECT_EQ(scene.loads(0), 0.0);
  EXPECT_EQ(scene.loads(4), 2.0);
  ASSERT_EQ(scene.num_edges(), 8);
  EXPECT_FALSE(scene.edges_from_file);  // the edges are exactly those of the faces
  for (int e = 0; e < 8; ++e) {
    const bool spoke_0 = scene.edges(e, 0) == 0 && scene.edges(e, 1) == 4;
    EXPECT_EQ(scene.force_densities(e), spoke_0 ? 3.0 : 1.0);
  }
  // t is the thickness, mapped (not carried); vertices without it take COMPAS's 1.
  EXPECT_EQ(scene.thickness, (Eigen::VectorXd(5) << 1, 1, 1, 1, 0.3).finished());
  EXPECT_FALSE(scene.compas->vertex_attributes.contains("7"));
  EXPECT_EQ(scene.compas->edge_attributes["(0, 7)"], json({{"lmin", 0.1}}));
  EXPECT_EQ(scene.compas->guid, "00000000-0000-0000-0000-000000000001");
}

TEST(CompasFormImport, ClockwiseFacesAreReversed) {
  json form = small_form();
  for (auto& face : form["data"]["face"]) std::reverse(face.begin(), face.end());
  CompasImportSummary summary;
  const Scene scene = scene_from_compas_json(form, "cw.json", &summary);
  EXPECT_TRUE(summary.reversed);
  for (const auto& face : scene.faces) {
    double twice = 0;
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      twice += scene.vertices(a, 0) * scene.vertices(b, 1) - scene.vertices(b, 0) * scene.vertices(a, 1);
    }
    EXPECT_GT(twice, 0);
  }
}

// The message of each reader: nlohmann's DOM (scene_from_compas_json) and
// simdjson's (parse_compas_form_diagram); they must be the same.
std::string import_error(const json& root) {
  const std::function<void()> readers[2] = {[&] { scene_from_compas_json(root, "bad.json"); },
                                            [&] { parse_compas_form_diagram(root.dump(), "bad.json"); }};
  return test_support::same_refusal(readers, "bad.json", root.dump());
}

// Both readers give the same scene, byte for byte, for every file compas_tna wrote.
TEST(CompasFormImport, SimdjsonReaderEqualsNlohmannReader) {
  for (const char* name : {"arch_solved.json", "dome_oculus_solved.json", "grid20_self_weight.json", "grid_solved.json",
                           "grid_thickness_solved.json", "horizontal_form.json", "pattern_circular.json",
                           "voussoir_ortho_form.json"}) {
    const std::string path = compas_data_path(name);
    const std::string text = read_input_file(path);
    CompasImportSummary nlohmann_summary, simdjson_summary;
    const Scene expected = scene_from_compas_json(parse_json_text(text, path), path, &nlohmann_summary);
    const Scene scene = parse_compas_form_diagram(text, path, &simdjson_summary);
    EXPECT_EQ(scene_to_json_text(scene), scene_to_json_text(expected)) << name;
    EXPECT_EQ(simdjson_summary.edges, nlohmann_summary.edges) << name;
    EXPECT_EQ(simdjson_summary.non_edges, nlohmann_summary.non_edges) << name;
    EXPECT_EQ(simdjson_summary.other_faces, nlohmann_summary.other_faces) << name;
  }
}

// A key given twice in one object takes its last value, as nlohmann's DOM
// has it; the members are read in ascending key order whatever the file's.
TEST(CompasFormImport, SimdjsonReaderTakesARepeatedKeysLastValue) {
  json form = small_form();
  std::string text = form.dump();
  const std::string vertex = "\"vertex\":{";
  text.insert(text.find(vertex) + vertex.size(), "\"7\":{\"x\":99.0},");
  const Scene expected = scene_from_compas_json(json::parse(text), "twice.json");
  EXPECT_EQ(scene_to_json_text(parse_compas_form_diagram(text, "twice.json")), scene_to_json_text(expected));
  EXPECT_NE(expected.vertices(7, 0), 99.0);
}

TEST(CompasFormImport, BadFilesNameTheElement) {
  const json force = data_file("force_diagram.json");
  EXPECT_NE(import_error(force).find("dtype: is \"compas_tna.diagrams/ForceDiagram\""), std::string::npos);

  json compas1 = {{"dtype", "compas_tna.diagrams/FormDiagram"}, {"value", small_form()["data"]}};
  EXPECT_NE(import_error(compas1).find("COMPAS 1"), std::string::npos);

  EXPECT_NE(import_error(json::parse(R"({"vertices": [[0, 0]]})")).find("a Voussoir scene"), std::string::npos);

  json missing = small_form();
  missing["data"]["face"]["2"] = {2, 3, 9};
  EXPECT_NE(import_error(missing).find("data.face.2[2]: names vertex 9"), std::string::npos);

  json tension = small_form();
  tension["data"]["edgedata"]["(0, 7)"]["q"] = -1.0;
  EXPECT_NE(import_error(tension).find("data.edgedata.(0, 7).q: is -1"), std::string::npos);

  json bad_key = small_form();
  bad_key["data"]["edgedata"]["(7, 0)"] = json::object();
  EXPECT_NE(import_error(bad_key).find("data.edgedata.(7, 0): is not sorted"), std::string::npos);

  json flag = small_form();
  flag["data"]["vertex"]["7"]["is_support"] = "yes";
  EXPECT_NE(import_error(flag).find("data.vertex.7.is_support: is not true or false"), std::string::npos);

  json twice = small_form();
  twice["data"]["vertex"]["07"] = {{"x", 2.0}};
  EXPECT_NE(import_error(twice).find("is listed twice"), std::string::npos);

  json thin = small_form();
  thin["data"]["vertex"]["7"]["t"] = -0.5;
  EXPECT_NE(import_error(thin).find("data.vertex.7.t: is negative"), std::string::npos);

  json huge = small_form();
  huge["data"]["vertex"]["1"]["y"] = 1e70;
  EXPECT_NE(import_error(huge).find("data.vertex.1.y: has a magnitude above 1e60"), std::string::npos);
}

TEST(CompasFormImport, NaNWrittenByPythonIsLocated) {
  const std::string text = "{\"dtype\": \"compas_tna.diagrams/FormDiagram\",\n \"data\": {\"vertex\": {\"0\": {\"z\": NaN}}}}";
  for (int reader = 0; reader < 2; ++reader) {
    try {
      if (reader == 0) parse_json_text(text, "nan.json");
      else parse_compas_form_diagram(text, "nan.json");
      ADD_FAILURE() << "NaN was accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("nan.json: line 2, column"), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("NaN"), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace voussoir
