#pragma once
// Reading a scene through simdjson (internal to core; parse_scene calls it).

#include <optional>
#include <string>
#include <string_view>

#include "core/scene.h"

namespace simdjson::dom {
class element;
}

namespace voussoir::scene_reading {

// The scene of JSON `text`, read by scene_document_reader.h on simdjson's DOM,
// so with the same checks and messages (InputError naming `source`) as
// scene_from_json; nullopt when simdjson does not accept the text (a syntax
// error, a number beyond a double or a 64-bit integer, nesting deeper than
// 1024): parse_scene then reads it with nlohmann, which says where the error is.
std::optional<Scene> scene_from_simdjson(const std::string& text, const std::string& source);

// The same on text followed by simdjson_padding() readable bytes (a mapped
// file, core/mapped_file.h), parsed where it is.
std::optional<Scene> scene_from_simdjson_padded(std::string_view text, const std::string& source);
size_t simdjson_padding();

// The scene of a document simdjson parsed (what scene_from_simdjson does
// after parsing), for a caller that looked at the document first
// (core/compas/scene_file.cpp).
Scene scene_from_simdjson_document(const simdjson::dom::element& root, const std::string& source);

}  // namespace voussoir::scene_reading
