#pragma once
// nlohmann's DOM with core/simdjson_view.h's SimdValue interface (internal to
// core), so that one templated reader runs on either parser's document: the
// COMPAS readers (core/compas/compas_form_import.cpp, compas_force_import.cpp)
// read simdjson's DOM, and nlohmann's only for the text simdjson refuses (its
// messages name the line and column) and for callers that hold a parsed
// nlohmann::json.

#include <nlohmann/json.hpp>
#include <string_view>
#include <utility>
#include <vector>

#include "core/simdjson_view.h"

namespace voussoir::scene_reading {

class NlohmannValue {
 public:
  explicit NlohmannValue(const nlohmann::json& value) : value_(&value) {}
  bool is_array() const { return value_->is_array(); }
  bool is_object() const { return value_->is_object(); }
  bool is_string() const { return value_->is_string(); }
  bool is_boolean() const { return value_->is_boolean(); }
  bool is_null() const { return value_->is_null(); }
  bool is_number() const { return value_->is_number(); }
  bool is_number_integer() const { return value_->is_number_integer(); }
  size_t size() const { return value_->size(); }
  template <class T>
  T get() const {
    return value_->get<T>();
  }
  // An object's members in ascending key order (nlohmann's), as SimdValue::members.
  std::vector<std::pair<std::string_view, NlohmannValue>> members() const {
    std::vector<std::pair<std::string_view, NlohmannValue>> list;
    list.reserve(value_->size());
    for (auto it = value_->begin(); it != value_->end(); ++it) list.emplace_back(it.key(), NlohmannValue(it.value()));
    return list;
  }
  bool contains(std::string_view name) const { return value_->is_object() && value_->contains(name); }
  // The member `name`, which must exist (contains): nlohmann::json::out_of_range (or type_error on a
  // non-object) otherwise, never a read past the end.
  NlohmannValue operator[](std::string_view name) const { return NlohmannValue(value_->at(name)); }
  nlohmann::json to_json() const { return *value_; }

  using iterator = ValueIterator<nlohmann::json::const_iterator, NlohmannValue>;
  // An array's elements.
  iterator begin() const { return iterator(value_->begin()); }
  iterator end() const { return iterator(value_->end()); }

 private:
  const nlohmann::json* value_;
};

}  // namespace voussoir::scene_reading
