#pragma once
// COMPAS's identifiers in its JSON: vertex and face keys are decimal strings
// of integers >= 0, an edge's attributes sit under "(u, v)" with u < v (Python's
// str of the sorted key pair), and flags are booleans. Internal to core/compas/.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "core/scene_reader.h"

namespace voussoir::compas_files {

using EdgeKey = std::pair<long long, long long>;  // (min key, max key)

struct EdgeKeyHash {
  size_t operator()(const EdgeKey& key) const {
    return std::hash<long long>()(key.first * 1000003LL ^ key.second);
  }
};

inline EdgeKey make_edge_key(long long u, long long v) { return u < v ? EdgeKey{u, v} : EdgeKey{v, u}; }

inline std::string edge_key_text(const EdgeKey& key) {
  return "(" + std::to_string(key.first) + ", " + std::to_string(key.second) + ")";
}

// A key of at most 18 digits (so it fits a long long), without a sign.
inline long long parse_compas_key(const scene_reading::Reader& in, const std::string& text, const std::string& element) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
    in.fail(element, "has the key \"" + text + "\", which is not an integer >= 0", "give COMPAS keys as COMPAS writes them");
  return std::stoll(text);
}

inline EdgeKey parse_edge_key(const scene_reading::Reader& in, const std::string& text, const std::string& element) {
  const size_t comma = text.find(", ");
  if (text.size() < 6 || text.front() != '(' || text.back() != ')' || comma == std::string::npos)
    in.fail(element, "is not an edge key \"(u, v)\"", "give edge data under COMPAS's keys, e.g. \"(3, 7)\"");
  const long long u = parse_compas_key(in, text.substr(1, comma - 1), element);
  const long long v = parse_compas_key(in, text.substr(comma + 2, text.size() - comma - 3), element);
  if (u >= v) in.fail(element, "is not sorted (COMPAS keys edge data by (min, max))", "write it as (min, max)");
  return {u, v};
}

// COMPAS tests flags by equality with True, so 1 and 0 pass as well.
inline bool compas_flag(const scene_reading::Reader& in, const nlohmann::json& value, const std::string& element) {
  if (value.is_boolean()) return value.get<bool>();
  if (value.is_number_integer() && (value.get<long long>() == 0 || value.get<long long>() == 1))
    return value.get<long long>() == 1;
  in.fail(element, "is not true or false", "write the flag as true or false");
}

}  // namespace voussoir::compas_files
