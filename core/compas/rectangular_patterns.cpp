#include "core/compas/rectangular_patterns.h"

#include <string>

#include "core/compas/pattern_lattice.h"
#include "core/input_error.h"

namespace voussoir {
namespace {

using compas_patterns::LatticeMesh;
using Point = LatticeMesh::Point;

// Patterns above this many vertices are refused before anything is built.
constexpr double kMaxPatternVertices = 2e7;

void check_rectangle(const PlanRectangle& r, const std::string& source) {
  if (!(r.x1 > r.x0) || !(r.y1 > r.y0))
    throw InputError(source, "--x-span/--y-span", "the rectangle is empty (x1 <= x0 or y1 <= y0)",
                     "give spans with x0 < x1 and y0 < y1");
}

void check_count(long long value, long long lowest, const std::string& source, const std::string& option,
                 bool even = false) {
  if (value < lowest)
    throw InputError(source, option, "is " + std::to_string(value) + ", below " + std::to_string(lowest),
                     "give at least " + std::to_string(lowest));
  if (even && value % 2 != 0)
    throw InputError(source, option, "is " + std::to_string(value) + ", which is odd",
                     "give an even number (compas_tna needs it so too)");
}

void check_size(double vertices, const std::string& source, const std::string& option) {
  if (vertices > kMaxPatternVertices)
    throw InputError(source, option, "would make " + std::to_string(static_cast<long long>(vertices)) + " vertices",
                     "keep the pattern below 20,000,000 vertices");
}

// The image of a lattice polygon mirrored in x and/or y, still counter-clockwise.
std::vector<Point> mirrored(std::vector<Point> corners, long long d, bool in_x, bool in_y) {
  for (Point& p : corners) {
    if (in_x) p.first = d - p.first;
    if (in_y) p.second = d - p.second;
  }
  if (in_x != in_y) std::reverse(corners.begin(), corners.end());
  return corners;
}

}  // namespace

Scene ortho_pattern(const OrthoPatternOptions& options) {
  const std::string source = "pattern ortho";
  check_rectangle(options.rectangle, source);
  check_count(options.nx, 1, source, "--nx");
  check_count(options.ny, 1, source, "--ny");
  check_size((options.nx + 1.0) * (options.ny + 1.0), source, "--nx/--ny");
  LatticeMesh lattice(options.rectangle, options.nx, options.ny);
  for (long long j = 0; j < options.ny; ++j)
    for (long long i = 0; i < options.nx; ++i) lattice.add_face({{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}});
  return lattice.scene(options.supports);
}

Scene cross_pattern(const CrossPatternOptions& options) {
  const std::string source = "pattern cross";
  check_rectangle(options.rectangle, source);
  check_count(options.n, 2, source, "--n", true);
  check_size((options.n + 1.0) * (options.n + 1.0), source, "--n");
  const long long n = options.n;
  LatticeMesh lattice(options.rectangle, n, n);
  for (long long j = 0; j < n; ++j)
    for (long long i = 0; i < n; ++i) {
      const Point a{i, j}, b{i + 1, j}, c{i + 1, j + 1}, d{i, j + 1};
      if (i == j) {  // on the diagonal from (x0, y0) to (x1, y1)
        lattice.add_face({a, b, c});
        lattice.add_face({a, c, d});
      } else if (i + j == n - 1) {  // on the diagonal from (x1, y0) to (x0, y1)
        lattice.add_face({a, b, d});
        lattice.add_face({b, c, d});
      } else {
        lattice.add_face({a, b, c, d});
      }
    }
  return lattice.scene(options.supports);
}

Scene fan_pattern(const FanPatternOptions& options) {
  const std::string source = "pattern fan";
  check_rectangle(options.rectangle, source);
  check_count(options.n_fans, 2, source, "--fans", true);
  check_count(options.n_hoops, 2, source, "--hoops", true);
  check_size(2.0 * (options.n_fans + 1.0) * options.n_hoops + 5, source, "--fans/--hoops");
  const long long fans = options.n_fans, hoops = options.n_hoops, d = fans * hoops;
  const long long a_count = fans / 2, b_count = hoops / 2;
  // Lower-left quarter: lines from the corner (0, 0) to the vertical mid-line
  // (family A, point k of line a at X = k fans, Y = 2 a k) and to the
  // horizontal one (family B, X = 2 a k, Y = k fans); line a_count of both is
  // the diagonal to the centre.
  auto on_a = [&](long long a, long long k) { return Point{k * fans, 2 * a * k}; };
  auto on_b = [&](long long a, long long k) { return Point{2 * a * k, k * fans}; };
  std::vector<std::vector<Point>> quarter;
  for (long long a = 0; a < a_count; ++a) {
    quarter.push_back({{0, 0}, on_a(a, 1), on_a(a + 1, 1)});
    for (long long k = 1; k < b_count; ++k) quarter.push_back({on_a(a, k), on_a(a, k + 1), on_a(a + 1, k + 1), on_a(a + 1, k)});
    quarter.push_back({{0, 0}, on_b(a + 1, 1), on_b(a, 1)});
    for (long long k = 1; k < b_count; ++k) quarter.push_back({on_b(a, k), on_b(a + 1, k), on_b(a + 1, k + 1), on_b(a, k + 1)});
  }
  LatticeMesh lattice(options.rectangle, d, d);
  for (int mirror = 0; mirror < 4; ++mirror)
    for (const auto& face : quarter) lattice.add_face(mirrored(face, d, mirror & 1, mirror & 2));
  return lattice.scene(options.supports);
}

}  // namespace voussoir
