#include "core/scene_io.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <signal.h>
#include <unistd.h>

#include "core/input_error.h"
#include "core/interruptions.h"
#include "core/json_text.h"
#include "core/mapped_file.h"
#include "core/network.h"
#include "core/parallel_jobs.h"
#include "core/scene_fields_io.h"
#include "core/scene_document_reader.h"
#include "core/scene_reader.h"
#include "core/scene_simdjson.h"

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

// The top level of nlohmann's DOM as scene_document_reader.h's Document.
struct NlohmannDocument {
  const json& root;
  bool is_object() const { return root.is_object(); }
  bool contains(const char* name) const { return root.contains(name); }
  const json& value(const char* name) const { return root[name]; }
  const json& json_member(const char* name) const { return root[name]; }
  void add_members_except(json& extra, const std::set<std::string>& known) const {
    for (auto it = root.begin(); it != root.end(); ++it)
      if (!known.count(it.key())) extra[it.key()] = it.value();
  }
};

}  // namespace

const std::set<std::string>& scene_reading::known_scene_fields() {
  static const std::set<std::string> fields = {"vertices", "faces", "edges",   "supports", "loads",
                                               "force_densities", "weights", "report", "field", "blocks",
                                               "quad_mesh", "stand", "force_diagram", "boundary", "segments",
                                               "initial_triangles", "target_heights", "compas",
                                               "thickness", "self_weight_loads"};
  return fields;
}

namespace {

void check_json_nesting(const std::string& text, const std::string& source) {
  // simdjson's default depth limit: text that simdjson refuses for depth must
  // not reach nlohmann's recursive DOM (a stack overflow at ~50k levels).
  constexpr int kMaxNesting = 1024;
  int depth = 0;
  bool in_string = false;
  for (size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (in_string) {
      if (c == '\\') ++k;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting)
        throw InputError(source, line_column_of(text, k),
                         "arrays and objects nest deeper than " + std::to_string(kMaxNesting) + " levels",
                         "flatten the data there (no scene field nests more than a few levels)");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  check_json_nesting(text, source);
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
  // simdjson first (the large files' time); nlohmann for what it refuses, to
  // locate a syntax error or read what only nlohmann accepts (e.g. 1e20 as an
  // integer literal beyond 64 bits).
  if (std::optional<Scene> scene = scene_from_simdjson(text, source)) return std::move(*scene);
  return scene_from_json(parse_json_text(text, source), source);
}

Scene scene_from_json(const json& root, const std::string& source) {
  return scene_from_document(Reader{source}, NlohmannDocument{root});
}

Scene read_scene(const std::string& path) {
  // A regular file is parsed where the kernel maps it (core/mapped_file.h);
  // anything else, or a file that cannot be mapped, is read. A file that
  // changed while mapped is reported as such, before what its text made of it.
  if (const std::optional<MappedFile> file = MappedFile::map(path, simdjson_padding(), kMaxInputBytes)) {
    std::optional<Scene> scene;
    std::string text;
    try {
      scene = scene_from_simdjson_padded(file->text(), path);
      if (!scene) text = std::string(file->text());
    } catch (...) {
      // Whatever the half-zeroed text made the parser throw, the file's
      // change is the cause to report.
      file->check_unchanged(path);
      throw;
    }
    file->check_unchanged(path);
    if (scene) return std::move(*scene);
    return scene_from_json(parse_json_text(text, path), path);
  }
  return parse_scene(read_input_file(path), path);
}

namespace {

// Appends rows of numbers, one row a line: [[a, b], [c, d]] in json_text.h's layout.
template <class Rows>
void append_rows(std::string& out, Eigen::Index count, const Rows& append_row) {
  if (count == 0) {
    out += "[]";
    return;
  }
  out += '[';
  for (Eigen::Index r = 0; r < count; ++r) {
    if (r > 0) out += ',';
    append_json_newline(out, 2);
    out += '[';
    append_row(r);
    out += ']';
  }
  append_json_newline(out, 1);
  out += ']';
}

// Appends numbers on one line: [a, b, c].
template <class Value>
void append_scalars(std::string& out, Eigen::Index count, const Value& append_value) {
  out += '[';
  for (Eigen::Index k = 0; k < count; ++k) {
    if (k > 0) out += ", ";
    append_value(k);
  }
  out += ']';
}

// A top-level member of a scene's text: how to write its value, how many
// numbers it holds (its cost) and how many bytes a number takes at most
// (separators included), for one allocation of its text.
struct SceneMember {
  std::function<void(std::string&)> append;
  double values = 1;
  double bytes_per_value = 64;
};
constexpr double kDoubleBytes = 26;   // "-1.2345678901234567e-100, "
constexpr double kIntegerBytes = 13;  // "-2147483648, ", with a row's brackets

// The scene's members by name (ascending, as nlohmann's objects keep them);
// the large arrays are written straight from the scene, the rest through json.
std::map<std::string, SceneMember> scene_members(const Scene& scene) {
  std::map<std::string, SceneMember> members;
  // A member written through json, made when its text is (on either thread).
  auto member_json = [&members](const std::string& name, std::function<json()> make, double values = 1) {
    members[name] = {[make = std::move(make)](std::string& out) { append_json(out, make(), 1); }, values, 24};
  };
  for (auto it = scene.extra.begin(); it != scene.extra.end(); ++it)
    members[it.key()] = {[&value = it.value()](std::string& out) { append_json(out, value, 1); }};
  members["vertices"] = {[&](std::string& out) {
                           append_rows(out, scene.vertices.rows(), [&](Eigen::Index i) {
                             for (int c = 0; c < 3; ++c) {
                               if (c > 0) out += ", ";
                               append_json_number(out, scene.vertices(i, c));
                             }
                           });
                         },
                         3.0 * static_cast<double>(scene.vertices.rows()), kDoubleBytes};
  if (!scene.faces.empty())
    members["faces"] = {[&](std::string& out) {
                          append_rows(out, static_cast<Eigen::Index>(scene.faces.size()), [&](Eigen::Index f) {
                            const std::vector<int>& face = scene.faces[static_cast<size_t>(f)];
                            for (size_t k = 0; k < face.size(); ++k) {
                              if (k > 0) out += ", ";
                              append_json_integer(out, face[k]);
                            }
                          });
                        },
                        4.0 * static_cast<double>(scene.faces.size()), kIntegerBytes};
  if (scene.edges_from_file)
    members["edges"] = {[&](std::string& out) {
                          append_rows(out, scene.edges.rows(), [&](Eigen::Index e) {
                            append_json_integer(out, scene.edges(e, 0));
                            out += ", ";
                            append_json_integer(out, scene.edges(e, 1));
                          });
                        },
                        2.0 * static_cast<double>(scene.edges.rows()), kIntegerBytes};
  members["supports"] = {[&](std::string& out) {
                           append_scalars(out, static_cast<Eigen::Index>(scene.supports.size()), [&](Eigen::Index k) {
                             append_json_integer(out, scene.supports[static_cast<size_t>(k)]);
                           });
                         },
                         static_cast<double>(scene.supports.size()), kIntegerBytes};
  auto vector_field = [&](const char* name, const Eigen::VectorXd& values) {
    if (values.size() > 0)
      members[name] = {[&values](std::string& out) {
                         append_scalars(out, values.size(), [&](Eigen::Index k) { append_json_number(out, values(k)); });
                       },
                       static_cast<double>(values.size()), kDoubleBytes};
  };
  vector_field("loads", scene.loads);
  vector_field("self_weight_loads", scene.self_weight_loads);
  vector_field("thickness", scene.thickness);
  vector_field("force_densities", scene.force_densities);
  vector_field("weights", scene.weights);
  vector_field("target_heights", scene.target_heights);
  const Scene* in = &scene;
  if (scene.field) member_json("field", [in] { return direction_field_to_json(*in->field); });
  if (scene.blocks) member_json("blocks", [in] { return block_assembly_to_json(*in->blocks); });
  if (scene.quad_mesh) member_json("quad_mesh", [in] { return plan_quad_mesh_to_json(*in->quad_mesh); });
  if (scene.stand) member_json("stand", [in] { return stand_analysis_to_json(*in->stand); });
  if (scene.force_diagram) member_json("force_diagram", [in] { return force_diagram_to_json(*in->force_diagram); });
  if (scene.boundary) member_json("boundary", [in] { return domain_loops_to_json(*in->boundary); });
  if (scene.segments) member_json("segments", [in] { return boundary_segments_to_json(*in->segments); });
  if (scene.initial_triangles)
    member_json("initial_triangles", [in] { return initial_triangles_to_json(*in->initial_triangles); });
  if (scene.compas)
    member_json("compas", [in] { return compas_record_to_json(*in->compas); },
                static_cast<double>(scene.compas->vertex_keys.size() + scene.compas->face_keys.size()));
  if (!scene.report.empty())
    members["report"] = {[in](std::string& out) { append_json(out, in->report, 1); }};
  return members;
}

}  // namespace

std::vector<std::string> scene_to_json_pieces(const Scene& scene) {
  // Each member is written into its own piece with what precedes it (the
  // comma, the newline, the key), so the pieces can be made in any order.
  const std::map<std::string, SceneMember> members = scene_members(scene);
  if (members.empty()) return {"{\n}\n"};
  std::vector<std::string> pieces(members.size());
  std::vector<std::function<void()>> jobs;
  std::vector<double> costs;
  size_t k = 0;
  for (const auto& [name, member] : members) {
    std::string& out = pieces[k];
    const bool first = k++ == 0;
    jobs.push_back([&out, &name = name, &member = member, first] {
      // The large arrays' text in one allocation (an estimate, not a bound:
      // a longer text grows the string).
      out.reserve(static_cast<size_t>(member.bytes_per_value * member.values) + 64);
      out += first ? '{' : ',';
      append_json_newline(out, 1);
      out += json(name).dump();
      out += ": ";
      member.append(out);
    });
    costs.push_back(member.values);
  }
  // Two threads from about 25,000 numbers (a few ms of text); below that one.
  run_parallel_jobs(jobs, costs, {/*min_cost_for_thread=*/25000});
  pieces.back() += "\n}\n";
  return pieces;
}

std::string scene_to_json_text(const Scene& scene) {
  const std::vector<std::string> pieces = scene_to_json_pieces(scene);
  size_t size = 0;
  for (const std::string& piece : pieces) size += piece.size();
  std::string out;
  out.reserve(size);
  for (const std::string& piece : pieces) out += piece;
  return out;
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

namespace {

// A temporary file is "<name>.tmp-<pid>" beside `path`, its name cut so that
// with the longest suffix it stays within the file system's 255-byte name
// limit (an output name of 250 bytes is valid). The cut leaves room for every
// pid's length, so the writer and the clean-up of a killed writer's leftovers
// agree on the prefix whatever the pids.
constexpr size_t kMaxName = 255;
constexpr size_t kMaxPidDigits = 10;  // pid_t is 32 bits
constexpr char kTemporaryMark[] = ".tmp-";

// The temporary's path without its pid.
std::string temporary_prefix(const std::string& path) {
  const size_t slash = path.rfind('/');
  const size_t name_start = slash == std::string::npos ? 0 : slash + 1;
  const size_t room = kMaxName - (sizeof(kTemporaryMark) - 1) - kMaxPidDigits;
  return path.substr(0, name_start + std::min(path.size() - name_start, room)) + kTemporaryMark;
}

std::string temporary_path(const std::string& path) { return temporary_prefix(path) + std::to_string(::getpid()); }

// Removes the temporary files of `path` left by writers that were killed
// (kill -9, a power cut): those whose process no longer exists.
void remove_stale_temporaries(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const std::string prefix = fs::path(temporary_prefix(path)).filename().string();
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > kMaxPidDigits || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long value = std::stol(digits);
    if (value <= 0 || value > std::numeric_limits<pid_t>::max()) continue;
    const pid_t pid = static_cast<pid_t>(value);
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) fs::remove(it->path(), error);
  }
}

// The rename would replace a FIFO, a device or a link to one with a regular
// file: refuse any output path that exists and is not a regular file.
void check_output_path(const std::string& path) {
  if (path.empty()) throw InputError("command line", "-o", "the output path is empty", "give the path of the file to write");
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || status.type() == std::filesystem::file_type::not_found || status.type() == std::filesystem::file_type::regular)
    return;
  const char* kind = status.type() == std::filesystem::file_type::directory ? "a folder"
                     : status.type() == std::filesystem::file_type::fifo    ? "a FIFO (named pipe)"
                                                                            : "a device or socket, not a regular file";
  throw InputError(path, "", std::string("is ") + kind + ", which writing would replace",
                   "give the path of a file to write (remove what is there first, or choose another name)");
}

}  // namespace

namespace {

// A file's text as pieces written one after another.
using TextPieces = std::vector<std::string_view>;

// write_files_atomically on (path, text pieces) pairs by reference: a scene's
// text (15 MB at 100k vertices) is written where it is, not joined or copied.
void write_texts_atomically(const std::vector<std::pair<const std::string*, TextPieces>>& files) {
  // An interrupt waits until every file is in place (core/interruptions.h).
  const DeferInterrupts defer;
  std::vector<std::string> temporaries;
  const auto remove_temporaries = [&temporaries] {
    for (const std::string& temporary : temporaries) std::remove(temporary.c_str());
  };
  for (const auto& [path_of, pieces] : files) {
    const std::string& path = *path_of;
    check_output_path(path);
    remove_stale_temporaries(path);
    const std::string temporary = temporary_path(path);
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) {
      const std::string reason = std::strerror(errno);
      remove_temporaries();
      throw InputError(path, "", "cannot be written (" + reason + ")", "check that the folder exists and is writable");
    }
    temporaries.push_back(temporary);
    errno = 0;
    for (const std::string_view piece : pieces) file.write(piece.data(), static_cast<std::streamsize>(piece.size()));
    file.close();
    if (!file) {
      const std::string reason = errno != 0 ? std::strerror(errno) : "write failed";
      remove_temporaries();
      throw InputError(path, "", "could not be written completely (" + reason + "); nothing was written",
                       "check free disk space");
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files[i].first->c_str()) != 0) {
      temporaries.erase(temporaries.begin(), temporaries.begin() + static_cast<std::ptrdiff_t>(i));
      remove_temporaries();
      throw InputError(*files[i].first, "", "could not be moved into place", "check the folder's permissions");
    }
  }
}

}  // namespace

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::pair<const std::string*, TextPieces>> texts;
  for (const auto& [path, text] : files) texts.emplace_back(&path, TextPieces{text});
  write_texts_atomically(texts);
}

void write_file_atomically(const std::string& path, const std::string& text) {
  write_texts_atomically({{&path, TextPieces{text}}});
}

void write_scene(const Scene& scene, const std::string& path) {
  check_scene_finite(scene, path);
  const std::vector<std::string> pieces = scene_to_json_pieces(scene);
  write_texts_atomically({{&path, TextPieces(pieces.begin(), pieces.end())}});
}

}  // namespace voussoir
