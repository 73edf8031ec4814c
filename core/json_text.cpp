#include "core/json_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace voussoir {

void append_json_string(std::string& out, std::string_view text) {
  const bool plain = std::all_of(text.begin(), text.end(), [](char c) {
    return static_cast<unsigned char>(c) >= 0x20 && c != '"' && c != '\\';
  });
  if (!plain) {
    out += nlohmann::json(std::string(text)).dump();
    return;
  }
  out += '"';
  out += text;
  out += '"';
}

void append_json_number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  out.append(buffer, end);
  // "2" would read back as an integer: keep the double a double.
  if (std::memchr(buffer, '.', static_cast<size_t>(end - buffer)) == nullptr &&
      std::memchr(buffer, 'e', static_cast<size_t>(end - buffer)) == nullptr)
    out += ".0";
}

void append_json_integer(std::string& out, long long k) {
  char buffer[24];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, k).ptr);
}

void append_json_newline(std::string& out, int depth) {
  out += '\n';
  out.append(static_cast<size_t>(depth), ' ');
}

namespace {

bool is_scalar(const nlohmann::json& value) { return !value.is_structured(); }

void append_scalar(std::string& out, const nlohmann::json& value) {
  if (value.is_number_float()) {
    append_json_number(out, value.get<double>());
  } else if (value.is_number_integer() && !value.is_number_unsigned()) {
    append_json_integer(out, value.get<long long>());
  } else if (value.is_number_unsigned()) {
    char buffer[24];
    out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value.get<unsigned long long>()).ptr);
  } else {
    out += value.dump();  // strings (escaped as nlohmann does), booleans, null
  }
}

}  // namespace

void append_json(std::string& out, const nlohmann::json& value, int depth) {
  if (value.is_object()) {
    if (value.empty()) {
      out += "{}";
      return;
    }
    out += '{';
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (!first) out += ',';
      first = false;
      append_json_newline(out, depth + 1);
      append_json_string(out, it.key());
      out += ": ";
      append_json(out, it.value(), depth + 1);
    }
    append_json_newline(out, depth);
    out += '}';
  } else if (value.is_array()) {
    if (value.empty()) {
      out += "[]";
      return;
    }
    bool scalars = true;
    for (const auto& element : value) scalars = scalars && is_scalar(element);
    out += '[';
    bool first = true;
    for (const auto& element : value) {
      if (!first) out += scalars ? ", " : ",";
      first = false;
      if (!scalars) append_json_newline(out, depth + 1);
      append_json(out, element, depth + 1);
    }
    if (!scalars) append_json_newline(out, depth);
    out += ']';
  } else {
    append_scalar(out, value);
  }
}

}  // namespace voussoir
