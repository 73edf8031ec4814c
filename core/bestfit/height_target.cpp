#include "core/bestfit/height_target.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <muParser.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iterator>
#include <limits>
#include <new>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "core/bestfit/formula_program.h"
#include "core/bestfit/off_mesh.h"
#include "core/bestfit/ply_mesh.h"
#include "core/input_error.h"
#include "core/parallel_jobs.h"

namespace voussoir {

Eigen::VectorXd HeightTarget::heights(const Eigen::MatrixXd& points) const {
  Eigen::VectorXd result(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) result(i) = height(points(i, 0), points(i, 1));
  return result;
}

namespace {

// The last arguments and value of one function on this thread: a formula
// that repeats a call (Tristar's atan2(y, x), hypot(x, y) and cos(3 atan2)
// three times each) pays for it once per point. Arguments are compared bit
// for bit (atan2(+0, -1) = pi, atan2(-0, -1) = -pi), so the value returned
// is the one the function gives: results do not change.
struct LastCall {
  std::uint64_t a = 0, b = 0;
  double value = 0;
  bool valid = false;
};

std::uint64_t bits_of(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

template <double (*F)(double)>
double remembered(double v) {
  thread_local LastCall last;
  const std::uint64_t a = bits_of(v);
  if (!last.valid || last.a != a) last = {a, 0, F(v), true};
  return last.value;
}

template <double (*F)(double, double)>
double remembered(double v, double w) {
  thread_local LastCall last;
  const std::uint64_t a = bits_of(v), b = bits_of(w);
  if (!last.valid || last.a != a || last.b != b) last = {a, b, F(v, w), true};
  return last.value;
}

double sin_of(double v) { return std::sin(v); }
double cos_of(double v) { return std::cos(v); }
double tan_of(double v) { return std::tan(v); }
double exp_of(double v) { return std::exp(v); }
double atan2_of(double y, double x) { return std::atan2(y, x); }
double hypot_of(double x, double y) { return std::hypot(x, y); }

// The variables, constant and functions of a formula target on `parser`
// (muparser's own sin, cos, tan and exp are these std functions too).
void define_formula(mu::Parser& parser, double* x, double* y, const std::string& formula) {
  parser.DefineVar("x", x);
  parser.DefineVar("y", y);
  parser.DefineConst("pi", M_PI);
  parser.DefineFun("sin", remembered<sin_of>);
  parser.DefineFun("cos", remembered<cos_of>);
  parser.DefineFun("tan", remembered<tan_of>);
  parser.DefineFun("exp", remembered<exp_of>);
  parser.DefineFun("atan2", remembered<atan2_of>);
  parser.DefineFun("hypot", remembered<hypot_of>);
  parser.SetExpr(formula);
}

// The remembered functions as the std functions they remember: a program
// evaluating a block of points calls each function on many arguments in turn,
// so remembering the last one would not pay.
std::vector<FormulaFunctionAlias> remembered_aliases() {
  auto erased = [](auto function) { return mu::generic_callable_type{reinterpret_cast<mu::erased_fun_type>(function), nullptr}; };
  return {{erased(&remembered<sin_of>), sin_of, nullptr},   {erased(&remembered<cos_of>), cos_of, nullptr},
          {erased(&remembered<tan_of>), tan_of, nullptr},   {erased(&remembered<exp_of>), exp_of, nullptr},
          {erased(&remembered<atan2_of>), nullptr, atan2_of}, {erased(&remembered<hypot_of>), nullptr, hypot_of}};
}

class FormulaTarget : public HeightTarget {
 public:
  FormulaTarget(const std::string& formula, const std::string& source) : formula_(formula) {
    try {
      define_formula(parser_, &x_, &y_, formula);
      x_ = 0.1234;
      y_ = 0.4321;
      parser_.Eval();  // parses, so that errors surface here and not mid-solve
    } catch (const mu::Parser::exception_type& error) {
      throw InputError(source, "bestfit.target.formula", "does not parse: " + error.GetMsg(),
                       "write H(x, y) in muparser syntax, e.g. \"0.3*(1 - x^2 - y^2)\"");
    }
    program_ = FormulaProgram::compile(parser_, &x_, &y_, remembered_aliases());
  }
  double height(double x, double y) const override {
    x_ = x;
    y_ = y;
    return parser_.Eval();
  }
  // Many points (the dense plan mesh's curvature samples: 19 per triangle)
  // on two threads, each with its own parser of the same formula: the same
  // byte code on the same points, so the same heights.
  // The compiled program (formula_program.h) evaluates blocks of points to
  // the same values; byte code it refuses goes point by point through parsers.
  Eigen::VectorXd heights(const Eigen::MatrixXd& points) const override {
    const Eigen::Index n = points.rows();
    if (program_ && points.cols() >= 2) return program_heights(points);
    if (n < kPointsForThreads) return HeightTarget::heights(points);
    Eigen::VectorXd result(n);
    auto range = [&](Eigen::Index begin, Eigen::Index end) {
      double x = 0, y = 0;
      mu::Parser parser;
      define_formula(parser, &x, &y, formula_);
      for (Eigen::Index i = begin; i < end; ++i) {
        x = points(i, 0);
        y = points(i, 1);
        result(i) = parser.Eval();
      }
    };
    run_parallel_ranges(static_cast<size_t>(n), 2, [&](size_t, size_t begin, size_t end) {
      range(static_cast<Eigen::Index>(begin), static_cast<Eigen::Index>(end));
    });
    return result;
  }
  std::string description() const override { return "formula " + formula_; }

 private:
  // Ranges of about 16k points taken in turn by two threads, so that a
  // thread slowed by other work (form-diagram orders the field's solve
  // beside the curvature) takes fewer instead of finishing last.
  Eigen::VectorXd program_heights(const Eigen::MatrixXd& points) const {
    const Eigen::Index n = points.rows();
    Eigen::VectorXd result(n);
    const double *xs = points.col(0).data(), *ys = points.col(1).data();
    run_parallel_ranges(
        static_cast<size_t>(n), std::max<size_t>(2, static_cast<size_t>(n) / 16384),
        [&](size_t, size_t begin, size_t end) { program_->evaluate(xs + begin, ys + begin, result.data() + begin, end - begin); },
        {/*min_cost_for_thread=*/static_cast<double>(kPointsForThreads)});
    return result;
  }
  // Below this a second thread (about 50 microseconds) and parser do not pay.
  static constexpr Eigen::Index kPointsForThreads = 4096;
  std::string formula_;
  mutable double x_ = 0, y_ = 0;
  mutable mu::Parser parser_;
  std::optional<FormulaProgram> program_;
};

// Barycentric lookup through a uniform grid of plan buckets.
class MeshTarget : public HeightTarget {
 public:
  MeshTarget(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& triangles, const std::string& source)
      : vertices_(vertices), triangles_(triangles), source_(source) {
    if (triangles.rows() == 0) throw InputError(source, "", "the target mesh has no triangles", "give a mesh");
    lower_ = vertices.leftCols<2>().colwise().minCoeff().transpose();
    upper_ = vertices.leftCols<2>().colwise().maxCoeff().transpose();
    const double extent = std::max((upper_ - lower_).maxCoeff(), 1e-12);
    const int side = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(triangles.rows()))));
    cell_ = extent / side * 1.0000001;
    columns_ = static_cast<int>((upper_.x() - lower_.x()) / cell_) + 1;
    rows_ = static_cast<int>((upper_.y() - lower_.y()) / cell_) + 1;
    buckets_.assign(static_cast<size_t>(columns_ * rows_), {});
    for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
      Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d p = vertices.row(triangles(t, k)).head<2>().transpose();
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      const double area = signed_area(t);
      if (!(std::abs(area) > 1e-14 * extent * extent))
        throw InputError(source, "triangle " + std::to_string(t), "is degenerate in plan",
                         "the target mesh must be a height field: no vertical or flat-in-plan triangles");
      for (int r = cell_row(lo.y()); r <= cell_row(hi.y()); ++r)
        for (int c = cell_column(lo.x()); c <= cell_column(hi.x()); ++c)
          buckets_[static_cast<size_t>(r * columns_ + c)].push_back(static_cast<int>(t));
    }
  }

  double height(double x, double y) const override {
    const Eigen::Vector2d p(x, y);
    // Inside some triangle: barycentric interpolation.
    for (int t : buckets_[static_cast<size_t>(cell_row(y) * columns_ + cell_column(x))]) {
      Eigen::Vector3d b;
      if (barycentric(t, p, b) && b.minCoeff() >= -1e-12) return interpolate(t, b);
    }
    return closest_footprint_height(p);
  }
  std::string description() const override { return "mesh " + source_; }

 private:
  Eigen::Vector2d corner(Eigen::Index t, int k) const { return vertices_.row(triangles_(t, k)).head<2>().transpose(); }
  double signed_area(Eigen::Index t) const {
    const Eigen::Vector2d a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
    return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  }
  bool barycentric(Eigen::Index t, const Eigen::Vector2d& p, Eigen::Vector3d& b) const {
    const Eigen::Vector2d a = corner(t, 0), v1 = corner(t, 1) - a, v2 = corner(t, 2) - a, d = p - a;
    const double det = v1.x() * v2.y() - v1.y() * v2.x();
    if (det == 0) return false;
    b(1) = (d.x() * v2.y() - d.y() * v2.x()) / det;
    b(2) = (v1.x() * d.y() - v1.y() * d.x()) / det;
    b(0) = 1 - b(1) - b(2);
    return true;
  }
  double interpolate(int t, const Eigen::Vector3d& b) const {
    return b(0) * vertices_(triangles_(t, 0), 2) + b(1) * vertices_(triangles_(t, 1), 2) +
           b(2) * vertices_(triangles_(t, 2), 2);
  }
  // Outside every triangle: the height at the closest point of the footprint's
  // edges, the first triangle and edge in index order among equally close ones.
  // Rings of cells around p's cell, until the next ring cannot hold a closer
  // point; the same answer as a scan of every triangle.
  double closest_footprint_height(const Eigen::Vector2d& p) const {
    double best_distance = std::numeric_limits<double>::infinity(), best_height = 0;
    Eigen::Index best_triangle = -1;
    int best_edge = -1;
    auto consider = [&](Eigen::Index t) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d a = corner(t, k), c = corner(t, (k + 1) % 3);
        const double s = std::clamp((p - a).dot(c - a) / std::max((c - a).squaredNorm(), 1e-300), 0.0, 1.0);
        const double distance = (p - (a + s * (c - a))).norm();
        if (distance < best_distance ||
            (distance == best_distance && (t < best_triangle || (t == best_triangle && k < best_edge)))) {
          best_distance = distance;
          best_triangle = t;
          best_edge = k;
          best_height = (1 - s) * vertices_(triangles_(t, k), 2) + s * vertices_(triangles_(t, (k + 1) % 3), 2);
        }
      }
    };
    const int row = cell_row(p.y()), column = cell_column(p.x());
    for (int ring = 0; ring <= std::max(rows_, columns_); ++ring) {
      for (int r = row - ring; r <= row + ring; ++r)
        for (int c = column - ring; c <= column + ring; ++c) {
          if (r < 0 || r >= rows_ || c < 0 || c >= columns_) continue;
          if (std::max(std::abs(r - row), std::abs(c - column)) != ring) continue;
          for (int t : buckets_[static_cast<size_t>(r * columns_ + c)]) consider(t);
        }
      // Every point of the next ring's cells is at least ring x cell away.
      if (best_distance < ring * cell_) break;
    }
    return best_height;
  }
  int cell_column(double x) const { return std::clamp(static_cast<int>((x - lower_.x()) / cell_), 0, columns_ - 1); }
  int cell_row(double y) const { return std::clamp(static_cast<int>((y - lower_.y()) / cell_), 0, rows_ - 1); }

  Eigen::MatrixX3d vertices_;
  Eigen::MatrixX3i triangles_;
  std::string source_;
  Eigen::Vector2d lower_, upper_;
  double cell_ = 1;
  int columns_ = 1, rows_ = 1;
  std::vector<std::vector<int>> buckets_;
};

class ImageTarget : public HeightTarget {
 public:
  ImageTarget(const std::string& path, const Eigen::Vector4d& extent, double height_scale, double height_offset)
      : path_(path), extent_(extent), scale_(height_scale), offset_(height_offset) {
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &width_, &height_, &channels, 1);
    if (!data)
      throw InputError(path, "", std::string("cannot be read as an image (") + stbi_failure_reason() + ")",
                       "give a grayscale PNG heightmap");
    pixels_.assign(data, data + static_cast<size_t>(width_) * height_);
    stbi_image_free(data);
    if (!(extent(2) > extent(0) && extent(3) > extent(1)))
      throw InputError(path, "bestfit.target.extent", "must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0",
                       "give the plan rectangle the image covers");
  }
  double height(double x, double y) const override {
    // Pixel centres at (i + 0.5) / width across the extent; row 0 at y1 (top).
    const double u = std::clamp((x - extent_(0)) / (extent_(2) - extent_(0)) * width_ - 0.5, 0.0, width_ - 1.0);
    const double v = std::clamp((extent_(3) - y) / (extent_(3) - extent_(1)) * height_ - 0.5, 0.0, height_ - 1.0);
    const int i0 = std::min(static_cast<int>(u), width_ - 1), j0 = std::min(static_cast<int>(v), height_ - 1);
    const int i1 = std::min(i0 + 1, width_ - 1), j1 = std::min(j0 + 1, height_ - 1);
    const double s = u - i0, t = v - j0;
    auto gray = [&](int i, int j) { return pixels_[static_cast<size_t>(j) * width_ + i] / 255.0; };
    const double value = (1 - s) * (1 - t) * gray(i0, j0) + s * (1 - t) * gray(i1, j0) + (1 - s) * t * gray(i0, j1) +
                         s * t * gray(i1, j1);
    return offset_ + scale_ * value;
  }
  std::string description() const override { return "image " + path_; }

 private:
  std::string path_;
  Eigen::Vector4d extent_;
  double scale_, offset_;
  int width_ = 0, height_ = 0;
  std::vector<unsigned char> pixels_;
};

}  // namespace

std::unique_ptr<HeightTarget> make_formula_target(const std::string& formula, const std::string& source) {
  return std::make_unique<FormulaTarget>(formula, source);
}

std::unique_ptr<HeightTarget> make_mesh_target(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& triangles,
                                               const std::string& source) {
  return std::make_unique<MeshTarget>(vertices, triangles, source);
}

namespace {

// ".off" for "mesh.OFF": OpenMesh picks its reader by the extension, whatever its case.
std::string lowercase_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension;
}

// OpenMesh's OBJ reader aborts (an assertion in the library) on a face corner
// without a vertex index, e.g. "f /1 3 4": each corner must start with one.
void check_obj_faces(const std::string& path) {
  if (lowercase_extension(path) != ".obj") return;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string keyword, corner;
    words >> keyword;
    if (keyword != "f") continue;
    while (words >> corner) {
      const size_t digit = corner[0] == '-' ? 1 : 0;
      if (digit >= corner.size() || !std::isdigit(static_cast<unsigned char>(corner[digit])))
        throw InputError(path, "line " + std::to_string(number), "has a face corner '" + corner + "' without a vertex index",
                         "write each corner as V, V/T, V//N or V/T/N");
    }
  }
}

// OBJ (and the other formats OpenMesh reads, e.g. STL) through OpenMesh, after the check above.
void read_openmesh_polygons(const std::string& path, Eigen::MatrixX3d& vertices, std::vector<std::vector<int>>& polygons) {
  check_obj_faces(path);
  OpenMesh::PolyMesh_ArrayKernelT<> mesh;
  bool read = false;
  try {
    read = OpenMesh::IO::read_mesh(mesh, path);
  } catch (const std::bad_alloc&) {
    throw InputError(path, "", "describes a mesh too large for memory", "check the file; it may be damaged");
  }
  if (!read)
    throw InputError(path, "", "cannot be read as a mesh (OBJ, PLY or OFF)", "check the path and the format");
  vertices.resize(static_cast<Eigen::Index>(mesh.n_vertices()), 3);
  for (const auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    vertices.row(v.idx()) << p[0], p[1], p[2];
  }
  polygons.clear();
  for (const auto f : mesh.faces()) {
    polygons.emplace_back();
    for (const auto v : mesh.fv_range(f)) polygons.back().push_back(v.idx());
  }
}

}  // namespace

void read_height_field_mesh(const std::string& path, Eigen::MatrixX3d& vertices, Eigen::MatrixX3i& triangles) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw InputError(path, "", "is not a regular file", "give the path of an OBJ, PLY or OFF file");
  std::vector<std::vector<int>> polygons;
  const std::string extension = lowercase_extension(path);
  if (extension == ".off")
    read_off_mesh(path, vertices, polygons);
  else if (extension == ".ply")
    read_ply_mesh(path, vertices, polygons);
  else
    read_openmesh_polygons(path, vertices, polygons);
  std::vector<Eigen::Vector3i> corners;
  for (const std::vector<int>& polygon : polygons)
    for (size_t k = 1; k + 1 < polygon.size(); ++k) corners.emplace_back(polygon[0], polygon[k], polygon[k + 1]);
  triangles.resize(static_cast<Eigen::Index>(corners.size()), 3);
  for (size_t t = 0; t < corners.size(); ++t) triangles.row(static_cast<Eigen::Index>(t)) = corners[t].transpose();
}

std::unique_ptr<HeightTarget> make_mesh_file_target(const std::string& path) {
  Eigen::MatrixX3d vertices;
  Eigen::MatrixX3i triangles;
  read_height_field_mesh(path, vertices, triangles);
  return make_mesh_target(vertices, triangles, path);
}

std::unique_ptr<HeightTarget> make_image_target(const std::string& png_path, const Eigen::Vector4d& extent,
                                                double height_scale, double height_offset) {
  return std::make_unique<ImageTarget>(png_path, extent, height_scale, height_offset);
}

}  // namespace voussoir
