#pragma once
// Shared by the tests of core/fields: analytic height targets and small
// mesh checks.

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <string>

#include "core/bestfit/height_target.h"
#include "core/fields/plan_mesh.h"

namespace voussoir::testing {

class FunctionTarget : public HeightTarget {
 public:
  explicit FunctionTarget(std::function<double(double, double)> f) : f_(std::move(f)) {}
  double height(double x, double y) const override { return f_(x, y); }
  std::string description() const override { return "test function"; }

 private:
  std::function<double(double, double)> f_;
};

inline double signed_area(const PlanTriangleMesh& mesh, Eigen::Index t) {
  const Eigen::Vector2d a = mesh.vertices.row(mesh.triangles(t, 0));
  const Eigen::Vector2d b = mesh.vertices.row(mesh.triangles(t, 1));
  const Eigen::Vector2d c = mesh.vertices.row(mesh.triangles(t, 2));
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

inline Eigen::Vector2d barycentre(const PlanTriangleMesh& mesh, Eigen::Index t) {
  return (mesh.vertices.row(mesh.triangles(t, 0)) + mesh.vertices.row(mesh.triangles(t, 1)) +
          mesh.vertices.row(mesh.triangles(t, 2))).transpose() / 3;
}

// b - a modulo period, in [-period/2, period/2).
inline double angle_difference(double a, double b, double period) {
  double d = std::fmod(b - a, period);
  if (d < -period / 2) d += period;
  if (d >= period / 2) d -= period;
  return d;
}

}  // namespace voussoir::testing
