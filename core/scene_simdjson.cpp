// The scene reader (core/scene_document_reader.h) on simdjson's DOM
// (core/simdjson_view.h): its large arrays are read in place; the smaller
// typed fields, the report and unknown members are converted to nlohmann
// values for their readers.

#include "core/scene_simdjson.h"

#include <map>
#include <string_view>

#include "core/scene_document_reader.h"
#include "core/simdjson_view.h"

namespace voussoir::scene_reading {
namespace {

using simdjson::dom::element;
using simdjson::dom::element_type;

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
  return scene_from_simdjson_document(root, source);
}

std::optional<Scene> scene_from_simdjson_padded(std::string_view text, const std::string& source) {
  simdjson::dom::parser parser;
  element root;
  if (parser.parse(text.data(), text.size(), /*realloc_if_needed=*/false).get(root) != simdjson::SUCCESS) return std::nullopt;
  return scene_from_simdjson_document(root, source);
}

size_t simdjson_padding() { return simdjson::SIMDJSON_PADDING; }

Scene scene_from_simdjson_document(const element& root, const std::string& source) {
  return scene_from_document(Reader{source}, SimdDocument(root));
}

}  // namespace voussoir::scene_reading
