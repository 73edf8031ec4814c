// The scene reader (core/scene_document_reader.h) on simdjson's DOM: the only
// translation unit that includes simdjson. simdjson parses a 20 MB scene in
// about 0.02-0.05 s where nlohmann takes 0.13-0.19 s (docs/compas.md), and its
// large arrays are read in place; the smaller typed fields, the report and
// unknown members are converted to nlohmann values for their readers.

#include "core/scene_simdjson.h"

#include <map>
#include <simdjson.h>
#include <string_view>

#include "core/scene_document_reader.h"

namespace voussoir::scene_reading {
namespace {

using simdjson::dom::element;
using simdjson::dom::element_type;

// By value: value_unsafe() refers into a temporary result.
simdjson::dom::array array_of(element value) { return simdjson::dom::array(value.get_array().value_unsafe()); }
simdjson::dom::object object_of(element value) { return simdjson::dom::object(value.get_object().value_unsafe()); }

// A simdjson element as scene_document_reader.h's Value. Its type is asked
// once: every question is a call into libsimdjson, and a large scene asks
// several per number.
class SimdValue {
 public:
  explicit SimdValue(element value) : value_(value), type_(value.type()) {}

  bool is_array() const { return type_ == element_type::ARRAY; }
  bool is_number() const { return is_number_integer() || type_ == element_type::DOUBLE; }
  bool is_number_integer() const { return type_ == element_type::INT64 || type_ == element_type::UINT64; }
  size_t size() const { return array_of(value_).size(); }

  // As nlohmann's get<T>() converts its numbers.
  template <class T>
  T get() const {
    switch (type_) {
      case element_type::INT64: return static_cast<T>(value_.get_int64().value_unsafe());
      case element_type::UINT64: return static_cast<T>(value_.get_uint64().value_unsafe());
      default: return static_cast<T>(value_.get_double().value_unsafe());
    }
  }

  class iterator {
   public:
    explicit iterator(simdjson::dom::array::iterator at) : at_(at) {}
    SimdValue operator*() const { return SimdValue(*at_); }
    iterator& operator++() {
      ++at_;
      return *this;
    }
    bool operator!=(const iterator& other) const { return at_ != other.at_; }

   private:
    simdjson::dom::array::iterator at_;
  };
  iterator begin() const { return iterator(array_of(value_).begin()); }
  iterator end() const { return iterator(array_of(value_).end()); }

 private:
  element value_;
  element_type type_;
};

// The nlohmann value nlohmann's parser would have made of the same text
// (non-negative integers unsigned, as its lexer makes them).
json to_nlohmann(element value) {
  switch (value.type()) {
    case element_type::ARRAY: {
      json array = json::array();
      for (element item : array_of(value)) array.push_back(to_nlohmann(item));
      return array;
    }
    case element_type::OBJECT: {
      json object = json::object();
      for (auto member : object_of(value)) object[std::string(member.key)] = to_nlohmann(member.value);
      return object;
    }
    case element_type::INT64: {
      const int64_t k = value.get_int64().value_unsafe();
      return k >= 0 ? json(static_cast<uint64_t>(k)) : json(k);
    }
    case element_type::UINT64: return json(value.get_uint64().value_unsafe());
    case element_type::DOUBLE: return json(value.get_double().value_unsafe());
    case element_type::STRING: return json(std::string(value.get_string().value_unsafe()));
    case element_type::BOOL: return json(value.get_bool().value_unsafe());
    case element_type::NULL_VALUE: break;
  }
  return json(nullptr);
}

// The top level as scene_document_reader.h's Document; a key given twice
// takes its last value, as in nlohmann's DOM.
class SimdDocument {
 public:
  explicit SimdDocument(element root) : is_object_(root.type() == element_type::OBJECT) {
    if (is_object_)
      for (auto member : object_of(root)) members_[member.key] = member.value;
  }
  bool is_object() const { return is_object_; }
  bool contains(const char* name) const { return members_.count(name) > 0; }
  SimdValue value(const char* name) const { return SimdValue(members_.at(name)); }
  json json_member(const char* name) const { return to_nlohmann(members_.at(name)); }
  void add_members_except(json& extra, const std::set<std::string>& known) const {
    for (const auto& [key, value] : members_)
      if (!known.count(std::string(key))) extra[std::string(key)] = to_nlohmann(value);
  }

 private:
  bool is_object_;
  std::map<std::string_view, element> members_;
};

}  // namespace

std::optional<Scene> scene_from_simdjson(const std::string& text, const std::string& source) {
  simdjson::dom::parser parser;
  element root;
  if (parser.parse(text).get(root) != simdjson::SUCCESS) return std::nullopt;
  return scene_from_document(Reader{source}, SimdDocument(root));
}

}  // namespace voussoir::scene_reading
