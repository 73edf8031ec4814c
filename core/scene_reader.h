#pragma once
// Checked reading of scene JSON, shared by core/scene_io.cpp and
// core/scene_fields_io.cpp (internal to core): every conversion names the
// element (`blocks.blocks[3].faces[1][2]`) and the fix, as InputError.

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/input_error.h"

namespace voussoir::scene_reading {

using nlohmann::json;

// An element's path, built only when a message names it: `name[first][second]`
// (an index below 0 is left out), so that reading a large array builds no
// string per value.
struct ElementPath {
  const char* name;
  long long first = -1, second = -1;
};

inline std::string path_text(const std::string& path) { return path; }
inline std::string path_text(const char* path) { return path; }
inline std::string path_text(const ElementPath& path) {
  std::string text = path.name;
  for (long long k : {path.first, path.second})
    if (k >= 0) text += "[" + std::to_string(k) + "]";
  return text;
}

// Value is nlohmann::json or any type with its is_number, is_number_integer
// and get<double>, get<long long> (core/scene_simdjson.cpp's view of simdjson).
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

  template <class Value, class Path>
  double number(const Value& value, const Path& element) const {
    if (!value.is_number()) fail(path_text(element), "is not a number", "write a finite decimal number");
    const double x = value.template get<double>();
    if (!std::isfinite(x)) fail(path_text(element), "is not finite (NaN or Inf)", "write a finite number");
    return x;
  }

  template <class Value, class Path>
  int index(const Value& value, const Path& element, int count, const char* what) const {
    if (!value.is_number_integer())
      fail(path_text(element), "is not an integer index", "write a 0-based integer index");
    const long long i = value.template get<long long>();
    if (i < 0 || i >= count)
      fail(path_text(element),
           "index " + std::to_string(i) + " is out of range (there are " + std::to_string(count) +
               " " + what + ")",
           "use an index from 0 to " + std::to_string(count - 1));
    return static_cast<int>(i);
  }

  // One finite number per item: `array` (already known to be an array) as #count values.
  template <class Array>
  Eigen::VectorXd per_item_values(const Array& array, const char* name, Eigen::Index count,
                                  const char* what) const {
    if (static_cast<Eigen::Index>(array.size()) != count)
      fail(name,
           "has " + std::to_string(array.size()) + " entries but there are " +
               std::to_string(count) + " " + what,
           std::string("give exactly one value per ") + (what[0] == 'e' ? "edge" : "vertex"));
    Eigen::VectorXd values(count);
    Eigen::Index k = 0;
    for (const auto& value : array) {
      values(k) = number(value, ElementPath{name, k});
      ++k;
    }
    return values;
  }

  Eigen::VectorXd per_item(const json& root, const char* name, Eigen::Index count,
                           const char* what) const {
    return per_item_values(array_field(root, name), name, count, what);
  }
};

inline Eigen::Vector2d plan_point(const Reader& in, const json& value, const std::string& element) {
  if (!value.is_array() || value.size() != 2) in.fail(element, "must be a point [x, y]", "write it as [x, y]");
  return {in.number(value[0], element + "[0]"), in.number(value[1], element + "[1]")};
}

inline int integer(const Reader& in, const json& value, const std::string& element, long long lo, long long hi) {
  if (!value.is_number_integer()) in.fail(element, "is not an integer", "write a whole number");
  const long long k = value.get<long long>();
  if (k < lo || k > hi)
    in.fail(element, "is " + std::to_string(k) + ", outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
            "write a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(k);
}

inline const json& object_member(const Reader& in, const json& object, const std::string& path, const char* name) {
  if (!object.contains(name)) in.fail(path + "." + name, "is missing", "add it (see docs/scene-format.md)");
  return object[name];
}

inline std::vector<int> index_list(const Reader& in, const json& value, const std::string& element, int count,
                            const char* what, size_t min_size) {
  if (!value.is_array() || value.size() < min_size)
    in.fail(element, "must be an array of at least " + std::to_string(min_size) + " indices", "write it as [i, j, ...]");
  std::vector<int> indices;
  for (size_t k = 0; k < value.size(); ++k)
    indices.push_back(in.index(value[k], element + "[" + std::to_string(k) + "]", count, what));
  return indices;
}

inline Eigen::Vector3d point3(const Reader& in, const json& value, const std::string& element) {
  if (!value.is_array() || value.size() != 3) in.fail(element, "must be [x, y, z]", "write it so");
  return {in.number(value[0], element + "[0]"), in.number(value[1], element + "[1]"),
          in.number(value[2], element + "[2]")};
}

}  // namespace voussoir::scene_reading
