#include "app/viewer/mesh_files.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <cstdio>

namespace voussoir::viewer {
namespace {

void append_bytes(std::string& out, const void* data, size_t bytes) {
  out.append(static_cast<const char*>(data), bytes);
}

void append_float(std::string& out, double value) {
  const float f = static_cast<float>(value);
  append_bytes(out, &f, sizeof f);  // little-endian hosts only, as every supported target
}

}  // namespace

std::string binary_stl(const std::string& title, const Eigen::MatrixX3d& points, const Eigen::MatrixX3i& triangles) {
  std::string out = title;
  out.resize(80, ' ');
  const uint32_t count = static_cast<uint32_t>(triangles.rows());
  append_bytes(out, &count, sizeof count);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const Eigen::Vector3d p0 = points.row(triangles(t, 0)), p1 = points.row(triangles(t, 1)),
                          p2 = points.row(triangles(t, 2));
    Eigen::Vector3d normal = (p1 - p0).cross(p2 - p0);
    const double length = normal.norm();
    normal = length > 0 ? Eigen::Vector3d(normal / length) : Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& v : {normal, p0, p1, p2})
      for (int k = 0; k < 3; ++k) append_float(out, v[k]);
    const uint16_t attribute = 0;
    append_bytes(out, &attribute, sizeof attribute);
  }
  return out;
}

std::string exact_number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace voussoir::viewer
