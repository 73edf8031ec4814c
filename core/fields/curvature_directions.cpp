#ifndef CGAL_EIGEN3_ENABLED
#define CGAL_EIGEN3_ENABLED
#endif
#include "core/fields/curvature_directions.h"

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Dense>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/parallel_jobs.h"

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

// Least-squares operator of the plan jet on the unit-disk samples: rows 1..5
// give J_u, J_v, J_uu / 2, J_uv, J_vv / 2 at the centre (monomials 1, u, v,
// u^2, uv, v^2, then higher degrees).
Eigen::MatrixXd plan_jet_operator(const std::vector<Eigen::Vector2d>& offsets, int degree) {
  const int terms = (degree + 1) * (degree + 2) / 2;
  Eigen::MatrixXd basis(offsets.size(), terms);
  for (size_t k = 0; k < offsets.size(); ++k) {
    int column = 0;
    for (int d = 0; d <= degree; ++d)
      for (int j = 0; j <= d; ++j)  // u^(d - j) v^j
        basis(k, column++) = std::pow(offsets[k].x(), d - j) * std::pow(offsets[k].y(), j);
  }
  return basis.completeOrthogonalDecomposition().pseudoInverse().topRows(6);
}

struct Curvature {
  double k_min, k_max, min_angle;
};

// Principal curvatures of the graph z = J(x, y) at a point from its first
// and second derivatives (normal up): eigenvalues of II against I, whose
// eigenvectors are plan directions.
Curvature graph_curvature(double fx, double fy, double fxx, double fxy, double fyy) {
  Eigen::Matrix2d first, second;
  first << 1 + fx * fx, fx * fy, fx * fy, 1 + fy * fy;
  second << fxx, fxy, fxy, fyy;
  second /= std::sqrt(1 + fx * fx + fy * fy);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(second, first);
  const Eigen::Vector2d d = solver.eigenvectors().col(0);
  return {solver.eigenvalues()[0], solver.eigenvalues()[1], std::atan2(d.y(), d.x())};
}

Curvature cgal_curvature(Fitting& fitting, const std::vector<Kernel::Point_3>& samples, int jet_degree,
                         int monge_degree) {
  Fitting::Monge_form monge = fitting(samples.begin(), samples.end(), jet_degree, monge_degree);
  monge.comply_wrt_given_normal(Kernel::Vector_3(0, 0, 1));
  const Kernel::Vector_3 d = monge.minimal_principal_direction();
  return {monge.principal_curvatures(1), monge.principal_curvatures(0), std::atan2(d.y(), d.x())};
}

// fn(begin, end) over [0, n) in ranges of about 1,000 triangles, taken in
// turn by two threads: one thread that is slowed (the solve's ordering runs
// beside this stage, core/fields/form_diagram_field.cpp) does fewer of them
// instead of finishing last. Below 2,048 triangles one thread does all.
void run_in_chunks(Eigen::Index n, const std::function<void(Eigen::Index, Eigen::Index)>& fn) {
  const size_t count = static_cast<size_t>(n);
  run_parallel_ranges(count, std::max<size_t>(1, count / 1024),
                      [&fn](size_t, size_t begin, size_t end) { fn(static_cast<Eigen::Index>(begin), static_cast<Eigen::Index>(end)); },
                      {/*min_cost_for_thread=*/2000});
}

}  // namespace

CurvatureDirections curvature_directions(const PlanTriangleMesh& mesh, const HeightTarget& target,
                                         const CurvatureOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Eigen::Vector2d> offsets = disk_offsets();
  if (options.jet_degree < 2 || options.jet_degree > 4)
    throw InputError("curvature options", "jet_degree", "is " + std::to_string(options.jet_degree),
                     "use a degree from 2 to 4");
  if (options.monge_degree < 2 || options.monge_degree > options.jet_degree)
    throw InputError("curvature options", "monge_degree", "is " + std::to_string(options.monge_degree),
                     "use a degree from 2 to jet_degree");
  if (!(options.radius_factor > 0))
    throw InputError("curvature options", "radius_factor", "is " + std::to_string(options.radius_factor),
                     "use a positive factor (1.5)");
  const bool plan_jet = options.method == CurvatureMethod::PlanJet;
  const Eigen::MatrixXd jet = plan_jet ? plan_jet_operator(offsets, options.jet_degree) : Eigen::MatrixXd();

  const Eigen::Index T = mesh.triangles.rows();
  CurvatureDirections result;
  result.gaussian.resize(T);
  result.k_max.resize(T);
  result.k_min.resize(T);
  result.min_direction.resize(T);
  // Every triangle's samples first, so that the target evaluates them in one
  // call (a formula on two threads: most of this stage's time).
  const Eigen::Index S = static_cast<Eigen::Index>(offsets.size());
  Eigen::MatrixXd points(T * S, 2);
  Eigen::VectorXd radius(T);
  auto place = [&](Eigen::Index begin, Eigen::Index end) {
    for (Eigen::Index t = begin; t < end; ++t) {
      const Eigen::Vector2d a = mesh.vertices.row(mesh.triangles(t, 0));
      const Eigen::Vector2d b = mesh.vertices.row(mesh.triangles(t, 1));
      const Eigen::Vector2d c = mesh.vertices.row(mesh.triangles(t, 2));
      const Eigen::Vector2d centre = (a + b + c) / 3;
      radius[t] = options.radius_factor * std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      for (Eigen::Index k = 0; k < S; ++k) points.row(t * S + k) = (centre + radius[t] * offsets[k]).transpose();
    }
  };
  run_in_chunks(T, place);
  const Eigen::VectorXd heights = target.heights(points);
  auto fit = [&](Eigen::Index begin, Eigen::Index end) {
    Fitting fitting;
    std::vector<Kernel::Point_3> samples(plan_jet ? 0 : offsets.size());
    Eigen::VectorXd local(S);  // a plain vector, not a segment of heights: jet * local rounds as with one sample set
    for (Eigen::Index t = begin; t < end; ++t) {
      const double r = radius[t];
      local = heights.segment(t * S, S);
      Curvature curvature;
      if (plan_jet) {
        const Eigen::Matrix<double, 6, 1> j = jet * local;  // in units of the sample radius r
        curvature = graph_curvature(j[1] / r, j[2] / r, 2 * j[3] / (r * r), j[4] / (r * r), 2 * j[5] / (r * r));
      } else {
        for (Eigen::Index k = 0; k < S; ++k) samples[k] = Kernel::Point_3(points(t * S + k, 0), points(t * S + k, 1), heights[t * S + k]);
        curvature = cgal_curvature(fitting, samples, options.jet_degree, options.monge_degree);
      }
      if (!std::isfinite(curvature.k_max) || !std::isfinite(curvature.k_min) || !std::isfinite(curvature.min_angle)) {
        const Eigen::Vector2d centre = points.row(t * S).transpose();  // offsets[0] is the centre
        throw NumericalFailure("curvature_directions: the jet fit at triangle " + std::to_string(t) + " (" +
                               std::to_string(centre.x()) + ", " + std::to_string(centre.y()) +
                               ") gave non-finite curvatures; is the target defined there?");
      }
      double angle = curvature.min_angle;
      if (angle < 0) angle += M_PI;
      if (angle >= M_PI) angle -= M_PI;
      result.k_max[t] = curvature.k_max;
      result.k_min[t] = curvature.k_min;
      result.gaussian[t] = curvature.k_max * curvature.k_min;
      result.min_direction[t] = angle;
    }
  };
  // Plan jets of the triangles are independent: ranges on two threads (the
  // first range's error, if any, is the one a single pass meets first).
  // CGAL's fitting stays on one thread.
  if (plan_jet) {
    run_in_chunks(T, fit);
  } else {
    fit(0, T);
  }
  result.anticlastic = static_cast<int>((result.gaussian.array() < 0).count());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
