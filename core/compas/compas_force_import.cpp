#include "core/compas/compas_force_import.h"

#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "core/compas/compas_defaults.h"
#include "core/compas/compas_force_keys.h"
#include "core/compas/compas_form_export.h"
#include "core/compas/compas_keys.h"
#include "core/input_error.h"
#include "core/nlohmann_view.h"
#include "core/scene_io.h"
#include "core/scene_reader.h"
#include "core/simdjson_view.h"

namespace voussoir {
namespace {

using nlohmann::json;
using scene_reading::NlohmannValue;
using scene_reading::Reader;
using scene_reading::SimdValue;
using namespace compas_files;

template <class Json>
Json force_data(const Reader& in, const Json& root) {
  if (!root.is_object() || !root.contains("dtype") || !root["dtype"].is_string())
    in.fail("dtype", "is missing: this is not a COMPAS data file",
            "give a file written by compas.json_dump(force, path)");
  const std::string dtype = root["dtype"].template get<std::string>();
  if (dtype != kForceDiagramType)
    in.fail("dtype", "is \"" + dtype + "\": --force reads a " + kForceDiagramType,
            "give the force diagram's file (ForceDiagram.from_formdiagram(form), saved with compas.json_dump)");
  if (!root.contains("data") || !root["data"].is_object())
    in.fail("data", "is missing or not an object", "give a file written by compas.json_dump with COMPAS 2");
  const Json data = root["data"];
  for (const char* name : {"vertex", "face"})
    if (!data.contains(name) || !data[name].is_object())
      in.fail(std::string("data.") + name, "is missing or not an object", "give a file written by compas.json_dump");
  return data;
}

// Force vertex key -> Voussoir's position (turned by +90 degrees).
template <class Json>
std::unordered_map<long long, Eigen::RowVector2d> read_positions(const Reader& in, const Json& data) {
  std::unordered_map<long long, Eigen::RowVector2d> positions;
  for (const auto& [name, value] : data["vertex"].members()) {
    const std::string element = "data.vertex." + std::string(name);
    const long long key = parse_compas_key(in, name, element);
    if (!value.is_object()) in.fail(element, "is not an object of attributes", "write it as {\"x\": ..., ...}");
    double xy[2] = {0, 0};  // a ForceDiagram's default x and y
    for (int c = 0; c < 2; ++c) {
      const char* axis = c == 0 ? "x" : "y";
      if (!value.contains(axis)) continue;
      xy[c] = in.number(value[axis], element + "." + axis);
      if (std::abs(xy[c]) > 1e60)
        in.fail(element + "." + axis, "has a magnitude above 1e60: squared lengths would overflow",
                "express the diagram in a unit that keeps coordinates within +-1e60");
    }
    if (!positions.emplace(key, voussoir_dual_xy(xy[0], xy[1])).second)
      in.fail(element, "is listed twice (keys with leading zeros?)", "give each vertex one key");
  }
  return positions;
}

// Every side of every force face once: (min key, max key) -> the face naming it.
template <class Json>
std::unordered_map<EdgeKey, std::string, EdgeKeyHash> read_force_edges(
    const Reader& in, const Json& data, const std::unordered_map<long long, Eigen::RowVector2d>& positions) {
  std::unordered_map<EdgeKey, std::string, EdgeKeyHash> edges;
  for (const auto& [name, value] : data["face"].members()) {
    const std::string element = "data.face." + std::string(name);
    parse_compas_key(in, name, element);
    if (!value.is_array()) in.fail(element, "is not an array of vertex keys", "write it as [u, v, w, ...]");
    std::vector<long long> keys;
    for (const Json corner : value) {
      const std::string place = element + "[" + std::to_string(keys.size()) + "]";
      if (!corner.is_number_integer()) in.fail(place, "is not an integer vertex key", "write the vertex's key");
      keys.push_back(corner.template get<long long>());
      if (!positions.count(keys.back()))
        in.fail(place, "names vertex " + std::to_string(keys.back()) + ", which is not in data.vertex",
                "add the vertex or correct the face");
    }
    for (size_t k = 0; k < keys.size(); ++k)
      if (keys[k] != keys[(k + 1) % keys.size()])
        edges.emplace(make_edge_key(keys[k], keys[(k + 1) % keys.size()]), element);
  }
  return edges;
}

std::string form_edge_text(const Scene& scene, const CompasDiagramRecord& record, int e) {
  return "the form's edge " +
         edge_key_text(make_edge_key(record.vertex_keys[scene.edges(e, 0)], record.vertex_keys[scene.edges(e, 1)]));
}

template <class Json>
ForceDiagram force_diagram_from_document(const Scene& scene, const Json& root, const std::string& source,
                                         CompasForceImportSummary* summary_out) {
  const Reader in{source};
  if (!scene.compas || !compas_record_fits(scene))
    in.fail("top level", "cannot be matched to the form: the scene has no COMPAS keys",
            "import the form diagram with import-compas FORM.json --force FORCE.json");
  const CompasDiagramRecord& record = *scene.compas;
  const Json data = force_data(in, root);
  const auto positions = read_positions(in, data);
  const auto force_edges = read_force_edges(in, data, positions);

  const ForceDiagramTopology topology = scene_force_topology(scene);
  const std::vector<long long> keys = dual_vertex_face_keys(scene, record, topology);
  const Eigen::MatrixX2d plan = scene.vertices.leftCols<2>();
  Eigen::MatrixX2d dual = initial_force_diagram(topology, plan, scene.faces, scene.edges);
  std::unordered_set<long long> used_vertices;
  std::unordered_set<EdgeKey, EdgeKeyHash> used_edges;
  for (int e = 0; e < scene.num_edges(); ++e) {
    if (!topology.in_form[e]) continue;
    const int ends[2] = {topology.dual_edges(e, 0), topology.dual_edges(e, 1)};
    for (int d : ends) {
      if (keys[d] < 0)
        in.fail("data", "has no vertex for the outside of " + form_edge_text(scene, record, e) +
                            ", an unsupported boundary edge: the form has no face there",
                "in compas_tna, call form.update_boundaries() before ForceDiagram.from_formdiagram(form)");
      const auto it = positions.find(keys[d]);
      if (it == positions.end())
        in.fail("data.vertex." + std::to_string(keys[d]),
                "is missing: it is the dual of the form's face " + std::to_string(keys[d]) + ", beside " +
                    form_edge_text(scene, record, e),
                "give the force diagram of this form diagram (ForceDiagram.from_formdiagram(form))");
      dual.row(d) = it->second;
      used_vertices.insert(keys[d]);
    }
    const EdgeKey pair = make_edge_key(keys[ends[0]], keys[ends[1]]);
    if (!force_edges.count(pair))
      in.fail("data.face", "has no side " + edge_key_text(pair) + ", the dual of " + form_edge_text(scene, record, e),
              "give the force diagram of this form diagram (ForceDiagram.from_formdiagram(form))");
    used_edges.insert(pair);
  }
  for (const auto& [pair, element] : force_edges)
    if (!used_edges.count(pair))
      in.fail(element, "has the side " + edge_key_text(pair) + ", which is the dual of no edge of the form",
              "give the force diagram of this form diagram (ForceDiagram.from_formdiagram(form))");
  for (const auto& [key, xy] : positions)
    if (!used_vertices.count(key))
      in.fail("data.vertex." + std::to_string(key), "is the dual of no face of the form beside an edge",
              "give the force diagram of this form diagram (ForceDiagram.from_formdiagram(form))");

  CompasForceImportSummary summary;
  summary.vertices = static_cast<int>(positions.size());
  summary.edges = static_cast<int>(force_edges.size());
  summary.max_angle_deg = reciprocal_max_angle_deg(topology, plan, dual, scene.edges);
  if (summary_out) *summary_out = summary;
  return force_diagram_field(topology, dual);
}

}  // namespace

ForceDiagram force_diagram_from_compas_json(const Scene& scene, const json& root, const std::string& source,
                                            CompasForceImportSummary* summary) {
  return force_diagram_from_document(scene, NlohmannValue(root), source, summary);
}

ForceDiagram parse_compas_force_diagram(const Scene& scene, const std::string& text, const std::string& source,
                                        CompasForceImportSummary* summary) {
  simdjson::dom::parser parser;
  simdjson::dom::element root;
  if (parser.parse(text).get(root) == simdjson::SUCCESS)
    return force_diagram_from_document(scene, SimdValue(root), source, summary);
  return force_diagram_from_compas_json(scene, parse_json_text(text, source), source, summary);
}

ForceDiagram read_compas_force_diagram(const Scene& scene, const std::string& path, CompasForceImportSummary* summary) {
  return parse_compas_force_diagram(scene, read_input_file(path), path, summary);
}

}  // namespace voussoir
