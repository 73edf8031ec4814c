#include "core/bestfit/off_mesh.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/input_error.h"

namespace voussoir {
namespace {

// The lines of an OFF file that hold data: comments and blank lines skipped,
// each line's number kept for messages.
class OffLines {
 public:
  explicit OffLines(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw InputError(path, "", "cannot be opened", "check the path and the permissions");
  }
  // The next data line's words, or false at the end of the file.
  bool next(std::istringstream& words) {
    std::string line;
    while (std::getline(in_, line)) {
      ++number_;
      const size_t first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      words.clear();
      words.str(line);
      return true;
    }
    return false;
  }
  std::string where() const { return "line " + std::to_string(number_); }
  [[noreturn]] void fail(const std::string& problem, const std::string& fix) const {
    throw InputError(path_, where(), problem, fix);
  }

 private:
  std::string path_;
  std::ifstream in_;
  long number_ = 0;
};

// A whole number in [0, largest] from the next word, else `fail`.
long read_count(std::istringstream& words, long largest, OffLines& lines, const std::string& what) {
  std::string word;
  if (!(words >> word)) lines.fail("has no " + what, "write the " + what + " as a whole number");
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(word.c_str(), &end, 10);
  if (*end != '\0' || word.empty() || errno == ERANGE || value < 0)
    lines.fail("has '" + printable_excerpt(word) + "' where the " + what + " goes", "write the " + what + " as a whole number, at least 0");
  if (value > largest) {
    std::ostringstream problem;
    problem << "announces " << value << " as the " << what << ", more than the file can hold (" << largest << ")";
    lines.fail(problem.str(), "repair or re-export the mesh");
  }
  return static_cast<long>(value);
}

}  // namespace

void read_off_mesh(const std::string& path, Eigen::MatrixX3d& vertices, std::vector<std::vector<int>>& polygons) {
  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line 8.
  std::error_code error;
  const auto bytes = std::filesystem::file_size(path, error);
  const long file_size = error ? 0 : static_cast<long>(bytes);
  OffLines lines(path);
  std::istringstream words;
  if (!lines.next(words)) lines.fail("is empty", "write an OFF mesh: \"OFF\", then \"V F E\", the vertices, the faces");
  std::string keyword;
  words >> keyword;
  static const std::regex off_keyword("(ST)?C?N?OFF");
  if (!std::regex_match(keyword, off_keyword))
    lines.fail("begins with '" + printable_excerpt(keyword) + "', not the OFF keyword",
               "begin the file with \"OFF\" (or COFF, NOFF, STOFF); 4OFF and nOFF are not read");
  // The counts on the keyword's line, else on the next data line.
  const std::streampos after_keyword = words.tellg();
  std::string next_word;
  if (!(words >> next_word)) {
    if (!lines.next(words)) lines.fail("has no counts", "write \"V F E\" after the OFF keyword");
  } else if (next_word == "BINARY") {
    lines.fail("is binary OFF", "write the mesh as ASCII OFF");
  } else {
    words.seekg(after_keyword);
  }
  const long num_vertices = read_count(words, file_size / 6, lines, "vertex count");
  const long num_faces = read_count(words, file_size / 8, lines, "face count");
  vertices.resize(num_vertices, 3);
  for (long v = 0; v < num_vertices; ++v) {
    if (!lines.next(words)) lines.fail("ends after " + std::to_string(v) + " of its " + std::to_string(num_vertices) +
                                       " vertices", "repair or re-export the mesh");
    for (int c = 0; c < 3; ++c) {
      std::string word;
      char* end = nullptr;
      const double x = words >> word ? std::strtod(word.c_str(), &end) : NAN;
      if (end == nullptr || *end != '\0' || !std::isfinite(x))
        lines.fail("is not a vertex \"x y z\" of finite numbers", "repair or re-export the mesh");
      vertices(v, c) = x;
    }
  }
  polygons.assign(static_cast<size_t>(num_faces), {});
  for (long f = 0; f < num_faces; ++f) {
    if (!lines.next(words)) lines.fail("ends after " + std::to_string(f) + " of its " + std::to_string(num_faces) +
                                       " faces", "repair or re-export the mesh");
    const long corners = read_count(words, num_vertices, lines, "face's corner count");
    if (corners < 3) lines.fail("is a face of " + std::to_string(corners) + " corners", "give each face at least 3");
    std::vector<int>& polygon = polygons[static_cast<size_t>(f)];
    for (long k = 0; k < corners; ++k) {
      polygon.push_back(static_cast<int>(read_count(words, num_vertices - 1, lines, "corner index")));
    }
    // Sorted, in O(k log k): a hostile face may have millions of corners.
    std::vector<int> sorted = polygon;
    std::sort(sorted.begin(), sorted.end());
    if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
      lines.fail("is a face with the corner " + std::to_string(*twice) + " twice", "repair or re-export the mesh");
  }
}

}  // namespace voussoir
