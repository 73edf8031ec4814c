// Reading and writing the network fields of a scene that refer to its
// vertices and edges: `force_diagram`, `boundary`, `segments`,
// `initial_triangles` (core/scene_fields.h, docs/scene-format.md).
#include <string>

#include "core/scene_fields_io.h"

namespace voussoir::scene_reading {
namespace {

const char* kPowerDocs = "see docs/power-diagrams.md";

// A vertex loop of `boundary`; a repeated closing vertex is dropped.
std::vector<int> domain_loop(const Reader& in, const json& value, const std::string& element, int num_vertices) {
  if (!value.is_array() || value.size() < 3)
    in.fail(element, "a boundary loop must be an array of at least 3 vertex indices", "list the loop's vertices in order");
  std::vector<int> loop;
  for (size_t k = 0; k < value.size(); ++k)
    loop.push_back(in.index(value[k], element + "[" + std::to_string(k) + "]", num_vertices, "vertices"));
  if (loop.size() > 3 && loop.front() == loop.back()) loop.pop_back();
  return loop;
}

bool flag(const Reader& in, const json& object, const char* name, const std::string& element) {
  if (!object.contains(name)) return false;
  if (!object[name].is_boolean()) in.fail(element + "." + name, "must be true or false", "write true or false");
  return object[name].get<bool>();
}

BoundarySegment boundary_segment(const Reader& in, const json& value, const std::string& element, int num_vertices) {
  if (!value.is_object() || !value.contains("vertices"))
    in.fail(element, "a segment needs \"vertices\"", kPowerDocs);
  BoundarySegment segment;
  segment.vertices = index_list(in, value["vertices"], element + ".vertices", num_vertices, "vertices", 2);
  const int given = static_cast<int>(value.contains("a")) + value.contains("b") + value.contains("h");
  if (given != 0 && given != 3)
    in.fail(element, "gives only some of \"a\", \"b\", \"h\"",
            "give the whole tuple (the plane z = a x + b y + h), or none to leave the weights as they are");
  segment.has_plane = given == 3;
  if (segment.has_plane) {
    segment.a = in.number(value["a"], element + ".a");
    segment.b = in.number(value["b"], element + ".b");
    segment.h = in.number(value["h"], element + ".h");
  }
  segment.closed = flag(in, value, "closed", element);
  segment.fitted = flag(in, value, "fitted", element);
  if (value.contains("plane_misfit")) segment.plane_misfit = in.number(value["plane_misfit"], element + ".plane_misfit");
  return segment;
}

}  // namespace

ForceDiagram parse_force_diagram(const Reader& in, const json& value, int num_edges) {
  if (!value.is_object() || !value.contains("vertices") || !value.contains("edges") || !value["vertices"].is_array() ||
      !value["edges"].is_array())
    in.fail("force_diagram", "needs arrays \"vertices\" [[x,y],...] and \"edges\" [[a,b],...]",
            "write it as docs/scene-format.md shows, or remove it");
  const json& vertices = value["vertices"];
  const json& edges = value["edges"];
  ForceDiagram diagram;
  diagram.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 2);
  for (size_t k = 0; k < vertices.size(); ++k)
    diagram.vertices.row(static_cast<Eigen::Index>(k)) =
        plan_point(in, vertices[k], "force_diagram.vertices[" + std::to_string(k) + "]").transpose();
  if (static_cast<int>(edges.size()) != num_edges)
    in.fail("force_diagram.edges",
            "has " + std::to_string(edges.size()) + " rows for " + std::to_string(num_edges) + " scene edges",
            "give one dual edge per scene edge ([-1, -1] where it has none), or remove \"force_diagram\"");
  const int count = static_cast<int>(vertices.size());
  diagram.edges.resize(num_edges, 2);
  for (int e = 0; e < num_edges; ++e) {
    const std::string element = "force_diagram.edges[" + std::to_string(e) + "]";
    const json& row = edges[static_cast<size_t>(e)];
    if (!row.is_array() || row.size() != 2) in.fail(element, "not a pair of vertex indices [a, b]", "write it as [a, b]");
    const bool none = row[0].is_number_integer() && row[1].is_number_integer() && row[0].get<long long>() == -1 &&
                      row[1].get<long long>() == -1;
    if (none) {
      diagram.edges.row(e) << -1, -1;
      continue;
    }
    // Both checked before the row is filled: Eigen's comma initializer asserts
    // when a throw leaves it short of coefficients.
    const int a = in.index(row[0], element + "[0]", count, "force_diagram.vertices");
    const int b = in.index(row[1], element + "[1]", count, "force_diagram.vertices");
    diagram.edges.row(e) << a, b;
  }
  return diagram;
}

DomainLoops parse_domain_loops(const Reader& in, const json& value, int num_vertices) {
  if (!value.is_object())
    in.fail("boundary", "must be an object {\"outer\": [...], \"holes\": [[...], ...]}", kPowerDocs);
  DomainLoops loops;
  // An empty outer loop is the convex hull, as when it is left out.
  if (value.contains("outer") && !(value["outer"].is_array() && value["outer"].empty()))
    loops.outer = domain_loop(in, value["outer"], "boundary.outer", num_vertices);
  if (value.contains("holes")) {
    const json& holes = value["holes"];
    if (!holes.is_array()) in.fail("boundary.holes", "must be an array of vertex loops", kPowerDocs);
    for (size_t h = 0; h < holes.size(); ++h)
      loops.holes.push_back(domain_loop(in, holes[h], "boundary.holes[" + std::to_string(h) + "]", num_vertices));
  }
  return loops;
}

std::vector<BoundarySegment> parse_boundary_segments(const Reader& in, const json& value, int num_vertices) {
  if (!value.is_array())
    in.fail("segments", "must be an array of {\"vertices\": [...], \"a\", \"b\", \"h\"}", kPowerDocs);
  std::vector<BoundarySegment> segments;
  for (size_t k = 0; k < value.size(); ++k)
    segments.push_back(boundary_segment(in, value[k], "segments[" + std::to_string(k) + "]", num_vertices));
  return segments;
}

Eigen::MatrixX3i parse_initial_triangles(const Reader& in, const json& value, int num_vertices) {
  if (!value.is_array()) in.fail("initial_triangles", "must be an array of [i, j, k]", "write it as [[i, j, k], ...]");
  Eigen::MatrixX3i triangles(static_cast<Eigen::Index>(value.size()), 3);
  for (size_t f = 0; f < value.size(); ++f) {
    const std::string element = "initial_triangles[" + std::to_string(f) + "]";
    if (!value[f].is_array() || value[f].size() != 3)
      in.fail(element, "must be three vertex indices", "list each triangle as [i, j, k], counter-clockwise");
    for (int c = 0; c < 3; ++c)
      triangles(static_cast<Eigen::Index>(f), c) =
          in.index(value[f][static_cast<size_t>(c)], element + "[" + std::to_string(c) + "]", num_vertices, "vertices");
  }
  return triangles;
}

json force_diagram_to_json(const ForceDiagram& diagram) {
  json vertices = json::array(), edges = json::array();
  for (Eigen::Index k = 0; k < diagram.vertices.rows(); ++k) vertices.push_back({diagram.vertices(k, 0), diagram.vertices(k, 1)});
  for (Eigen::Index e = 0; e < diagram.edges.rows(); ++e) edges.push_back({diagram.edges(e, 0), diagram.edges(e, 1)});
  return {{"vertices", std::move(vertices)}, {"edges", std::move(edges)}};
}

json domain_loops_to_json(const DomainLoops& loops) {
  return {{"outer", loops.outer}, {"holes", loops.holes}};
}

// Fitted tuples carry their fit; imposed ones what the user gives.
json boundary_segments_to_json(const std::vector<BoundarySegment>& segments) {
  json out = json::array();
  for (const BoundarySegment& segment : segments) {
    json entry = {{"vertices", segment.vertices}};
    if (segment.has_plane) {
      entry["a"] = segment.a;
      entry["b"] = segment.b;
      entry["h"] = segment.h;
    }
    if (segment.fitted) {
      entry["closed"] = segment.closed;
      entry["plane_misfit"] = segment.plane_misfit;
      entry["fitted"] = true;
    } else if (segment.closed) {
      entry["closed"] = true;
    }
    out.push_back(std::move(entry));
  }
  return out;
}

json initial_triangles_to_json(const Eigen::MatrixX3i& triangles) {
  json out = json::array();
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) out.push_back({triangles(f, 0), triangles(f, 1), triangles(f, 2)});
  return out;
}

}  // namespace voussoir::scene_reading
