#ifndef CGAL_EIGEN3_ENABLED
#define CGAL_EIGEN3_ENABLED
#endif
#include "core/fields/curvature_directions.h"

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "core/input_error.h"

namespace voussoir {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Fitting = CGAL::Monge_via_jet_fitting<Kernel>;

// Unit-disk sample offsets: the centre and rings of 6 and 12 points.
std::vector<Eigen::Vector2d> disk_offsets() {
  std::vector<Eigen::Vector2d> offsets{Eigen::Vector2d::Zero()};
  for (int k = 0; k < 6; ++k) {
    const double a = 2 * M_PI * k / 6 + M_PI / 12;
    offsets.emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a));
  }
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * M_PI * k / 12;
    offsets.emplace_back(std::cos(a), std::sin(a));
  }
  return offsets;
}

}  // namespace

CurvatureDirections curvature_directions(const PlanTriangleMesh& mesh, const HeightTarget& target,
                                         const CurvatureOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Eigen::Vector2d> offsets = disk_offsets();
  const int needed = (options.jet_degree + 1) * (options.jet_degree + 2) / 2;
  if (options.jet_degree < 2 || needed > static_cast<int>(offsets.size()))
    throw InputError("curvature options", "jet_degree", "is " + std::to_string(options.jet_degree),
                     "use a degree from 2 to 4");
  if (options.monge_degree < 2 || options.monge_degree > options.jet_degree)
    throw InputError("curvature options", "monge_degree", "is " + std::to_string(options.monge_degree),
                     "use a degree from 2 to jet_degree");

  const Eigen::Index T = mesh.triangles.rows();
  CurvatureDirections result;
  result.gaussian.resize(T);
  result.k_max.resize(T);
  result.k_min.resize(T);
  result.min_direction.resize(T);
  Fitting fitting;
  std::vector<Kernel::Point_3> samples(offsets.size());
  for (Eigen::Index t = 0; t < T; ++t) {
    const Eigen::Vector2d a = mesh.vertices.row(mesh.triangles(t, 0));
    const Eigen::Vector2d b = mesh.vertices.row(mesh.triangles(t, 1));
    const Eigen::Vector2d c = mesh.vertices.row(mesh.triangles(t, 2));
    const Eigen::Vector2d centre = (a + b + c) / 3;
    const double radius = options.radius_factor * std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    for (size_t k = 0; k < offsets.size(); ++k) {
      const Eigen::Vector2d p = centre + radius * offsets[k];
      samples[k] = Kernel::Point_3(p.x(), p.y(), target.height(p.x(), p.y()));
    }
    Fitting::Monge_form monge = fitting(samples.begin(), samples.end(), options.jet_degree, options.monge_degree);
    monge.comply_wrt_given_normal(Kernel::Vector_3(0, 0, 1));
    const double k_max = monge.principal_curvatures(0), k_min = monge.principal_curvatures(1);
    if (!std::isfinite(k_max) || !std::isfinite(k_min))
      throw NumericalFailure("curvature_directions: the jet fit at triangle " + std::to_string(t) + " (" +
                             std::to_string(centre.x()) + ", " + std::to_string(centre.y()) +
                             ") gave non-finite curvatures; is the target defined there?");
    const Kernel::Vector_3 d = monge.minimal_principal_direction();
    double angle = std::atan2(d.y(), d.x());
    if (angle < 0) angle += M_PI;
    if (angle >= M_PI) angle -= M_PI;
    result.k_max[t] = k_max;
    result.k_min[t] = k_min;
    result.gaussian[t] = k_max * k_min;
    result.min_direction[t] = angle;
    if (result.gaussian[t] < 0) ++result.anticlastic;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
