#include "core/compas/compas_form_import.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/compas/compas_defaults.h"
#include "core/compas/compas_keys.h"
#include "core/input_error.h"
#include "core/network.h"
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
struct VertexEntry {
  long long key = 0;
  Json attributes;
};

template <class Json>
struct FaceEntry {
  long long key = 0;
  std::vector<long long> vertices;     // vertex keys, as COMPAS keeps them
  std::optional<Json> attributes;      // its facedata, if any
  bool loaded = true;
  bool walks_a_vertex_twice = false;
};

template <class Json>
void check_document(const Reader& in, const Json& root) {
  if (!root.is_object()) in.fail("top level", "is not a JSON object", "give a file written by compas.json_dump");
  if (!root.contains("dtype")) {
    if (root.contains("vertices"))
      in.fail("top level", "is a Voussoir scene, not a COMPAS file", "use the scene directly, or export-compas it");
    in.fail("dtype", "is missing: this is not a COMPAS data file", "give a file written by compas.json_dump(form, path)");
  }
  if (!root["dtype"].is_string()) in.fail("dtype", "is not a string", "give a file written by compas.json_dump");
  const std::string dtype = root["dtype"].template get<std::string>();
  if (root.contains("value") && !root.contains("data"))
    in.fail("value", "holds the data the COMPAS 1.x way (\"value\", not \"data\"): a COMPAS 1 file",
            "load it with COMPAS 1 and save it as a mesh, or rebuild it with COMPAS 2 (compas.json_dump)");
  if (dtype != kFormDiagramType && dtype != kMeshType)
    in.fail("dtype", "is \"" + dtype + "\": import-compas reads a " + kFormDiagramType + " (or a " + kMeshType + ")",
            "give the form diagram's file (a force diagram goes with it: import-compas FORM.json --force FORCE.json)");
  if (!root.contains("data") || !root["data"].is_object())
    in.fail("data", "is missing or not an object", "give a file written by compas.json_dump with COMPAS 2");
}

// data.NAME, an object, or nullopt when it is missing or null.
template <class Json>
std::optional<Json> data_object(const Reader& in, const Json& data, const char* name, bool required) {
  if (!data.contains(name) || data[name].is_null()) {
    if (required) in.fail(std::string("data.") + name, "is missing", "give a file written by compas.json_dump with COMPAS 2");
    return std::nullopt;
  }
  if (!data[name].is_object()) in.fail(std::string("data.") + name, "is not an object", "write it as COMPAS does: { ... }");
  return data[name];
}

template <class Json>
json data_object_json(const Reader& in, const Json& data, const char* name) {
  const std::optional<Json> object = data_object(in, data, name, false);
  return object ? object->to_json() : json::object();
}

// Sorts entries by their COMPAS key, refusing a key given twice ("9" and
// "09" are one key).
template <class Entry>
void sort_by_key(const Reader& in, std::vector<Entry>& entries, const std::string& table) {
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; });
  for (size_t k = 1; k < entries.size(); ++k)
    if (entries[k].key == entries[k - 1].key)
      in.fail("data." + table + "." + std::to_string(entries[k].key), "is listed twice (keys with leading zeros?)",
              "give each " + table + " one key");
}

template <class Json>
std::vector<VertexEntry<Json>> read_vertices(const Reader& in, const Json& data) {
  std::vector<VertexEntry<Json>> vertices;
  const auto members = data_object(in, data, "vertex", true)->members();
  vertices.reserve(members.size());
  for (const auto& [key, value] : members) {
    const std::string element = "data.vertex." + std::string(key);
    const long long parsed = parse_compas_key(in, key, element);
    if (!value.is_object()) in.fail(element, "is not an object of attributes", "write it as {\"x\": ..., ...}");
    vertices.push_back({parsed, value});
  }
  sort_by_key(in, vertices, "vertex");
  return vertices;
}

// Cleans a face as COMPAS's Mesh.add_face does: a closing repeat of the first
// vertex and consecutive repeats are dropped; under 3 vertices the face is skipped.
std::vector<long long> cleaned_face(std::vector<long long> keys) {
  if (keys.size() > 1 && keys.back() == keys.front()) keys.pop_back();
  std::vector<long long> cleaned;
  for (size_t k = 0; k < keys.size(); ++k)
    if (keys[k] != keys[(k + 1) % keys.size()]) cleaned.push_back(keys[k]);
  return cleaned;
}

template <class Json>
std::vector<FaceEntry<Json>> read_faces(const Reader& in, const Json& data,
                                        const std::unordered_map<long long, int>& index_of_key) {
  const auto table = data_object(in, data, "face", true)->members();
  std::unordered_map<std::string_view, Json> facedata;
  if (const std::optional<Json> object = data_object(in, data, "facedata", false))
    for (const auto& [key, value] : object->members()) facedata.emplace(key, value);
  std::vector<FaceEntry<Json>> faces;
  faces.reserve(table.size());
  for (const auto& [key, value] : table) {
    const std::string element = "data.face." + std::string(key);
    FaceEntry<Json> face;
    face.key = parse_compas_key(in, key, element);
    if (!value.is_array()) in.fail(element, "is not an array of vertex keys", "write it as [u, v, w, ...]");
    std::vector<long long> keys;
    size_t k = 0;
    for (const Json corner : value) {
      if (!corner.is_number_integer())
        in.fail(element + "[" + std::to_string(k) + "]", "is not an integer vertex key", "write the vertex's key");
      keys.push_back(corner.template get<long long>());
      if (!index_of_key.count(keys.back()))
        in.fail(element + "[" + std::to_string(k) + "]",
                "names vertex " + std::to_string(keys.back()) + ", which is not in data.vertex",
                "add the vertex or correct the face");
      ++k;
    }
    face.vertices = cleaned_face(std::move(keys));
    if (face.vertices.size() < 3) continue;  // COMPAS skips it too
    face.walks_a_vertex_twice =
        std::unordered_set<long long>(face.vertices.begin(), face.vertices.end()).size() != face.vertices.size();
    const auto found = facedata.find(key);
    if (found != facedata.end()) {
      const Json& attributes = found->second;
      const std::string path = "data.facedata." + std::string(key);
      if (!attributes.is_object()) in.fail(path, "is not an object", "write it as { ... }");
      face.attributes = attributes;
      if (attributes.contains("_is_loaded")) face.loaded = compas_flag(in, attributes["_is_loaded"], path + "._is_loaded");
    }
    faces.push_back(std::move(face));
  }
  sort_by_key(in, faces, "face");
  return faces;
}

// Attributes other than `mapped`, or nothing.
template <class Json>
json unmapped(const std::optional<Json>& attributes, std::initializer_list<const char*> mapped) {
  json rest = json::object();
  if (!attributes) return rest;
  for (const auto& [key, value] : attributes->members())
    if (std::none_of(mapped.begin(), mapped.end(), [&key = key](const char* name) { return key == name; }))
      rest[std::string(key)] = value.to_json();
  return rest;
}

template <class Json>
double attribute_number(const Reader& in, const std::optional<Json>& attributes, const char* name, double fallback,
                        const std::string& element) {
  if (!attributes || !attributes->contains(name)) return fallback;
  return in.number((*attributes)[name], element + "." + name);
}

template <class Json>
void read_vertex_attributes(const Reader& in, const std::vector<VertexEntry<Json>>& vertices, Scene& scene,
                            CompasDiagramRecord& record) {
  const int count = static_cast<int>(vertices.size());
  scene.vertices.resize(count, 3);
  scene.loads.resize(count);
  Eigen::VectorXd thickness(count);
  bool any_thickness = false;
  for (int i = 0; i < count; ++i) {
    const std::string element = "data.vertex." + std::to_string(vertices[i].key);
    const std::optional<Json> attributes = vertices[i].attributes;
    const char* axes[3] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c) {
      scene.vertices(i, c) = attribute_number(in, attributes, axes[c], 0.0, element);
      if (std::abs(scene.vertices(i, c)) > 1e60)
        in.fail(element + "." + axes[c], "has a magnitude above 1e60: squared lengths would overflow",
                "express the diagram in a unit that keeps coordinates within +-1e60 (e.g. metres)");
    }
    scene.loads(i) = attribute_number(in, attributes, "pz", kDefaultLoad, element);
    any_thickness = any_thickness || attributes->contains("t");
    thickness(i) = attribute_number(in, attributes, "t", kDefaultThickness, element);
    if (thickness(i) < 0)
      in.fail(element + ".t", "is negative (" + std::to_string(thickness(i)) + ")",
              "give a thickness t >= 0 (0: no self-weight at the vertex)");
    if (attributes->contains("is_support") && compas_flag(in, (*attributes)["is_support"], element + ".is_support"))
      scene.supports.push_back(i);
    json rest = unmapped(attributes, {"x", "y", "z", "is_support", "pz", "t"});
    if (!rest.empty()) record.vertex_attributes[std::to_string(vertices[i].key)] = std::move(rest);
    record.vertex_keys.push_back(vertices[i].key);
  }
  if (any_thickness) scene.thickness = std::move(thickness);  // none given: t = 1 everywhere, as no thickness
  if (count > 1) {  // as the scene reader: squared lengths would underflow
    const double extent = (scene.vertices.leftCols(2).colwise().maxCoeff() -
                           scene.vertices.leftCols(2).colwise().minCoeff()).maxCoeff();
    if (extent > 0 && extent < 1e-60)
      in.fail("data.vertex", "the plan spans only " + std::to_string(extent) + ": squared lengths would underflow",
              "express the diagram in a unit in which it spans more than 1e-60 (e.g. metres)");
  }
}

double signed_plan_area(const Eigen::MatrixX3d& vertices, const std::vector<int>& face) {
  double twice = 0;
  for (size_t k = 0; k < face.size(); ++k) {
    const int a = face[k], b = face[(k + 1) % face.size()];
    twice += vertices(a, 0) * vertices(b, 1) - vertices(b, 0) * vertices(a, 1);
  }
  return twice / 2;
}

// Scene faces (loaded, each vertex once) and the rest into the record;
// reversed all together when the loaded ones run clockwise in plan.
template <class Json>
void split_faces(std::vector<FaceEntry<Json>>& faces, const std::unordered_map<long long, int>& index_of_key,
                 Scene& scene, CompasDiagramRecord& record, CompasImportSummary& summary) {
  double total_area = 0;
  for (const FaceEntry<Json>& face : faces) {
    if (!face.loaded || face.walks_a_vertex_twice) continue;
    std::vector<int> indices;
    for (long long key : face.vertices) indices.push_back(index_of_key.at(key));
    total_area += signed_plan_area(scene.vertices, indices);
  }
  summary.reversed = total_area < 0;
  for (FaceEntry<Json>& face : faces) {
    if (summary.reversed) std::reverse(face.vertices.begin(), face.vertices.end());
    json rest = unmapped(face.attributes, {"_is_loaded"});
    if (!rest.empty()) record.face_attributes[std::to_string(face.key)] = std::move(rest);
    if (!face.loaded || face.walks_a_vertex_twice) {
      record.other_faces.push_back({face.key, face.vertices, face.loaded});
      continue;
    }
    std::vector<int> indices;
    for (long long key : face.vertices) indices.push_back(index_of_key.at(key));
    scene.faces.push_back(std::move(indices));
    record.face_keys.push_back(face.key);
  }
}

// Edges: the sides of every face (loaded or not) with _is_edge true, each
// once as (min, max) in order of first appearance, q from the edge data.
template <class Json>
void read_edges(const Reader& in, const Json& data, const std::vector<FaceEntry<Json>>& faces,
                const std::unordered_map<long long, int>& index_of_key, Scene& scene, CompasDiagramRecord& record,
                CompasImportSummary& summary) {
  std::unordered_map<EdgeKey, Json, EdgeKeyHash> attributes_of;
  if (const std::optional<Json> edgedata = data_object(in, data, "edgedata", false)) {
    const auto members = edgedata->members();
    attributes_of.reserve(members.size());
    for (const auto& [key, value] : members) {
      const std::string element = "data.edgedata." + std::string(key);
      if (!value.is_object()) in.fail(element, "is not an object", "write it as { ... }");
      attributes_of.insert_or_assign(parse_edge_key(in, key, element), value);
    }
  }
  std::unordered_set<EdgeKey, EdgeKeyHash> seen;
  seen.reserve(attributes_of.size());
  std::vector<std::pair<int, int>> edges;
  std::vector<double> force_densities;
  for (const FaceEntry<Json>& face : faces)
    for (size_t k = 0; k < face.vertices.size(); ++k) {
      const EdgeKey key = make_edge_key(face.vertices[k], face.vertices[(k + 1) % face.vertices.size()]);
      if (!seen.insert(key).second) continue;
      const auto found = attributes_of.find(key);
      const std::optional<Json> attributes =
          found == attributes_of.end() ? std::nullopt : std::optional<Json>(found->second);
      const bool is_edge = !attributes || !attributes->contains("_is_edge") ||
                           compas_flag(in, (*attributes)["_is_edge"], "data.edgedata." + edge_key_text(key) + "._is_edge");
      json rest = unmapped(attributes, is_edge ? std::initializer_list<const char*>{"q", "_is_edge"}
                                               : std::initializer_list<const char*>{"_is_edge"});
      if (!rest.empty()) record.edge_attributes[edge_key_text(key)] = std::move(rest);
      if (!is_edge) {
        ++summary.non_edges;
        continue;
      }
      const double q = attributes && attributes->contains("q")
                           ? in.number((*attributes)["q"], "data.edgedata." + edge_key_text(key) + ".q")
                           : kDefaultForceDensity;
      if (q < 0)
        in.fail("data.edgedata." + edge_key_text(key) + ".q",
                "is " + std::to_string(q) + ": a tension edge, and Voussoir's networks are in compression",
                "give q >= 0, or set its _is_edge to false");
      edges.emplace_back(index_of_key.at(key.first), index_of_key.at(key.second));
      force_densities.push_back(q);
    }
  // Edge data of pairs that are no face side: kept as they were.
  for (const auto& [key, attributes] : attributes_of)
    if (!seen.count(key)) record.edge_attributes[edge_key_text(key)] = attributes.to_json();
  scene.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) {
    scene.edges(static_cast<Eigen::Index>(e), 0) = edges[e].first;
    scene.edges(static_cast<Eigen::Index>(e), 1) = edges[e].second;
  }
  scene.force_densities = Eigen::Map<const Eigen::VectorXd>(force_densities.data(), force_densities.size());
  const Eigen::MatrixX2i from_faces = edges_from_faces(scene.faces);
  scene.edges_from_file = !(from_faces.rows() == scene.edges.rows() && from_faces == scene.edges);
}

template <class Json>
std::string optional_text(const Reader& in, const Json& root, const char* name) {
  if (!root.contains(name) || root[name].is_null()) return "";
  if (!root[name].is_string()) in.fail(name, "is not a string", "write it as \"...\"");
  return root[name].template get<std::string>();
}

template <class Json>
long long optional_counter(const Reader& in, const Json& data, const char* name) {
  if (!data.contains(name) || data[name].is_null()) return -1;
  if (!data[name].is_number_integer()) in.fail(std::string("data.") + name, "is not an integer", "write it as COMPAS does");
  return data[name].template get<long long>();
}

// The file's own record: its name, guid, attributes, defaults and counters.
template <class Json>
CompasDiagramRecord read_record_header(const Reader& in, const Json& root, const Json& data) {
  CompasDiagramRecord record;
  record.dtype = root["dtype"].template get<std::string>();
  record.name = optional_text(in, root, "name");
  if (record.name.empty()) record.name = "FormDiagram";  // a FormDiagram's own name, as COMPAS loads it
  record.guid = optional_text(in, root, "guid");
  record.attributes = data_object_json(in, data, "attributes");
  // The defaults COMPAS holds after loading: its own over the file's.
  record.default_vertex_attributes =
      with_tna_defaults<json>(tna_default_vertex_attributes(), data_object_json(in, data, "default_vertex_attributes"));
  record.default_edge_attributes =
      with_tna_defaults<json>(tna_default_edge_attributes(), data_object_json(in, data, "default_edge_attributes"));
  record.default_face_attributes =
      with_tna_defaults<json>(tna_default_face_attributes(), data_object_json(in, data, "default_face_attributes"));
  record.max_vertex = optional_counter(in, data, "max_vertex");
  record.max_face = optional_counter(in, data, "max_face");
  return record;
}

template <class Json>
Scene scene_from_compas_document(const Json& root, const std::string& source, CompasImportSummary* summary_out) {
  const Reader in{source};
  check_document(in, root);
  const Json data = root["data"];
  CompasImportSummary summary;
  Scene scene;
  CompasDiagramRecord record = read_record_header(in, root, data);

  const std::vector<VertexEntry<Json>> vertices = read_vertices(in, data);
  std::unordered_map<long long, int> index_of_key;
  index_of_key.reserve(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) index_of_key[vertices[i].key] = static_cast<int>(i);
  read_vertex_attributes(in, vertices, scene, record);
  std::vector<FaceEntry<Json>> faces = read_faces(in, data, index_of_key);
  split_faces(faces, index_of_key, scene, record, summary);
  read_edges(in, data, faces, index_of_key, scene, record, summary);
  // The counters stay above every key (a file may say less; export writes the larger).
  if (!vertices.empty()) record.max_vertex = std::max(record.max_vertex, vertices.back().key);
  if (!faces.empty()) record.max_face = std::max(record.max_face, faces.back().key);

  summary.vertices = scene.num_vertices();
  summary.faces = static_cast<int>(scene.faces.size());
  summary.other_faces = static_cast<int>(record.other_faces.size());
  summary.edges = scene.num_edges();
  summary.supports = static_cast<int>(scene.supports.size());
  scene.compas = std::move(record);
  if (summary_out) *summary_out = summary;
  return scene;
}

}  // namespace

Scene scene_from_compas_json(const json& root, const std::string& source, CompasImportSummary* summary) {
  return scene_from_compas_document(NlohmannValue(root), source, summary);
}

Scene scene_from_compas_simdjson(const simdjson::dom::element& root, const std::string& source,
                                 CompasImportSummary* summary) {
  return scene_from_compas_document(SimdValue(root), source, summary);
}

Scene parse_compas_form_diagram(const std::string& text, const std::string& source, CompasImportSummary* summary) {
  simdjson::dom::parser parser;
  simdjson::dom::element root;
  if (parser.parse(text).get(root) == simdjson::SUCCESS) return scene_from_compas_simdjson(root, source, summary);
  return scene_from_compas_json(parse_json_text(text, source), source, summary);
}

Scene read_compas_form_diagram(const std::string& path, CompasImportSummary* summary) {
  return parse_compas_form_diagram(read_input_file(path), path, summary);
}

}  // namespace voussoir
