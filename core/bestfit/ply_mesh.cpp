#include "core/bestfit/ply_mesh.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

#include "core/input_error.h"

namespace voussoir {
namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

std::optional<Scalar> scalar_type(const std::string& name) {
  static const std::pair<const char*, Scalar> names[] = {
      {"char", Scalar::Int8},     {"int8", Scalar::Int8},       {"uchar", Scalar::UInt8},    {"uint8", Scalar::UInt8},
      {"short", Scalar::Int16},   {"int16", Scalar::Int16},     {"ushort", Scalar::UInt16},  {"uint16", Scalar::UInt16},
      {"int", Scalar::Int32},     {"int32", Scalar::Int32},     {"uint", Scalar::UInt32},    {"uint32", Scalar::UInt32},
      {"float", Scalar::Float32}, {"float32", Scalar::Float32}, {"double", Scalar::Float64}, {"float64", Scalar::Float64}};
  for (const auto& [text, type] : names)
    if (name == text) return type;
  return std::nullopt;
}

int scalar_bytes(Scalar type) {
  switch (type) {
    case Scalar::Int8: case Scalar::UInt8: return 1;
    case Scalar::Int16: case Scalar::UInt16: return 2;
    case Scalar::Int32: case Scalar::UInt32: case Scalar::Float32: return 4;
    case Scalar::Float64: return 8;
  }
  return 8;
}

bool is_integer(Scalar type) { return type != Scalar::Float32 && type != Scalar::Float64; }

struct PlyProperty {
  std::string name;
  Scalar type = Scalar::Float64;  // of the list's items for a list
  bool list = false;
  Scalar count_type = Scalar::UInt8;
};

struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
};

// One header line's property: "property TYPE NAME" or "property list COUNT_TYPE TYPE NAME".
PlyProperty parse_property(std::istringstream& words, const std::string& path, const std::string& where) {
  const std::vector<std::string> rest{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
  PlyProperty property;
  property.list = !rest.empty() && rest[0] == "list";
  const std::optional<Scalar> count = property.list && rest.size() == 4 ? scalar_type(rest[1]) : std::nullopt;
  const std::optional<Scalar> type = property.list ? (rest.size() == 4 ? scalar_type(rest[2]) : std::nullopt)
                                                   : (rest.size() == 2 ? scalar_type(rest[0]) : std::nullopt);
  if (!type || (property.list && (!count || !is_integer(*count))))
    throw InputError(path, where, "is not \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\"",
                     "repair the PLY header (types: char, uchar, short, ushort, int, uint, float, double; a list's "
                     "count type is a whole-number type)");
  property.type = *type;
  if (count) property.count_type = *count;
  property.name = rest.back();
  return property;
}

// The smallest number of bytes an element's data can take in the file: its
// binary sizes, or one byte per value in ASCII.
double least_bytes(const PlyElement& element, PlyFormat format) {
  double bytes = 0;
  for (const PlyProperty& property : element.properties)
    bytes += format == PlyFormat::Ascii ? 1 : scalar_bytes(property.list ? property.count_type : property.type);
  return std::max(bytes, 1.0) * static_cast<double>(element.count);
}

// The header, from the line "ply" to "end_header"; `in` is left at the data.
// Refused: control bytes, unknown keywords, a property before any element, a
// header that does not end within 1000 lines, and counts the file cannot hold.
PlyHeader read_ply_header(std::istream& in, const std::string& path, double file_size) {
  std::string line;
  std::getline(in, line);
  if (line != "ply" && line != "ply\r")
    throw InputError(path, "line 1", "is not \"ply\"", "begin the file with the line \"ply\", then its header");
  PlyHeader header;
  bool has_format = false, ended = false;
  for (int lines = 0; lines < 1000 && std::getline(in, line); ++lines) {
    const std::string where = "header line " + std::to_string(lines + 2);
    if (const auto control = std::find_if(line.begin(), line.end(), [](char c) {
          return (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') || c == 0x7f;
        });
        control != line.end()) {
      std::ostringstream problem;
      problem << "has the control byte 0x" << std::hex << static_cast<int>(static_cast<unsigned char>(*control));
      throw InputError(path, where, problem.str(), "repair the PLY header: it is text");
    }
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      ended = true;
      break;
    }
    if (keyword == "format") {
      const std::vector<std::string> rest{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
      const bool known = rest.size() == 2 && rest[1] == "1.0" &&
                         (rest[0] == "ascii" || rest[0] == "binary_little_endian" || rest[0] == "binary_big_endian");
      if (!known || has_format || !header.elements.empty())
        throw InputError(path, where, "is not \"format ascii|binary_little_endian|binary_big_endian 1.0\" once, before the elements",
                         "repair the PLY header's format line");
      header.format = rest[0] == "ascii" ? PlyFormat::Ascii
                      : rest[0] == "binary_little_endian" ? PlyFormat::BinaryLittleEndian
                                                          : PlyFormat::BinaryBigEndian;
      has_format = true;
    } else if (keyword == "element") {
      PlyElement element;
      std::string count, extra;
      words >> element.name >> count;
      errno = 0;
      char* end = nullptr;
      const long long value = count.empty() ? -1 : std::strtoll(count.c_str(), &end, 10);
      if (element.name.empty() || value < 0 || *end != '\0' || errno == ERANGE || (words >> extra))
        throw InputError(path, where, "is not \"element NAME COUNT\" with a whole COUNT", "repair the PLY header");
      element.count = static_cast<long>(value);
      for (const PlyElement& other : header.elements)
        if (other.name == element.name)
          throw InputError(path, where, "declares the element '" + printable_excerpt(element.name) + "' twice", "repair the PLY header");
      header.elements.push_back(element);
    } else if (keyword == "property") {
      if (header.elements.empty())
        throw InputError(path, where, "has a property before any element", "declare \"element NAME COUNT\" first");
      header.elements.back().properties.push_back(parse_property(words, path, where));
    } else {
      throw InputError(path, where, "has the unknown keyword '" + printable_excerpt(keyword) + "'",
                       "repair the PLY header (format, comment, element, property, end_header)");
    }
  }
  if (!ended)
    throw InputError(path, "header", "has no end_header line in its first 1000 lines", "repair the PLY header or re-export the mesh");
  if (!has_format) throw InputError(path, "header", "has no format line", "add \"format ascii 1.0\" after \"ply\"");
  double needed = 0;
  for (const PlyElement& element : header.elements) needed += least_bytes(element, header.format);
  if (needed > file_size) {
    std::ostringstream problem;
    problem << "announces elements needing at least " << static_cast<long long>(needed) << " bytes, but the file has "
            << static_cast<long long>(file_size);
    throw InputError(path, "header", problem.str(), "repair or re-export the mesh");
  }
  return header;
}

// The values of a PLY file's data, one at a time, in the header's format.
class PlyValues {
 public:
  PlyValues(std::istream& in, PlyFormat format, const std::string& path) : in_(in), format_(format), path_(path) {}

  // The next value of type `type`, finite, a whole number for integer types;
  // `where` names the element (e.g. "vertex 12") for messages.
  double next(Scalar type, const std::string& where) {
    const double value = format_ == PlyFormat::Ascii ? next_text(type, where) : next_binary(type, where);
    if (!std::isfinite(value)) throw InputError(path_, where, "has a value that is not a finite number", "repair or re-export the mesh");
    return value;
  }

 private:
  double next_text(Scalar type, const std::string& where) {
    std::string word;
    if (!(in_ >> word)) throw InputError(path_, where, "is cut short: the file ends", "repair or re-export the mesh");
    char* end = nullptr;
    errno = 0;
    const double value = is_integer(type) ? static_cast<double>(std::strtoll(word.c_str(), &end, 10)) : std::strtod(word.c_str(), &end);
    // ERANGE from strtod also marks subnormals, which are numbers: only an
    // integer out of range is refused here, an infinite double by next().
    if (*end != '\0' || word.empty() || (errno == ERANGE && is_integer(type)))
      throw InputError(path_, where, "has '" + printable_excerpt(word) + "' where a " + (is_integer(type) ? "whole " : "") + "number goes",
                       "repair or re-export the mesh");
    return value;
  }

  double next_binary(Scalar type, const std::string& where) {
    unsigned char bytes[8];
    const int size = scalar_bytes(type);
    if (!in_.read(reinterpret_cast<char*>(bytes), size))
      throw InputError(path_, where, "is cut short: the file ends", "repair or re-export the mesh");
    const std::uint16_t probe = 1;
    const bool host_little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
    if (host_little != (format_ == PlyFormat::BinaryLittleEndian)) std::reverse(bytes, bytes + size);
    switch (type) {
      case Scalar::Int8: return static_cast<std::int8_t>(bytes[0]);
      case Scalar::UInt8: return bytes[0];
      case Scalar::Int16: return as<std::int16_t>(bytes);
      case Scalar::UInt16: return as<std::uint16_t>(bytes);
      case Scalar::Int32: return as<std::int32_t>(bytes);
      case Scalar::UInt32: return as<std::uint32_t>(bytes);
      case Scalar::Float32: return as<float>(bytes);
      case Scalar::Float64: return as<double>(bytes);
    }
    return NAN;
  }

  template <typename T>
  static double as(const unsigned char* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return static_cast<double>(value);
  }

  std::istream& in_;
  PlyFormat format_;
  std::string path_;
};

// The index of the property `name` of `element`, or -1.
int find_property(const PlyElement& element, const std::string& name) {
  for (size_t p = 0; p < element.properties.size(); ++p)
    if (element.properties[p].name == name) return static_cast<int>(p);
  return -1;
}

// Which properties of the vertex and face elements hold the mesh: x, y, z
// scalars and the corner index list. Refuses a vertex element without them.
struct MeshProperties {
  int vertex_element = -1, face_element = -1;
  int coordinate[3] = {-1, -1, -1};
  int corners = -1;
};

MeshProperties find_mesh_properties(const PlyHeader& header, const std::string& path) {
  MeshProperties found;
  for (size_t e = 0; e < header.elements.size(); ++e) {
    if (header.elements[e].name == "vertex") found.vertex_element = static_cast<int>(e);
    if (header.elements[e].name == "face") found.face_element = static_cast<int>(e);
  }
  if (found.vertex_element < 0)
    throw InputError(path, "header", "has no element \"vertex\"", "export the mesh with its vertices");
  const PlyElement& vertex = header.elements[static_cast<size_t>(found.vertex_element)];
  for (int c = 0; c < 3; ++c) {
    const std::string name(1, "xyz"[c]);
    found.coordinate[c] = find_property(vertex, name);
    if (found.coordinate[c] < 0 || vertex.properties[static_cast<size_t>(found.coordinate[c])].list)
      throw InputError(path, "header: element vertex", "has no scalar property " + name, "export x, y and z of each vertex");
  }
  if (found.face_element >= 0) {
    const PlyElement& face = header.elements[static_cast<size_t>(found.face_element)];
    found.corners = find_property(face, "vertex_indices");
    if (found.corners < 0) found.corners = find_property(face, "vertex_index");
    if (found.corners < 0 || !face.properties[static_cast<size_t>(found.corners)].list ||
        !is_integer(face.properties[static_cast<size_t>(found.corners)].type))
      throw InputError(path, "header: element face", "has no list of whole numbers \"vertex_indices\"",
                       "export each face's corners as \"property list uchar int vertex_indices\"");
  }
  return found;
}

// A list's length: a whole number in [0, largest].
long list_length(double value, long largest, const std::string& path, const std::string& where) {
  if (value < 0 || value != std::floor(value) || value > static_cast<double>(largest)) {
    std::ostringstream problem;
    problem << "has a list of " << value << " items, outside [0, " << largest << "]";
    throw InputError(path, where, problem.str(), "repair or re-export the mesh");
  }
  return static_cast<long>(value);
}

// One face's corners, checked: at least 3, distinct, each in [0, #V).
std::vector<int> read_face_corners(PlyValues& values, const PlyProperty& property, long num_vertices,
                                   const std::string& path, const std::string& where) {
  const long corners = list_length(values.next(property.count_type, where), num_vertices, path, where);
  if (corners < 3) throw InputError(path, where, "has " + std::to_string(corners) + " corners", "give each face at least 3");
  std::vector<int> polygon;
  for (long k = 0; k < corners; ++k) {
    const double index = values.next(property.type, where);
    if (index < 0 || index >= static_cast<double>(num_vertices) || index != std::floor(index)) {
      std::ostringstream problem;
      problem << "has the corner " << index << ", not a vertex index in [0, " << num_vertices << ")";
      throw InputError(path, where, problem.str(), "repair or re-export the mesh");
    }
    polygon.push_back(static_cast<int>(index));
  }
  // Sorted, in O(k log k): a hostile face may have millions of corners.
  std::vector<int> sorted = polygon;
  std::sort(sorted.begin(), sorted.end());
  if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
    throw InputError(path, where, "has the corner " + std::to_string(*twice) + " twice", "repair or re-export the mesh");
  return polygon;
}

}  // namespace

void read_ply_mesh(const std::string& path, Eigen::MatrixX3d& vertices, std::vector<std::vector<int>>& polygons) {
  std::error_code error;
  const auto bytes = std::filesystem::file_size(path, error);
  std::ifstream in(path, std::ios::binary);
  if (!in || error) throw InputError(path, "", "cannot be opened", "check the path and the permissions");
  const PlyHeader header = read_ply_header(in, path, static_cast<double>(bytes));
  const MeshProperties mesh = find_mesh_properties(header, path);
  const long num_vertices = header.elements[static_cast<size_t>(mesh.vertex_element)].count;
  if (num_vertices > INT_MAX)
    throw InputError(path, "header: element vertex", "has more than 2^31 - 1 vertices", "split the mesh");
  vertices.resize(num_vertices, 3);
  polygons.clear();
  PlyValues values(in, header.format, path);
  int elements_left = mesh.face_element >= 0 ? 2 : 1;
  for (size_t e = 0; e < header.elements.size() && elements_left > 0; ++e) {
    const PlyElement& element = header.elements[e];
    const bool is_vertex = static_cast<int>(e) == mesh.vertex_element, is_face = static_cast<int>(e) == mesh.face_element;
    for (long i = 0; i < element.count; ++i) {
      const std::string where = printable_excerpt(element.name) + " " + std::to_string(i);
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (is_face && static_cast<int>(p) == mesh.corners) {
          polygons.push_back(read_face_corners(values, property, num_vertices, path, where));
        } else if (property.list) {
          const long length = list_length(values.next(property.count_type, where), static_cast<long>(bytes), path, where);
          for (long k = 0; k < length; ++k) values.next(property.type, where);
        } else {
          const double value = values.next(property.type, where);
          for (int c = 0; c < 3; ++c)
            if (is_vertex && static_cast<int>(p) == mesh.coordinate[c]) vertices(i, c) = value;
        }
      }
    }
    if (is_vertex || is_face) --elements_left;
  }
}

}  // namespace voussoir
