#pragma once
// simdjson's DOM as the readers' JSON values (internal to core): the scene
// reader (core/scene_simdjson.cpp) and the COMPAS form-diagram reader
// (core/compas/compas_form_import.cpp) read files through it. simdjson parses
// a 20 MB file in about 0.02-0.05 s where nlohmann takes 0.13-0.19 s
// (docs/compas.md), and large arrays and objects are read in place.

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <simdjson.h>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace voussoir::scene_reading {

// By value: value_unsafe() refers into a temporary result.
inline simdjson::dom::array array_of(simdjson::dom::element value) {
  return simdjson::dom::array(value.get_array().value_unsafe());
}
inline simdjson::dom::object object_of(simdjson::dom::element value) {
  return simdjson::dom::object(value.get_object().value_unsafe());
}

// The nlohmann value nlohmann's parser would have made of the same text
// (non-negative integers unsigned, as its lexer makes them; a key given twice
// takes its last value).
inline nlohmann::json to_nlohmann(simdjson::dom::element value) {
  using simdjson::dom::element_type;
  switch (value.type()) {
    case element_type::ARRAY: {
      nlohmann::json array = nlohmann::json::array();
      for (simdjson::dom::element item : array_of(value)) array.push_back(to_nlohmann(item));
      return array;
    }
    case element_type::OBJECT: {
      nlohmann::json object = nlohmann::json::object();
      for (auto member : object_of(value)) object[std::string(member.key)] = to_nlohmann(member.value);
      return object;
    }
    case element_type::INT64: {
      const int64_t k = value.get_int64().value_unsafe();
      return k >= 0 ? nlohmann::json(static_cast<uint64_t>(k)) : nlohmann::json(k);
    }
    case element_type::UINT64: return nlohmann::json(value.get_uint64().value_unsafe());
    case element_type::DOUBLE: return nlohmann::json(value.get_double().value_unsafe());
    case element_type::STRING: return nlohmann::json(std::string(value.get_string().value_unsafe()));
    case element_type::BOOL: return nlohmann::json(value.get_bool().value_unsafe());
    case element_type::NULL_VALUE: break;
  }
  return nlohmann::json(nullptr);
}

// An array iterator of a parser's DOM giving the readers' Value (a view of
// the element) instead of the DOM's own element type.
template <class Underlying, class Value>
class ValueIterator {
 public:
  explicit ValueIterator(Underlying at) : at_(at) {}
  Value operator*() const { return Value(*at_); }
  ValueIterator& operator++() {
    ++at_;
    return *this;
  }
  bool operator!=(const ValueIterator& other) const { return at_ != other.at_; }

 private:
  Underlying at_;
};

// A simdjson element with the part of nlohmann::json's interface the readers
// use (scene_document_reader.h's Value, the COMPAS reader's JSON). Its type
// is asked once: every question is a call into libsimdjson, and a large file
// asks several per number.
class SimdValue {
 public:
  using element = simdjson::dom::element;
  using element_type = simdjson::dom::element_type;

  explicit SimdValue(element value) : value_(value), type_(value.type()) {}

  bool is_array() const { return type_ == element_type::ARRAY; }
  bool is_object() const { return type_ == element_type::OBJECT; }
  bool is_string() const { return type_ == element_type::STRING; }
  bool is_boolean() const { return type_ == element_type::BOOL; }
  bool is_null() const { return type_ == element_type::NULL_VALUE; }
  bool is_number() const { return is_number_integer() || type_ == element_type::DOUBLE; }
  bool is_number_integer() const { return type_ == element_type::INT64 || type_ == element_type::UINT64; }
  size_t size() const { return is_object() ? object_of(value_).size() : array_of(value_).size(); }

  // As nlohmann's get<T>() converts its numbers.
  template <class T>
  T get() const {
    if constexpr (std::is_same_v<T, std::string>) {
      return std::string(value_.get_string().value_unsafe());
    } else if constexpr (std::is_same_v<T, bool>) {
      return value_.get_bool().value_unsafe();
    } else {
      switch (type_) {
        case element_type::INT64: return static_cast<T>(value_.get_int64().value_unsafe());
        case element_type::UINT64: return static_cast<T>(value_.get_uint64().value_unsafe());
        default: return static_cast<T>(value_.get_double().value_unsafe());
      }
    }
  }

  // An object's members, as nlohmann's DOM holds them: in ascending key
  // order, a key given twice with its last value.
  std::vector<std::pair<std::string_view, SimdValue>> members() const {
    std::vector<std::pair<std::string_view, SimdValue>> list;
    list.reserve(object_of(value_).size());
    for (auto member : object_of(value_)) list.emplace_back(member.key, SimdValue(member.value));
    std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    size_t kept = 0;
    for (size_t k = 0; k < list.size(); ++k) {
      if (k + 1 < list.size() && list[k + 1].first == list[k].first) continue;  // a later one follows
      list[kept++] = list[k];
    }
    list.erase(list.begin() + static_cast<std::ptrdiff_t>(kept), list.end());
    return list;
  }
  bool contains(std::string_view name) const { return is_object() && find(name).has_value(); }
  // The member `name` (last of its key), which must exist (contains): std::bad_optional_access otherwise.
  SimdValue operator[](std::string_view name) const { return find(name).value(); }
  nlohmann::json to_json() const { return to_nlohmann(value_); }

  using iterator = ValueIterator<simdjson::dom::array::iterator, SimdValue>;
  // An array's elements.
  iterator begin() const { return iterator(array_of(value_).begin()); }
  iterator end() const { return iterator(array_of(value_).end()); }

 private:
  std::optional<SimdValue> find(std::string_view name) const {
    std::optional<SimdValue> found;
    for (auto member : object_of(value_))
      if (member.key == name) found = SimdValue(member.value);
    return found;
  }

  element value_;
  element_type type_;
};

}  // namespace voussoir::scene_reading
