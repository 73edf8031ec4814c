#pragma once
// The JSON text Voussoir writes (docs/scene-format.md, "Layout"): objects one
// member per line with keys in ascending order, indented by one space a level;
// an array of scalars (numbers, strings, booleans, null) on one line, any other
// array one element per line. Doubles are written shortest-round-trip
// (std::to_chars), with ".0" when they would read back as integers, so that
// write -> read -> write gives the same bytes and every double comes back
// exactly. A non-finite double is written as null (as nlohmann does; write_scene
// refuses them before writing).

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace voussoir {

// Appends x: "0.1", "2.0", "1e-07", "-0.0"; null when not finite.
void append_json_number(std::string& out, double x);

// Appends an integer.
void append_json_integer(std::string& out, long long k);

// Appends `text` as a JSON string, quoted and escaped as nlohmann's dump()
// escapes it (keys carried from other files may hold quotes, backslashes or
// control characters); text is UTF-8, as every key nlohmann parsed.
void append_json_string(std::string& out, std::string_view text);

// Appends "\n" and `depth` spaces.
void append_json_newline(std::string& out, int depth);

// Appends `value` in the layout above, its first line continuing `out` and
// its nested lines indented from `depth` (the depth of the line it starts on).
void append_json(std::string& out, const nlohmann::json& value, int depth);

}  // namespace voussoir
