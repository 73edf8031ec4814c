#pragma once
// The one scene reader (internal to core): a scene from a parsed JSON
// document, every check and message in one place, whichever parser made the
// document. core/scene_io.cpp runs it on nlohmann's DOM, core/scene_simdjson.cpp
// on simdjson's, whose large arrays it reads without copying them into
// nlohmann values.
//
// Document (a JSON object, the file's top level) provides:
//   bool is_object() const; bool contains(const char* name) const;
//   Value value(const char* name) const;  // an array or scalar, see Reader
//   json-or-const-json& json_member(const char* name) const;
//   void add_members_except(json& extra, const std::set<std::string>& known) const;
// and Value: is_array, size and iteration (range for) besides Reader's needs.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/network.h"
#include "core/scene.h"
#include "core/scene_fields_io.h"
#include "core/scene_reader.h"

namespace voussoir::scene_reading {

// The members read as the scene's typed fields; any other is kept in `extra`.
const std::set<std::string>& known_scene_fields();

// True when `face` lists a vertex twice.
inline bool repeats_a_vertex(const std::vector<int>& face) {
  if (face.size() <= 16) {  // the usual polygon: compare pairs, allocate nothing
    for (size_t a = 0; a < face.size(); ++a)
      for (size_t b = a + 1; b < face.size(); ++b)
        if (face[a] == face[b]) return true;
    return false;
  }
  std::vector<int> sorted = face;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

// Edges seen so far as (min, max) pairs: an open-addressing set of 64-bit
// keys sized for `capacity` insertions (a std::set of 200k pairs costs more
// than the rest of reading the edges).
class EdgeKeySet {
 public:
  explicit EdgeKeySet(size_t capacity) {
    size_t size = 16;
    while (size < 2 * capacity) size *= 2;
    slots_.assign(size, 0);
  }
  // False when (a, b) was inserted before.
  bool insert(int a, int b) {
    const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32 | static_cast<uint32_t>(std::max(a, b))) + 1;
    size_t slot = static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & (slots_.size() - 1);
    while (slots_[slot] != 0) {
      if (slots_[slot] == key) return false;
      slot = (slot + 1) & (slots_.size() - 1);
    }
    slots_[slot] = key;
    return true;
  }

 private:
  std::vector<uint64_t> slots_;
};

template <class Value>
void read_scene_vertices(const Reader& in, const Value& vertices, Scene& scene) {
  if (!vertices.is_array()) in.fail("vertices", "must be an array", "write it as [ ... ]");
  const int num_vertices = static_cast<int>(vertices.size());
  scene.vertices.resize(num_vertices, 3);
  long long i = 0;
  for (const auto& v : vertices) {
    if (!v.is_array() || v.size() < 2 || v.size() > 3)
      in.fail("vertices[" + std::to_string(i) + "]", "must be [x, y] or [x, y, z]", "write the vertex as [x, y, z]");
    scene.vertices(i, 2) = 0.0;
    long long c = 0;
    for (const auto& x : v) {
      scene.vertices(i, c) = in.number(x, ElementPath{"vertices", i, c});
      ++c;
    }
    ++i;
  }
  // Geometry works with squared lengths and in-circle tests of fourth powers of
  // lengths: outside these scales they overflow or underflow silently.
  constexpr double kLargestCoordinate = 1e60, kSmallestExtent = 1e-60;
  for (int r = 0; r < num_vertices; ++r)
    for (int c = 0; c < 3; ++c)
      if (std::abs(scene.vertices(r, c)) > kLargestCoordinate)
        in.fail("vertices[" + std::to_string(r) + "][" + std::to_string(c) + "]",
                "magnitude above 1e60: squared lengths and power weights would overflow",
                "express the scene in a unit that keeps coordinates within +-1e60 (e.g. metres)");
  if (num_vertices > 1) {
    // The longer side of the plan's box (a norm would underflow at the very scales checked).
    const double extent = (scene.vertices.leftCols(2).colwise().maxCoeff() -
                           scene.vertices.leftCols(2).colwise().minCoeff()).maxCoeff();
    if (extent > 0 && extent < kSmallestExtent)
      in.fail("vertices", "the plan spans only " + std::to_string(extent) + ": squared lengths would underflow",
              "express the scene in a unit in which it spans more than 1e-60 (e.g. metres)");
  }
}

template <class Value>
void read_scene_faces(const Reader& in, const Value& faces, Scene& scene) {
  if (!faces.is_array()) in.fail("faces", "must be an array", "write it as [ ... ]");
  scene.faces.reserve(faces.size());
  long long f = 0;
  for (const auto& polygon : faces) {
    if (!polygon.is_array() || polygon.size() < 3)
      in.fail("faces[" + std::to_string(f) + "]", "must list at least 3 vertex indices",
              "write the polygon as [i, j, k, ...]");
    std::vector<int> face;
    face.reserve(polygon.size());
    long long k = 0;
    for (const auto& index : polygon) face.push_back(in.index(index, ElementPath{"faces", f, k++}, scene.num_vertices(), "vertices"));
    if (repeats_a_vertex(face))
      in.fail("faces[" + std::to_string(f) + "]", "repeats a vertex", "list each corner of the polygon once");
    scene.faces.push_back(std::move(face));
    ++f;
  }
}

template <class Value>
void read_scene_edges(const Reader& in, const Value& edges, Scene& scene) {
  if (!edges.is_array()) in.fail("edges", "must be an array", "write it as [ ... ]");
  scene.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  scene.edges_from_file = true;
  EdgeKeySet seen(edges.size());
  long long e = 0;
  for (const auto& edge : edges) {
    if (!edge.is_array() || edge.size() != 2)
      in.fail("edges[" + std::to_string(e) + "]", "must be a pair [i, j]", "write the edge as [i, j]");
    int ends[2], k = 0;
    for (const auto& index : edge) {
      ends[k] = in.index(index, ElementPath{"edges", e, k}, scene.num_vertices(), "vertices");
      ++k;
    }
    const int a = ends[0], b = ends[1];
    if (a == b) in.fail("edges[" + std::to_string(e) + "]", "joins vertex " + std::to_string(a) + " to itself", "remove the edge");
    if (!seen.insert(a, b))
      in.fail("edges[" + std::to_string(e) + "]",
              "duplicates the edge between vertices " + std::to_string(a) + " and " + std::to_string(b),
              "list each edge once");
    scene.edges(e, 0) = a;
    scene.edges(e, 1) = b;
    ++e;
  }
}

template <class Value>
void read_scene_supports(const Reader& in, const Value& supports, Scene& scene) {
  if (!supports.is_array()) in.fail("supports", "must be an array", "write it as [ ... ]");
  std::vector<int> unique;
  unique.reserve(supports.size());
  long long k = 0;
  for (const auto& index : supports) unique.push_back(in.index(index, ElementPath{"supports", k++}, scene.num_vertices(), "vertices"));
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  scene.supports = std::move(unique);
}

template <class Value>
Eigen::VectorXd read_per_item(const Reader& in, const Value& array, const char* name, Eigen::Index count,
                              const char* what) {
  if (!array.is_array()) in.fail(name, "must be an array", "write it as [ ... ]");
  return in.per_item_values(array, name, count, what);
}

template <class Document>
Scene scene_from_document(const Reader& in, const Document& root) {
  if (!root.is_object()) in.fail("top level", "must be a JSON object", "wrap the scene in { ... }");
  if (!root.contains("vertices"))
    in.fail("vertices", "is missing", "add \"vertices\": [[x, y, z], ...]");

  Scene scene;
  read_scene_vertices(in, root.value("vertices"), scene);
  const int num_vertices = scene.num_vertices();
  if (root.contains("faces")) read_scene_faces(in, root.value("faces"), scene);
  if (root.contains("edges")) read_scene_edges(in, root.value("edges"), scene);
  else scene.edges = edges_from_faces(scene.faces);
  if (root.contains("supports")) read_scene_supports(in, root.value("supports"), scene);
  if (root.contains("loads")) scene.loads = read_per_item(in, root.value("loads"), "loads", num_vertices, "vertices");
  if (root.contains("self_weight_loads")) {
    check_self_weight_loads_have_loads(in, scene.loads);
    scene.self_weight_loads =
        read_per_item(in, root.value("self_weight_loads"), "self_weight_loads", scene.loads.size(), "vertices");
  }
  if (root.contains("thickness")) {
    scene.thickness = read_per_item(in, root.value("thickness"), "thickness", num_vertices, "vertices");
    check_vertex_thickness(in, scene.thickness);
  }
  if (root.contains("weights")) {
    scene.weights = read_per_item(in, root.value("weights"), "weights", num_vertices, "vertices");
    for (Eigen::Index i = 0; i < scene.weights.size(); ++i)
      if (std::abs(scene.weights(i)) > 1e120)
        in.fail("weights[" + std::to_string(i) + "]", "magnitude above 1e120: power distances would overflow",
                "weights are squared lengths: keep them within the square of the scene's size");
  }
  if (root.contains("force_densities")) {
    scene.force_densities = read_per_item(in, root.value("force_densities"), "force_densities", scene.num_edges(), "edges");
    for (Eigen::Index e = 0; e < scene.force_densities.size(); ++e)
      if (scene.force_densities(e) < 0)
        in.fail("force_densities[" + std::to_string(e) + "]",
                "is negative (" + std::to_string(scene.force_densities(e)) + "): the edge would be in tension",
                "give every edge a force density >= 0 (compression)");
  }
  if (root.contains("field")) scene.field = parse_direction_field(in, root.json_member("field"));
  if (root.contains("blocks")) scene.blocks = parse_block_assembly(in, root.json_member("blocks"));
  if (root.contains("quad_mesh")) scene.quad_mesh = parse_plan_quad_mesh(in, root.json_member("quad_mesh"));
  if (root.contains("stand")) scene.stand = parse_stand_analysis(in, root.json_member("stand"));
  if (root.contains("force_diagram"))
    scene.force_diagram = parse_force_diagram(in, root.json_member("force_diagram"), scene.num_edges());
  if (root.contains("boundary")) scene.boundary = parse_domain_loops(in, root.json_member("boundary"), num_vertices);
  if (root.contains("segments")) scene.segments = parse_boundary_segments(in, root.json_member("segments"), num_vertices);
  if (root.contains("initial_triangles"))
    scene.initial_triangles = parse_initial_triangles(in, root.json_member("initial_triangles"), num_vertices);
  if (root.contains("target_heights"))
    scene.target_heights = read_per_item(in, root.value("target_heights"), "target_heights", num_vertices, "vertices");
  if (root.contains("compas")) scene.compas = parse_compas_record(in, root.json_member("compas"));
  if (root.contains("report")) {
    const json& report = root.json_member("report");
    if (!report.is_object()) in.fail("report", "must be an object", "write it as { ... }");
    scene.report = report;
  }
  root.add_members_except(scene.extra, known_scene_fields());
  return scene;
}

}  // namespace voussoir::scene_reading
