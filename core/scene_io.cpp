#include "core/scene_io.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <unistd.h>

#include "core/input_error.h"
#include "core/network.h"
#include "core/scene_fields_io.h"
#include "core/scene_reader.h"

namespace voussoir {
namespace {

using nlohmann::json;
using namespace scene_reading;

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

const std::set<std::string>& known_fields() {
  static const std::set<std::string> fields = {"vertices", "faces", "edges",   "supports", "loads",
                                               "force_densities", "weights", "report", "field", "blocks",
                                               "quad_mesh", "stand", "force_diagram", "boundary", "segments",
                                               "initial_triangles", "target_heights", "compas",
                                               "thickness", "self_weight_loads"};
  return fields;
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& error) {
    std::string what = error.what();
    const size_t colon = what.rfind(": ");
    const size_t at = error.byte > 0 ? error.byte - 1 : 0;
    // Python's json module writes NaN and Infinity, which JSON does not allow.
    for (const char* token : {"NaN", "Infinity", "-Infinity"})
      if (text.compare(at, std::strlen(token), token) == 0 || (at > 0 && text.compare(at - 1, std::strlen(token), token) == 0))
        throw InputError(source, line_column_of(text, at), std::string("the number is ") + token + ", which JSON does not allow",
                         "write a finite number there (Python's json.dump writes NaN for a failed computation)");
    throw InputError(source, line_column_of(text, at),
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
}

Scene parse_scene(const std::string& text, const std::string& source) {
  return scene_from_json(parse_json_text(text, source), source);
}

Scene scene_from_json(const json& root, const std::string& source) {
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
  if (root.contains("self_weight_loads")) scene.self_weight_loads = parse_self_weight_loads(in, root, scene.loads);
  if (root.contains("thickness")) scene.thickness = parse_vertex_thickness(in, root, num_vertices);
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
  if (root.contains("force_diagram")) scene.force_diagram = parse_force_diagram(in, root["force_diagram"], scene.num_edges());
  if (root.contains("boundary")) scene.boundary = parse_domain_loops(in, root["boundary"], num_vertices);
  if (root.contains("segments")) scene.segments = parse_boundary_segments(in, root["segments"], num_vertices);
  if (root.contains("initial_triangles"))
    scene.initial_triangles = parse_initial_triangles(in, root["initial_triangles"], num_vertices);
  if (root.contains("target_heights")) scene.target_heights = in.per_item(root, "target_heights", num_vertices, "vertices");
  if (root.contains("compas")) scene.compas = parse_compas_record(in, root["compas"]);
  if (root.contains("report")) {
    if (!root["report"].is_object()) in.fail("report", "must be an object", "write it as { ... }");
    scene.report = root["report"];
  }
  for (auto it = root.begin(); it != root.end(); ++it)
    if (!known_fields().count(it.key())) scene.extra[it.key()] = it.value();
  return scene;
}

std::string read_input_file(const std::string& path) {
  // Regular files and pipes only, at most kMaxSceneBytes: a device such as
  // /dev/zero would be read until memory runs out.
  constexpr std::uintmax_t kMaxSceneBytes = std::uintmax_t(4) << 30;
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!error && status.type() != std::filesystem::file_type::regular && status.type() != std::filesystem::file_type::fifo)
    throw InputError(path, "", "is not a regular file", "give the path of a scene file (.json)");
  if (!error && status.type() == std::filesystem::file_type::regular &&
      std::filesystem::file_size(path, error) > kMaxSceneBytes)
    throw InputError(path, "", "is larger than 4 GiB", "split the scene or give its form diagram at a coarser resolution");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "", "cannot be opened for reading", "check the path and its permissions");
  std::string text;
  char chunk[1 << 16];
  while (file.read(chunk, sizeof chunk) || file.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(file.gcount()));
    if (text.size() > kMaxSceneBytes)
      throw InputError(path, "", "is larger than 4 GiB", "split the scene or give its form diagram at a coarser resolution");
  }
  return text;
}

Scene read_scene(const std::string& path) { return parse_scene(read_input_file(path), path); }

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
  vector_field("self_weight_loads", scene.self_weight_loads);
  vector_field("thickness", scene.thickness);
  vector_field("force_densities", scene.force_densities);
  vector_field("weights", scene.weights);
  vector_field("target_heights", scene.target_heights);
  if (scene.field) root["field"] = direction_field_to_json(*scene.field);
  if (scene.blocks) root["blocks"] = block_assembly_to_json(*scene.blocks);
  if (scene.quad_mesh) root["quad_mesh"] = plan_quad_mesh_to_json(*scene.quad_mesh);
  if (scene.stand) root["stand"] = stand_analysis_to_json(*scene.stand);
  if (scene.force_diagram) root["force_diagram"] = force_diagram_to_json(*scene.force_diagram);
  if (scene.boundary) root["boundary"] = domain_loops_to_json(*scene.boundary);
  if (scene.segments) root["segments"] = boundary_segments_to_json(*scene.segments);
  if (scene.initial_triangles) root["initial_triangles"] = initial_triangles_to_json(*scene.initial_triangles);
  if (scene.compas) root["compas"] = compas_record_to_json(*scene.compas);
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
  check("self_weight_loads", scene.self_weight_loads.data(), scene.self_weight_loads.size());
  check("thickness", scene.thickness.data(), scene.thickness.size());
  check("force_densities", scene.force_densities.data(), scene.force_densities.size());
  check("weights", scene.weights.data(), scene.weights.size());
  check("target_heights", scene.target_heights.data(), scene.target_heights.size());
  if (scene.force_diagram)
    check("force_diagram.vertices", scene.force_diagram->vertices.data(), scene.force_diagram->vertices.size());
  if (scene.segments)
    for (const BoundarySegment& segment : *scene.segments) {
      const double figures[] = {segment.a, segment.b, segment.h, segment.plane_misfit};
      check("segments (a, b, h or plane_misfit)", figures, 4);
    }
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

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> temporaries;
  const auto remove_temporaries = [&temporaries] {
    for (const std::string& temporary : temporaries) std::remove(temporary.c_str());
  };
  for (const auto& [path, text] : files) {
    const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) {
      remove_temporaries();
      throw InputError(path, "", "cannot be written", "check that the folder exists and is writable");
    }
    temporaries.push_back(temporary);
    file << text;
    file.flush();
    if (!file) {
      remove_temporaries();
      throw InputError(path, "", "could not be written completely", "check free disk space");
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files[i].first.c_str()) != 0) {
      temporaries.erase(temporaries.begin(), temporaries.begin() + static_cast<std::ptrdiff_t>(i));
      remove_temporaries();
      throw InputError(files[i].first, "", "could not be moved into place", "check the folder's permissions");
    }
  }
}

void write_file_atomically(const std::string& path, const std::string& text) { write_files_atomically({{path, text}}); }

void write_scene(const Scene& scene, const std::string& path) {
  check_scene_finite(scene, path);
  write_file_atomically(path, scene_to_json_text(scene));
}

}  // namespace voussoir
