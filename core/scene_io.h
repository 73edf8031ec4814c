#pragma once
// Reading and writing scene files (JSON, scene format v1).
//
// Reading validates structure: indices in range, finite numbers, per-vertex
// and per-edge arrays of the right length, no duplicate edges, no negative
// force density. Each problem throws InputError naming the file and the
// element. Writing is atomic: a temporary file beside the target is renamed
// over it, so a failed write never leaves a partial output file.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>
#include <utility>

#include "core/input_file.h"  // read_input_file, which read_scene reads with
#include "core/scene.h"

namespace voussoir {

// Parses JSON text, throwing InputError that names `source` and the line and
// column of a syntax error (or of a NaN, Infinity or overflowing number, or of
// nesting deeper than 1024 levels).
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

// Parses scene JSON text. `source` names the origin in error messages.
Scene parse_scene(const std::string& text, const std::string& source);

// The scene of a parsed document (what parse_scene does after parsing).
Scene scene_from_json(const nlohmann::json& root, const std::string& source);

// Reads and parses the file at `path`.
Scene read_scene(const std::string& path);

// Serialises a scene; unknown fields kept in `scene.extra` are written back.
std::string scene_to_json_text(const Scene& scene);

// The same text in pieces (one per top-level member, in order) whose
// concatenation is scene_to_json_text's; a large scene's members are written
// on two threads (core/parallel_jobs.h), and write_scene writes the pieces
// without joining them.
std::vector<std::string> scene_to_json_pieces(const Scene& scene);

// Writes `text` to `path` through a temporary file and a rename.
void write_file_atomically(const std::string& path, const std::string& text);

// Writes several files as one: every text goes to a temporary file beside its
// path first, and only when all are written are they renamed into place, so
// a failure (a missing folder, a full disk) leaves none of them. A path that
// exists and is not a regular file (a FIFO, a device, a folder) is refused
// with InputError before anything is written.
//   files: (path, text) pairs
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

// Checks every number of the scene (extra fields and report included) is
// finite, throwing NumericalFailure naming the field otherwise; run before
// writing so no NaN ever reaches an output file.
void check_scene_finite(const Scene& scene, const std::string& source);

// scene_to_json_text + check_scene_finite + write_file_atomically.
void write_scene(const Scene& scene, const std::string& path);

}  // namespace voussoir
