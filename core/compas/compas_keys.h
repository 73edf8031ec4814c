#pragma once
// COMPAS's identifiers in its JSON: vertex and face keys are decimal strings
// of integers >= 0, an edge's attributes sit under "(u, v)" with u < v (Python's
// str of the sorted key pair), and flags are booleans. Internal to core/compas/.

#include <charconv>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>

#include "core/scene_reader.h"

namespace voussoir::compas_files {

using EdgeKey = std::pair<long long, long long>;  // (min key, max key)

// splitmix64 of the pair: std::hash of an integer is the identity, which
// clusters the keys of a mesh's neighbouring vertices in few buckets.
struct EdgeKeyHash {
  size_t operator()(const EdgeKey& key) const {
    uint64_t x = static_cast<uint64_t>(key.first) * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(key.second);
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<size_t>(x ^ (x >> 31));
  }
};

inline EdgeKey make_edge_key(long long u, long long v) { return u < v ? EdgeKey{u, v} : EdgeKey{v, u}; }

inline std::string edge_key_text(const EdgeKey& key) {
  return "(" + std::to_string(key.first) + ", " + std::to_string(key.second) + ")";
}

// A key of at most 18 digits (so it fits a long long), without a sign.
inline long long parse_compas_key(const scene_reading::Reader& in, std::string_view text, const std::string& element) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string_view::npos)
    in.fail(element, "has the key \"" + std::string(text) + "\", which is not an integer >= 0",
            "give COMPAS keys as COMPAS writes them");
  long long key = 0;
  std::from_chars(text.data(), text.data() + text.size(), key);
  return key;
}

inline EdgeKey parse_edge_key(const scene_reading::Reader& in, std::string_view text, const std::string& element) {
  const size_t comma = text.find(", ");
  if (text.size() < 6 || text.front() != '(' || text.back() != ')' || comma == std::string_view::npos)
    in.fail(element, "is not an edge key \"(u, v)\"", "give edge data under COMPAS's keys, e.g. \"(3, 7)\"");
  const long long u = parse_compas_key(in, text.substr(1, comma - 1), element);
  const long long v = parse_compas_key(in, text.substr(comma + 2, text.size() - comma - 3), element);
  if (u >= v) in.fail(element, "is not sorted (COMPAS keys edge data by (min, max))", "write it as (min, max)");
  return {u, v};
}

// COMPAS tests flags by equality with True, so 1 and 0 pass as well. Value:
// nlohmann::json or core/simdjson_view.h's SimdValue.
template <class Value>
bool compas_flag(const scene_reading::Reader& in, const Value& value, const std::string& element) {
  if (value.is_boolean()) return value.template get<bool>();
  if (value.is_number_integer() && (value.template get<long long>() == 0 || value.template get<long long>() == 1))
    return value.template get<long long>() == 1;
  in.fail(element, "is not true or false", "write the flag as true or false");
}

}  // namespace voussoir::compas_files
