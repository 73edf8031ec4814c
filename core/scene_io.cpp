#include "core/scene_io.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <unistd.h>

#include "core/input_error.h"
#include "core/network.h"

namespace voussoir {
namespace {

using nlohmann::json;

std::string line_column_of(const std::string& text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t k = 0; k < byte && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

struct Reader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& element, const std::string& problem,
                         const std::string& fix) const {
    throw InputError(source, element, problem, fix);
  }

  const json& array_field(const json& root, const char* name) const {
    const json& value = root.at(name);
    if (!value.is_array()) fail(name, "must be an array", "write it as [ ... ]");
    return value;
  }

  double number(const json& value, const std::string& element) const {
    if (!value.is_number()) fail(element, "is not a number", "write a finite decimal number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(element, "is not finite (NaN or Inf)", "write a finite number");
    return x;
  }

  int index(const json& value, const std::string& element, int count, const char* what) const {
    if (!value.is_number_integer())
      fail(element, "is not an integer index", "write a 0-based integer index");
    const long long i = value.get<long long>();
    if (i < 0 || i >= count)
      fail(element,
           "index " + std::to_string(i) + " is out of range (there are " + std::to_string(count) +
               " " + what + ")",
           "use an index from 0 to " + std::to_string(count - 1));
    return static_cast<int>(i);
  }

  Eigen::VectorXd per_item(const json& root, const char* name, Eigen::Index count,
                           const char* what) const {
    const json& array = array_field(root, name);
    if (static_cast<Eigen::Index>(array.size()) != count)
      fail(name,
           "has " + std::to_string(array.size()) + " entries but there are " +
               std::to_string(count) + " " + what,
           std::string("give exactly one value per ") + (what[0] == 'e' ? "edge" : "vertex"));
    Eigen::VectorXd values(count);
    for (Eigen::Index k = 0; k < count; ++k)
      values(k) = number(array[k], std::string(name) + "[" + std::to_string(k) + "]");
    return values;
  }
};

const std::set<std::string>& known_fields() {
  static const std::set<std::string> fields = {"vertices", "faces", "edges",   "supports", "loads",
                                               "force_densities", "weights", "report", "field", "blocks",
                                               "quad_mesh", "stand"};
  return fields;
}

Eigen::Vector2d plan_point(const Reader& in, const json& value, const std::string& element) {
  if (!value.is_array() || value.size() != 2) in.fail(element, "must be a point [x, y]", "write it as [x, y]");
  return {in.number(value[0], element + "[0]"), in.number(value[1], element + "[1]")};
}

int integer(const Reader& in, const json& value, const std::string& element, long long lo, long long hi) {
  if (!value.is_number_integer()) in.fail(element, "is not an integer", "write a whole number");
  const long long k = value.get<long long>();
  if (k < lo || k > hi)
    in.fail(element, "is " + std::to_string(k) + ", outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
            "write a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(k);
}

const json& object_member(const Reader& in, const json& object, const std::string& path, const char* name) {
  if (!object.contains(name)) in.fail(path + "." + name, "is missing", "add it (see docs/scene-format.md)");
  return object[name];
}

DirectionFieldSamples parse_direction_field(const Reader& in, const json& value) {
  if (!value.is_object())
    in.fail("field", "must be an object {\"symmetry\", \"points\", \"angles\", \"singularities\"}",
            "write it as docs/scene-format.md shows, or remove it");
  DirectionFieldSamples field;
  field.symmetry = integer(in, object_member(in, value, "field", "symmetry"), "field.symmetry", 1, 6);
  const json& points = object_member(in, value, "field", "points");
  const json& angles = object_member(in, value, "field", "angles");
  if (!points.is_array() || !angles.is_array() || points.size() != angles.size())
    in.fail("field", "points and angles must be arrays of the same length", "give one angle per point");
  field.points.resize(static_cast<Eigen::Index>(points.size()), 2);
  field.angles.resize(static_cast<Eigen::Index>(angles.size()));
  for (size_t k = 0; k < points.size(); ++k) {
    field.points.row(static_cast<Eigen::Index>(k)) =
        plan_point(in, points[k], "field.points[" + std::to_string(k) + "]").transpose();
    field.angles(static_cast<Eigen::Index>(k)) = in.number(angles[k], "field.angles[" + std::to_string(k) + "]");
  }
  if (value.contains("singularities")) {
    const json& singularities = value["singularities"];
    if (!singularities.is_array()) in.fail("field.singularities", "must be an array", "write it as [ ... ]");
    for (size_t k = 0; k < singularities.size(); ++k) {
      const std::string element = "field.singularities[" + std::to_string(k) + "]";
      if (!singularities[k].is_object()) in.fail(element, "must be {\"point\": [x, y], \"index\": n}", "write it so");
      DirectionFieldSamples::Singularity singularity;
      singularity.point = plan_point(in, object_member(in, singularities[k], element, "point"), element + ".point");
      singularity.index_numerator =
          integer(in, object_member(in, singularities[k], element, "index"), element + ".index", -64, 64);
      field.singularities.push_back(singularity);
    }
  }
  return field;
}

std::vector<int> index_list(const Reader& in, const json& value, const std::string& element, int count,
                            const char* what, size_t min_size) {
  if (!value.is_array() || value.size() < min_size)
    in.fail(element, "must be an array of at least " + std::to_string(min_size) + " indices", "write it as [i, j, ...]");
  std::vector<int> indices;
  for (size_t k = 0; k < value.size(); ++k)
    indices.push_back(in.index(value[k], element + "[" + std::to_string(k) + "]", count, what));
  return indices;
}

BlockAssembly parse_block_assembly(const Reader& in, const json& value) {
  if (!value.is_object())
    in.fail("blocks", "must be an object {\"points\", \"blocks\", \"interfaces\", ...}",
            "write it with `voussoir blocks`, or remove it");
  BlockAssembly assembly;
  const json& points = object_member(in, value, "blocks", "points");
  if (!points.is_array()) in.fail("blocks.points", "must be an array", "write it as [[x, y, z], ...]");
  const int num_points = static_cast<int>(points.size());
  assembly.points.resize(num_points, 3);
  for (int p = 0; p < num_points; ++p) {
    const std::string element = "blocks.points[" + std::to_string(p) + "]";
    if (!points[p].is_array() || points[p].size() != 3) in.fail(element, "must be [x, y, z]", "write it so");
    for (int c = 0; c < 3; ++c) assembly.points(p, c) = in.number(points[p][c], element + "[" + std::to_string(c) + "]");
  }
  const json& blocks = object_member(in, value, "blocks", "blocks");
  if (!blocks.is_array()) in.fail("blocks.blocks", "must be an array", "write it as [{...}, ...]");
  for (size_t b = 0; b < blocks.size(); ++b) {
    const std::string element = "blocks.blocks[" + std::to_string(b) + "]";
    if (!blocks[b].is_object()) in.fail(element, "must be an object", "write it as {\"faces\": ..., ...}");
    BlockAssembly::Block block;
    const json& faces = object_member(in, blocks[b], element, "faces");
    if (!faces.is_array() || faces.size() < 4) in.fail(element + ".faces", "must list at least 4 faces", "write the closed block");
    for (size_t f = 0; f < faces.size(); ++f)
      block.faces.push_back(
          index_list(in, faces[f], element + ".faces[" + std::to_string(f) + "]", num_points, "points", 3));
    if (blocks[b].contains("cells"))
      block.cells = index_list(in, blocks[b]["cells"], element + ".cells", std::numeric_limits<int>::max(), "cells", 0);
    if (blocks[b].contains("support")) {
      if (!blocks[b]["support"].is_boolean()) in.fail(element + ".support", "must be true or false", "write true or false");
      block.support = blocks[b]["support"].get<bool>();
    }
    if (blocks[b].contains("volume")) block.volume = in.number(blocks[b]["volume"], element + ".volume");
    if (blocks[b].contains("mass")) block.mass = in.number(blocks[b]["mass"], element + ".mass");
    if (blocks[b].contains("centroid")) {
      const json& c = blocks[b]["centroid"];
      if (!c.is_array() || c.size() != 3) in.fail(element + ".centroid", "must be [x, y, z]", "write it so");
      for (int k = 0; k < 3; ++k) block.centroid(k) = in.number(c[k], element + ".centroid[" + std::to_string(k) + "]");
    }
    assembly.blocks.push_back(std::move(block));
  }
  const int num_blocks = static_cast<int>(assembly.blocks.size());
  if (value.contains("interfaces")) {
    const json& interfaces = value["interfaces"];
    if (!interfaces.is_array()) in.fail("blocks.interfaces", "must be an array", "write it as [{...}, ...]");
    for (size_t k = 0; k < interfaces.size(); ++k) {
      const std::string element = "blocks.interfaces[" + std::to_string(k) + "]";
      if (!interfaces[k].is_object()) in.fail(element, "must be {\"a\", \"b\", \"polygon\"}", "write it so");
      BlockAssembly::Interface interface;
      interface.a = in.index(object_member(in, interfaces[k], element, "a"), element + ".a", num_blocks, "blocks");
      interface.b = in.index(object_member(in, interfaces[k], element, "b"), element + ".b", num_blocks, "blocks");
      if (interface.a >= interface.b) in.fail(element, "needs a < b", "list the lower block index as a");
      interface.polygon = index_list(in, object_member(in, interfaces[k], element, "polygon"), element + ".polygon",
                                     num_points, "points", 3);
      assembly.interfaces.push_back(std::move(interface));
    }
  }
  if (value.contains("thickness")) assembly.thickness = in.number(value["thickness"], "blocks.thickness");
  if (value.contains("density")) assembly.density = in.number(value["density"], "blocks.density");
  if (value.contains("pattern")) {
    if (!value["pattern"].is_string()) in.fail("blocks.pattern", "must be a string", "write \"staggered\" or \"quads\"");
    assembly.pattern = value["pattern"].get<std::string>();
  }
  return assembly;
}

PlanQuadMesh parse_plan_quad_mesh(const Reader& in, const json& value) {
  if (!value.is_object())
    in.fail("quad_mesh", "must be an object {\"vertices\", \"faces\", \"supports\"}",
            "write it as docs/scene-format.md shows, or remove it");
  PlanQuadMesh mesh;
  const json& vertices = object_member(in, value, "quad_mesh", "vertices");
  if (!vertices.is_array() || vertices.empty())
    in.fail("quad_mesh.vertices", "must be a non-empty array", "write it as [[x, y], ...]");
  mesh.points.resize(static_cast<Eigen::Index>(vertices.size()), 2);
  for (size_t k = 0; k < vertices.size(); ++k)
    mesh.points.row(static_cast<Eigen::Index>(k)) =
        plan_point(in, vertices[k], "quad_mesh.vertices[" + std::to_string(k) + "]").transpose();
  const int count = static_cast<int>(vertices.size());
  const json& faces = object_member(in, value, "quad_mesh", "faces");
  if (!faces.is_array() || faces.empty())
    in.fail("quad_mesh.faces", "must be a non-empty array", "write it as [[i, j, k, l], ...]");
  for (size_t f = 0; f < faces.size(); ++f)
    mesh.faces.push_back(
        index_list(in, faces[f], "quad_mesh.faces[" + std::to_string(f) + "]", count, "quad_mesh.vertices", 3));
  if (value.contains("supports")) {
    const std::vector<int> supports = index_list(in, value["supports"], "quad_mesh.supports", count,
                                                 "quad_mesh.vertices", 0);
    const std::set<int> unique(supports.begin(), supports.end());
    mesh.supports.assign(unique.begin(), unique.end());
  }
  return mesh;
}

json plan_quad_mesh_to_json(const PlanQuadMesh& mesh) {
  json vertices = json::array();
  for (Eigen::Index k = 0; k < mesh.points.rows(); ++k) vertices.push_back({mesh.points(k, 0), mesh.points(k, 1)});
  return {{"vertices", std::move(vertices)}, {"faces", mesh.faces}, {"supports", mesh.supports}};
}

Eigen::Vector3d point3(const Reader& in, const json& value, const std::string& element) {
  if (!value.is_array() || value.size() != 3) in.fail(element, "must be [x, y, z]", "write it so");
  return {in.number(value[0], element + "[0]"), in.number(value[1], element + "[1]"),
          in.number(value[2], element + "[2]")};
}

StandAnalysis parse_stand_analysis(const Reader& in, const json& value) {
  if (!value.is_object()) in.fail("stand", "must be an object", "write it with `voussoir stand`, or remove it");
  StandAnalysis stand;
  const json& stands = object_member(in, value, "stand", "stands");
  if (!stands.is_boolean()) in.fail("stand.stands", "must be true or false", "write true or false");
  stand.stands = stands.get<bool>();
  stand.friction = in.number(object_member(in, value, "stand", "friction"), "stand.friction");
  if (value.contains("interfaces")) {
    const json& interfaces = value["interfaces"];
    if (!interfaces.is_array()) in.fail("stand.interfaces", "must be an array", "write it as [{...}, ...]");
    for (size_t k = 0; k < interfaces.size(); ++k) {
      const std::string element = "stand.interfaces[" + std::to_string(k) + "]";
      if (!interfaces[k].is_object()) in.fail(element, "must be an object", "write it so");
      StandAnalysis::InterfaceForce force;
      force.a = integer(in, object_member(in, interfaces[k], element, "a"), element + ".a", 0, std::numeric_limits<int>::max());
      force.b = integer(in, object_member(in, interfaces[k], element, "b"), element + ".b", 0, std::numeric_limits<int>::max());
      force.resultant = point3(in, object_member(in, interfaces[k], element, "resultant"), element + ".resultant");
      force.point = point3(in, object_member(in, interfaces[k], element, "point"), element + ".point");
      const json& corners = object_member(in, interfaces[k], element, "corner_forces");
      if (!corners.is_array()) in.fail(element + ".corner_forces", "must be an array", "write [[fn, ft1, ft2], ...]");
      force.corner_forces.resize(static_cast<Eigen::Index>(corners.size()), 3);
      for (size_t c = 0; c < corners.size(); ++c)
        force.corner_forces.row(static_cast<Eigen::Index>(c)) =
            point3(in, corners[c], element + ".corner_forces[" + std::to_string(c) + "]").transpose();
      stand.interfaces.push_back(std::move(force));
    }
  }
  if (value.contains("failing_blocks"))
    stand.failing_blocks = index_list(in, value["failing_blocks"], "stand.failing_blocks",
                                      std::numeric_limits<int>::max(), "blocks", 0);
  if (value.contains("smallest_friction"))
    stand.smallest_friction = in.number(value["smallest_friction"], "stand.smallest_friction");
  if (value.contains("load")) {
    const json& load = value["load"];
    if (!load.is_object()) in.fail("stand.load", "must be an object", "write it with `voussoir stand --load-block`");
    stand.load_block = integer(in, object_member(in, load, "stand.load", "block"), "stand.load.block", 0,
                               std::numeric_limits<int>::max());
    stand.load = point3(in, object_member(in, load, "stand.load", "force"), "stand.load.force");
    stand.load_factor = in.number(object_member(in, load, "stand.load", "factor"), "stand.load.factor");
    const json& status = object_member(in, load, "stand.load", "status");
    if (!status.is_string()) in.fail("stand.load.status", "must be a string", "write \"bounded\", \"unbounded\" or \"does not stand\"");
    stand.load_status = status.get<std::string>();
  }
  return stand;
}

json direction_field_to_json(const DirectionFieldSamples& field) {
  json points = json::array(), singularities = json::array();
  for (Eigen::Index k = 0; k < field.points.rows(); ++k) points.push_back({field.points(k, 0), field.points(k, 1)});
  for (const auto& s : field.singularities)
    singularities.push_back({{"point", {s.point.x(), s.point.y()}}, {"index", s.index_numerator}});
  return {{"symmetry", field.symmetry},
          {"points", std::move(points)},
          {"angles", std::vector<double>(field.angles.data(), field.angles.data() + field.angles.size())},
          {"singularities", std::move(singularities)}};
}

json block_assembly_to_json(const BlockAssembly& assembly) {
  json points = json::array(), blocks = json::array(), interfaces = json::array();
  for (Eigen::Index p = 0; p < assembly.points.rows(); ++p)
    points.push_back({assembly.points(p, 0), assembly.points(p, 1), assembly.points(p, 2)});
  for (const auto& block : assembly.blocks)
    blocks.push_back({{"faces", block.faces},
                      {"cells", block.cells},
                      {"support", block.support},
                      {"volume", block.volume},
                      {"mass", block.mass},
                      {"centroid", {block.centroid.x(), block.centroid.y(), block.centroid.z()}}});
  for (const auto& interface : assembly.interfaces)
    interfaces.push_back({{"a", interface.a}, {"b", interface.b}, {"polygon", interface.polygon}});
  return {{"points", std::move(points)},     {"blocks", std::move(blocks)},
          {"interfaces", std::move(interfaces)}, {"thickness", assembly.thickness},
          {"density", assembly.density},       {"pattern", assembly.pattern}};
}

json stand_analysis_to_json(const StandAnalysis& stand) {
  auto vec = [](const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
  json interfaces = json::array();
  for (const auto& force : stand.interfaces) {
    json corners = json::array();
    for (Eigen::Index c = 0; c < force.corner_forces.rows(); ++c)
      corners.push_back({force.corner_forces(c, 0), force.corner_forces(c, 1), force.corner_forces(c, 2)});
    interfaces.push_back({{"a", force.a}, {"b", force.b}, {"resultant", vec(force.resultant)},
                          {"point", vec(force.point)}, {"corner_forces", std::move(corners)}});
  }
  json out = {{"stands", stand.stands},
              {"friction", stand.friction},
              {"interfaces", std::move(interfaces)},
              {"failing_blocks", stand.failing_blocks},
              {"smallest_friction", stand.smallest_friction}};
  if (stand.load_block >= 0)
    out["load"] = {{"block", stand.load_block}, {"force", vec(stand.load)}, {"factor", stand.load_factor},
                   {"status", stand.load_status}};
  return out;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& error) {
    std::string what = error.what();
    const size_t colon = what.rfind(": ");
    throw InputError(source, line_column_of(text, error.byte > 0 ? error.byte - 1 : 0),
                     "malformed JSON (" + (colon == std::string::npos ? what : what.substr(colon + 2)) + ")",
                     "correct the JSON syntax there");
  } catch (const json::out_of_range& error) {
    // nlohmann reports a number too large for a double (e.g. 1e999, which
    // would be Inf) with the offending token in quotes: locate it.
    const std::string what = error.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    const std::string token = open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const size_t at = token.empty() ? std::string::npos : text.find(token);
    throw InputError(source, at == std::string::npos ? "a number" : line_column_of(text, at),
                     "number " + token + " is not finite (it overflows to Inf)", "write a finite number");
  }
  const Reader in{source};
  if (!root.is_object()) in.fail("top level", "must be a JSON object", "wrap the scene in { ... }");
  if (!root.contains("vertices"))
    in.fail("vertices", "is missing", "add \"vertices\": [[x, y, z], ...]");

  Scene scene;
  const json& vertices = in.array_field(root, "vertices");
  const int num_vertices = static_cast<int>(vertices.size());
  scene.vertices.resize(num_vertices, 3);
  for (int i = 0; i < num_vertices; ++i) {
    const std::string element = "vertices[" + std::to_string(i) + "]";
    const json& v = vertices[i];
    if (!v.is_array() || v.size() < 2 || v.size() > 3)
      in.fail(element, "must be [x, y] or [x, y, z]", "write the vertex as [x, y, z]");
    for (int c = 0; c < 3; ++c)
      scene.vertices(i, c) =
          c < static_cast<int>(v.size()) ? in.number(v[c], element + "[" + std::to_string(c) + "]") : 0.0;
  }
  // Geometry works with squared lengths and in-circle tests of fourth powers of
  // lengths: outside these scales they overflow or underflow silently.
  constexpr double kLargestCoordinate = 1e60, kSmallestExtent = 1e-60;
  for (int i = 0; i < num_vertices; ++i)
    for (int c = 0; c < 3; ++c)
      if (std::abs(scene.vertices(i, c)) > kLargestCoordinate)
        in.fail("vertices[" + std::to_string(i) + "][" + std::to_string(c) + "]",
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

  if (root.contains("faces")) {
    const json& faces = in.array_field(root, "faces");
    for (size_t f = 0; f < faces.size(); ++f) {
      const std::string element = "faces[" + std::to_string(f) + "]";
      if (!faces[f].is_array() || faces[f].size() < 3)
        in.fail(element, "must list at least 3 vertex indices", "write the polygon as [i, j, k, ...]");
      std::vector<int> face;
      for (size_t k = 0; k < faces[f].size(); ++k)
        face.push_back(in.index(faces[f][k], element + "[" + std::to_string(k) + "]", num_vertices, "vertices"));
      if (std::set<int>(face.begin(), face.end()).size() != face.size())
        in.fail(element, "repeats a vertex", "list each corner of the polygon once");
      scene.faces.push_back(std::move(face));
    }
  }

  if (root.contains("edges")) {
    const json& edges = in.array_field(root, "edges");
    scene.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
    scene.edges_from_file = true;
    std::set<std::pair<int, int>> seen;
    for (size_t e = 0; e < edges.size(); ++e) {
      const std::string element = "edges[" + std::to_string(e) + "]";
      if (!edges[e].is_array() || edges[e].size() != 2)
        in.fail(element, "must be a pair [i, j]", "write the edge as [i, j]");
      const int a = in.index(edges[e][0], element + "[0]", num_vertices, "vertices");
      const int b = in.index(edges[e][1], element + "[1]", num_vertices, "vertices");
      if (a == b) in.fail(element, "joins vertex " + std::to_string(a) + " to itself", "remove the edge");
      if (!seen.insert({std::min(a, b), std::max(a, b)}).second)
        in.fail(element,
                "duplicates the edge between vertices " + std::to_string(a) + " and " + std::to_string(b),
                "list each edge once");
      scene.edges(static_cast<Eigen::Index>(e), 0) = a;
      scene.edges(static_cast<Eigen::Index>(e), 1) = b;
    }
  } else {
    scene.edges = edges_from_faces(scene.faces);
  }

  if (root.contains("supports")) {
    const json& supports = in.array_field(root, "supports");
    std::set<int> unique;
    for (size_t k = 0; k < supports.size(); ++k)
      unique.insert(in.index(supports[k], "supports[" + std::to_string(k) + "]", num_vertices, "vertices"));
    scene.supports.assign(unique.begin(), unique.end());
  }
  if (root.contains("loads")) scene.loads = in.per_item(root, "loads", num_vertices, "vertices");
  if (root.contains("weights")) {
    scene.weights = in.per_item(root, "weights", num_vertices, "vertices");
    for (Eigen::Index i = 0; i < scene.weights.size(); ++i)
      if (std::abs(scene.weights(i)) > 1e120)
        in.fail("weights[" + std::to_string(i) + "]", "magnitude above 1e120: power distances would overflow",
                "weights are squared lengths: keep them within the square of the scene's size");
  }
  if (root.contains("force_densities")) {
    scene.force_densities = in.per_item(root, "force_densities", scene.num_edges(), "edges");
    for (Eigen::Index e = 0; e < scene.force_densities.size(); ++e)
      if (scene.force_densities(e) < 0)
        in.fail("force_densities[" + std::to_string(e) + "]",
                "is negative (" + std::to_string(scene.force_densities(e)) +
                    "): the edge would be in tension",
                "give every edge a force density >= 0 (compression)");
  }
  if (root.contains("field")) scene.field = parse_direction_field(in, root["field"]);
  if (root.contains("blocks")) scene.blocks = parse_block_assembly(in, root["blocks"]);
  if (root.contains("quad_mesh")) scene.quad_mesh = parse_plan_quad_mesh(in, root["quad_mesh"]);
  if (root.contains("stand")) scene.stand = parse_stand_analysis(in, root["stand"]);
  if (root.contains("report")) {
    if (!root["report"].is_object()) in.fail("report", "must be an object", "write it as { ... }");
    scene.report = root["report"];
  }
  for (auto it = root.begin(); it != root.end(); ++it)
    if (!known_fields().count(it.key())) scene.extra[it.key()] = it.value();
  return scene;
}

Scene read_scene(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "", "cannot be opened for reading", "check the path and its permissions");
  std::stringstream buffer;
  buffer << file.rdbuf();
  return parse_scene(buffer.str(), path);
}

std::string scene_to_json_text(const Scene& scene) {
  json root = scene.extra;
  json vertices = json::array();
  for (int i = 0; i < scene.num_vertices(); ++i)
    vertices.push_back({scene.vertices(i, 0), scene.vertices(i, 1), scene.vertices(i, 2)});
  root["vertices"] = std::move(vertices);
  if (!scene.faces.empty()) root["faces"] = scene.faces;
  if (scene.edges_from_file) {
    json edges = json::array();
    for (int e = 0; e < scene.num_edges(); ++e) edges.push_back({scene.edges(e, 0), scene.edges(e, 1)});
    root["edges"] = std::move(edges);
  }
  root["supports"] = scene.supports;
  auto vector_field = [&](const char* name, const Eigen::VectorXd& values) {
    if (values.size() > 0) root[name] = std::vector<double>(values.data(), values.data() + values.size());
  };
  vector_field("loads", scene.loads);
  vector_field("force_densities", scene.force_densities);
  vector_field("weights", scene.weights);
  if (scene.field) root["field"] = direction_field_to_json(*scene.field);
  if (scene.blocks) root["blocks"] = block_assembly_to_json(*scene.blocks);
  if (scene.quad_mesh) root["quad_mesh"] = plan_quad_mesh_to_json(*scene.quad_mesh);
  if (scene.stand) root["stand"] = stand_analysis_to_json(*scene.stand);
  if (!scene.report.empty()) root["report"] = scene.report;
  return root.dump(1) + "\n";
}

namespace {
// The JSON path of the first non-finite number in `value`, or "" if none.
std::string first_non_finite(const json& value, const std::string& path) {
  if (value.is_number_float()) return std::isfinite(value.get<double>()) ? "" : path;
  if (value.is_array()) {
    for (size_t k = 0; k < value.size(); ++k) {
      const std::string found = first_non_finite(value[k], path + "[" + std::to_string(k) + "]");
      if (!found.empty()) return found;
    }
  } else if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string found = first_non_finite(it.value(), path.empty() ? it.key() : path + "." + it.key());
      if (!found.empty()) return found;
    }
  }
  return "";
}
}  // namespace

void check_scene_finite(const Scene& scene, const std::string& source) {
  // A non-finite number here was computed, not read (reading rejects them):
  // a numerical failure that must be reported, never written as null.
  auto fail = [&](const std::string& element) {
    throw NumericalFailure(source + ": " + element +
                           " would be written as NaN or Inf; nothing was written (an unreported numerical "
                           "failure: please report it with the input)");
  };
  auto check = [&](const char* name, const double* data, Eigen::Index count) {
    for (Eigen::Index k = 0; k < count; ++k)
      if (!std::isfinite(data[k])) fail(std::string(name) + " (entry " + std::to_string(k) + ")");
  };
  check("vertices", scene.vertices.data(), scene.vertices.size());
  check("loads", scene.loads.data(), scene.loads.size());
  check("force_densities", scene.force_densities.data(), scene.force_densities.size());
  check("weights", scene.weights.data(), scene.weights.size());
  if (scene.field) {
    check("field.points", scene.field->points.data(), scene.field->points.size());
    check("field.angles", scene.field->angles.data(), scene.field->angles.size());
  }
  if (scene.quad_mesh) check("quad_mesh.vertices", scene.quad_mesh->points.data(), scene.quad_mesh->points.size());
  if (scene.blocks) {
    check("blocks.points", scene.blocks->points.data(), scene.blocks->points.size());
    for (const auto& block : scene.blocks->blocks) {
      const double figures[] = {block.volume, block.mass, block.centroid.x(), block.centroid.y(), block.centroid.z()};
      check("blocks.blocks (volume, mass or centroid)", figures, 5);
    }
  }
  if (scene.stand) {
    const double figures[] = {scene.stand->friction, scene.stand->smallest_friction, scene.stand->load_factor,
                              scene.stand->load.x(), scene.stand->load.y(), scene.stand->load.z()};
    check("stand (friction, smallest_friction or load)", figures, 6);
    for (const auto& force : scene.stand->interfaces) {
      check("stand.interfaces (resultant)", force.resultant.data(), 3);
      check("stand.interfaces (point)", force.point.data(), 3);
      check("stand.interfaces (corner_forces)", force.corner_forces.data(), force.corner_forces.size());
    }
  }
  for (const json* part : {&scene.extra, &scene.report}) {
    const std::string found = first_non_finite(*part, part == &scene.report ? "report" : "");
    if (!found.empty()) fail(found);
  }
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) throw InputError(path, "", "cannot be written", "check that the folder exists and is writable");
    file << text;
    file.flush();
    if (!file) {
      std::remove(temporary.c_str());
      throw InputError(path, "", "could not be written completely", "check free disk space");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw InputError(path, "", "could not be moved into place", "check the folder's permissions");
  }
}

void write_scene(const Scene& scene, const std::string& path) {
  check_scene_finite(scene, path);
  write_file_atomically(path, scene_to_json_text(scene));
}

}  // namespace voussoir
