#include "core/compas/compas_form_export.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/compas/compas_defaults.h"
#include "core/compas/compas_keys.h"
#include "core/input_error.h"
#include "core/json_text.h"
#include "core/scene_io.h"
#include "core/scene_self_weight.h"

namespace voussoir {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;
using namespace compas_files;

struct OutFace {
  long long key = 0;
  std::vector<int> vertices;  // scene vertex indices
  bool loaded = true;
  std::string element;        // how the scene names it, for messages
};

}  // namespace

bool compas_record_fits(const Scene& scene) {
  if (!scene.compas) return false;
  const CompasDiagramRecord& record = *scene.compas;
  if (static_cast<int>(record.vertex_keys.size()) != scene.num_vertices() ||
      record.face_keys.size() != scene.faces.size())
    return false;
  const std::unordered_set<long long> vertex_keys(record.vertex_keys.begin(), record.vertex_keys.end());
  std::unordered_set<long long> face_keys(record.face_keys.begin(), record.face_keys.end());
  if (face_keys.size() != record.face_keys.size()) return false;
  for (const auto& face : record.other_faces) {
    if (!face_keys.insert(face.key).second) return false;
    for (long long key : face.vertices)
      if (!vertex_keys.count(key)) return false;
  }
  return true;
}

namespace {

struct Keys {
  std::vector<long long> of_vertex;  // #V
  std::unordered_map<long long, int> index_of;
};

Keys vertex_keys(const Scene& scene, bool kept) {
  Keys keys;
  keys.of_vertex.resize(static_cast<size_t>(scene.num_vertices()));
  if (kept)
    keys.of_vertex = scene.compas->vertex_keys;
  else
    std::iota(keys.of_vertex.begin(), keys.of_vertex.end(), 0LL);
  for (size_t i = 0; i < keys.of_vertex.size(); ++i) keys.index_of[keys.of_vertex[i]] = static_cast<int>(i);
  return keys;
}

std::vector<OutFace> scene_and_record_faces(const Scene& scene, bool kept, const Keys& keys) {
  std::vector<OutFace> faces;
  for (size_t f = 0; f < scene.faces.size(); ++f)
    faces.push_back({kept ? scene.compas->face_keys[f] : static_cast<long long>(f), scene.faces[f], true,
                     "faces[" + std::to_string(f) + "]"});
  if (kept)
    for (size_t f = 0; f < scene.compas->other_faces.size(); ++f) {
      const auto& other = scene.compas->other_faces[f];
      OutFace face{other.key, {}, other.loaded, "compas.other_faces[" + std::to_string(f) + "]"};
      for (long long key : other.vertices) face.vertices.push_back(keys.index_of.at(key));
      faces.push_back(std::move(face));
    }
  return faces;
}

int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

// The closed walk around each tree of `edges` (rows of scene.edges on no
// face), from its lowest vertex, visiting neighbours in ascending order: the
// face COMPAS's Mesh.from_lines makes around a tree of lines.
std::vector<std::vector<int>> tree_walks(const Scene& scene, const std::vector<int>& edges, const std::string& source) {
  const int count = scene.num_vertices();
  std::vector<int> parent(static_cast<size_t>(count));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::vector<int>> neighbours(static_cast<size_t>(count));
  for (int e : edges) {
    const int a = scene.edges(e, 0), b = scene.edges(e, 1);
    const int ra = find_root(parent, a), rb = find_root(parent, b);
    if (ra == rb)
      throw InputError(source, "edges[" + std::to_string(e) + "]",
                       "lies on no face and closes a loop of such edges; a COMPAS mesh keeps edges only as sides of faces",
                       "add the loop's polygon to faces");
    parent[std::max(ra, rb)] = std::min(ra, rb);
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  }
  for (auto& list : neighbours) std::sort(list.begin(), list.end());
  std::vector<std::vector<int>> walks;
  std::vector<bool> visited(static_cast<size_t>(count), false);
  for (int root = 0; root < count; ++root) {
    if (visited[root] || neighbours[root].empty()) continue;
    std::vector<int> walk;
    std::vector<std::pair<int, size_t>> stack = {{root, 0}};
    visited[root] = true;
    walk.push_back(root);
    while (!stack.empty()) {
      auto& [vertex, next] = stack.back();
      if (next < neighbours[vertex].size()) {
        const int child = neighbours[vertex][next++];
        if (visited[child]) continue;
        visited[child] = true;
        walk.push_back(child);
        stack.push_back({child, 0});
      } else {
        stack.pop_back();
        if (!stack.empty()) walk.push_back(stack.back().first);
      }
    }
    walk.pop_back();  // back at the root
    walks.push_back(std::move(walk));
  }
  return walks;
}

// Every directed side once: COMPAS's half-edge mesh holds one face per side.
void check_orientation(const std::vector<OutFace>& faces, const std::string& source) {
  std::unordered_map<EdgeKey, size_t, EdgeKeyHash> face_of_side;
  size_t count = 0;
  for (const OutFace& face : faces) count += face.vertices.size();
  face_of_side.reserve(count);
  for (size_t f = 0; f < faces.size(); ++f) {
    const auto& v = faces[f].vertices;
    for (size_t k = 0; k < v.size(); ++k) {
      const EdgeKey side{v[k], v[(k + 1) % v.size()]};
      const auto [it, inserted] = face_of_side.emplace(side, f);
      if (!inserted && it->second != f)
        throw InputError(source, faces[f].element,
                         "walks the side " + std::to_string(side.first) + " -> " + std::to_string(side.second) +
                             " in the same direction as " + faces[it->second].element,
                         "orient every face counter-clockwise in plan (a COMPAS mesh needs consistent faces)");
    }
  }
}

const json* carried(const json& table, const std::string& key) {
  const auto it = table.find(key);
  return it == table.end() ? nullptr : &*it;
}

// `"key": ` (keys carried from the imported file may need escaping) after a ", " unless it is the table's first entry.
void append_entry_key(std::string& out, bool& first, const std::string& key) {
  if (!first) out += ", ";
  first = false;
  append_json_string(out, key);
  out += ": ";
}

// One entry's attributes, written compact as nlohmann's dump() writes an
// object: in the order they were first set, a name set again keeping its
// place with the new value (as an ordered_json would). Reused from entry to
// entry, so a table of 100k entries allocates nothing per entry.
class AttributeText {
 public:
  void clear() {
    names_.clear();
    ranges_.clear();
    buffer_.clear();
  }
  void set_number(std::string_view name, double value) {
    const size_t start = buffer_.size();
    append_json_number(buffer_, value);
    set(name, start);
  }
  void set_flag(std::string_view name, bool value) {
    const size_t start = buffer_.size();
    buffer_ += value ? "true" : "false";
    set(name, start);
  }
  // The attributes carried from the imported file (an object), if any.
  void carry(const json* rest) {
    if (!rest) return;
    for (auto it = rest->begin(); it != rest->end(); ++it) {
      const size_t start = buffer_.size();
      buffer_ += it.value().dump();
      set(it.key(), start);
    }
  }
  void append_to(std::string& out) const {
    out += '{';
    for (size_t k = 0; k < names_.size(); ++k) {
      if (k > 0) out += ',';
      append_json_string(out, names_[k]);
      out += ':';
      out.append(buffer_, ranges_[k].first, ranges_[k].second - ranges_[k].first);
    }
    out += '}';
  }

 private:
  void set(std::string_view name, size_t start) {
    const std::pair<size_t, size_t> range{start, buffer_.size()};
    for (size_t k = 0; k < names_.size(); ++k)
      if (names_[k] == name) {
        ranges_[k] = range;
        return;
      }
    names_.push_back(name);
    ranges_.push_back(range);
  }

  std::vector<std::string_view> names_;  // literals, or keys of the record (alive while writing)
  std::vector<std::pair<size_t, size_t>> ranges_;
  std::string buffer_;
};

void append_vertex_table(std::string& out, const Scene& scene, const Keys& keys, const CompasDiagramRecord& record,
                         const std::string& source) {
  out += ", \"vertex\": {";
  bool first = true;
  const std::vector<bool> supported = scene.supported_mask();
  // pz: the fixed loads, to which compas_tna adds its self-weight.
  const Eigen::VectorXd fixed_loads = scene_fixed_loads(scene, source);
  AttributeText attributes;
  for (int i = 0; i < scene.num_vertices(); ++i) {
    const std::string key = std::to_string(keys.of_vertex[i]);
    attributes.clear();
    attributes.set_number("x", scene.vertices(i, 0));
    attributes.set_number("y", scene.vertices(i, 1));
    attributes.set_number("z", scene.vertices(i, 2));
    attributes.carry(carried(record.vertex_attributes, key));
    attributes.set_flag("is_support", supported[i]);
    if (scene.loads.size() == scene.num_vertices()) attributes.set_number("pz", fixed_loads(i));
    if (scene.thickness.size() == scene.num_vertices()) attributes.set_number("t", scene.thickness(i));
    append_entry_key(out, first, key);
    attributes.append_to(out);
  }
  out += "}";
}

void append_face_tables(std::string& out, const std::vector<OutFace>& faces, const Keys& keys,
                        const CompasDiagramRecord& record) {
  out += ", \"face\": {";
  bool first = true;
  for (const OutFace& face : faces) {
    append_entry_key(out, first, std::to_string(face.key));
    out += '[';
    for (size_t k = 0; k < face.vertices.size(); ++k) {
      if (k > 0) out += ',';
      append_json_integer(out, keys.of_vertex[face.vertices[k]]);
    }
    out += ']';
  }
  out += "}, \"facedata\": {";
  first = true;
  AttributeText attributes;
  for (const OutFace& face : faces) {
    const std::string key = std::to_string(face.key);
    attributes.clear();
    attributes.carry(carried(record.face_attributes, key));
    attributes.set_flag("_is_loaded", face.loaded);
    append_entry_key(out, first, key);
    attributes.append_to(out);
  }
  out += "}";
}

// Every side once (in face order): _is_edge, and q on the scene's edges.
void append_edge_table(std::string& out, const Scene& scene, const std::vector<OutFace>& faces, const Keys& keys,
                       const CompasDiagramRecord& record,
                       const std::unordered_map<EdgeKey, int, EdgeKeyHash>& edge_of, CompasExportSummary& summary) {
  out += ", \"edgedata\": {";
  bool first = true;
  std::unordered_set<std::string> written;
  std::unordered_set<EdgeKey, EdgeKeyHash> seen;
  seen.reserve(edge_of.size() * 2 + 16);
  AttributeText attributes;
  for (const OutFace& face : faces)
    for (size_t k = 0; k < face.vertices.size(); ++k) {
      const EdgeKey side = make_edge_key(face.vertices[k], face.vertices[(k + 1) % face.vertices.size()]);
      if (!seen.insert(side).second) continue;
      const std::string key = edge_key_text(make_edge_key(keys.of_vertex[side.first], keys.of_vertex[side.second]));
      attributes.clear();
      attributes.carry(carried(record.edge_attributes, key));
      const auto edge = edge_of.find(side);
      const bool is_edge = edge != edge_of.end();
      attributes.set_flag("_is_edge", is_edge);
      if (is_edge && scene.force_densities.size() == scene.num_edges())
        attributes.set_number("q", scene.force_densities(edge->second));
      ++(is_edge ? summary.edges : summary.non_edges);
      if (!record.edge_attributes.empty()) written.insert(key);
      append_entry_key(out, first, key);
      attributes.append_to(out);
    }
  // Edge data the file had for pairs that are no side: back as they were.
  for (auto it = record.edge_attributes.begin(); it != record.edge_attributes.end(); ++it)
    if (!written.count(it.key())) {
      append_entry_key(out, first, it.key());
      out += it.value().dump();
    }
  out += "}";
}

}  // namespace

std::string compas_text_from_scene(const Scene& scene, const std::string& source, CompasExportSummary* summary_out) {
  CompasExportSummary summary;
  summary.kept_record = compas_record_fits(scene);
  const CompasDiagramRecord empty_record;
  const CompasDiagramRecord& record = summary.kept_record ? *scene.compas : empty_record;
  const Keys keys = vertex_keys(scene, summary.kept_record);
  std::vector<OutFace> faces = scene_and_record_faces(scene, summary.kept_record, keys);

  // Scene edges on no face get tree faces.
  std::unordered_set<EdgeKey, EdgeKeyHash> sides;
  sides.reserve(2 * static_cast<size_t>(scene.num_edges()) + 16);
  for (const OutFace& face : faces)
    for (size_t k = 0; k < face.vertices.size(); ++k)
      sides.insert(make_edge_key(face.vertices[k], face.vertices[(k + 1) % face.vertices.size()]));
  std::unordered_map<EdgeKey, int, EdgeKeyHash> edge_of;
  edge_of.reserve(static_cast<size_t>(scene.num_edges()));
  std::vector<int> faceless;
  for (int e = 0; e < scene.num_edges(); ++e) {
    const EdgeKey key = make_edge_key(scene.edges(e, 0), scene.edges(e, 1));
    edge_of[key] = e;
    if (!sides.count(key)) faceless.push_back(e);
  }
  long long max_face = record.max_face;
  for (const OutFace& face : faces) max_face = std::max(max_face, face.key);
  for (auto& walk : tree_walks(scene, faceless, source)) {
    faces.push_back({++max_face, std::move(walk), true, "the edges on no face"});
    ++summary.tree_faces;
  }
  check_orientation(faces, source);
  std::sort(faces.begin(), faces.end(), [](const OutFace& a, const OutFace& b) { return a.key < b.key; });

  std::string out = "{\"dtype\": \"" + std::string(kFormDiagramType) + "\", \"data\": {";
  out += "\"attributes\": " + ordered_json(record.attributes).dump();
  out += ", \"default_vertex_attributes\": " +
         with_tna_defaults<ordered_json>(tna_default_vertex_attributes(), record.default_vertex_attributes).dump();
  out += ", \"default_edge_attributes\": " +
         with_tna_defaults<ordered_json>(tna_default_edge_attributes(), record.default_edge_attributes).dump();
  out += ", \"default_face_attributes\": " +
         with_tna_defaults<ordered_json>(tna_default_face_attributes(), record.default_face_attributes).dump();
  append_vertex_table(out, scene, keys, record, source);
  append_face_tables(out, faces, keys, record);
  append_edge_table(out, scene, faces, keys, record, edge_of, summary);
  long long max_vertex = record.max_vertex;
  for (long long key : keys.of_vertex) max_vertex = std::max(max_vertex, key);
  out += ", \"max_vertex\": " + std::to_string(max_vertex) + ", \"max_face\": " + std::to_string(max_face) + "}";
  out += ", \"inheritance\": [\"compas_tna.diagrams/Diagram\", \"compas.datastructures/Mesh\"]";
  out += ", \"name\": " + ordered_json(record.name.empty() ? std::string("FormDiagram") : record.name).dump();
  if (!record.guid.empty()) out += ", \"guid\": " + ordered_json(record.guid).dump();
  out += "}\n";

  summary.vertices = scene.num_vertices();
  summary.faces = static_cast<int>(scene.faces.size());
  summary.other_faces = static_cast<int>(faces.size()) - summary.faces;
  if (summary_out) *summary_out = summary;
  return out;
}

void write_compas_form_diagram(const Scene& scene, const std::string& path, CompasExportSummary* summary) {
  check_scene_finite(scene, path);
  write_file_atomically(path, compas_text_from_scene(scene, path, summary));
}

}  // namespace voussoir
