// The only translation unit of voussoir_power that includes Ceres for the
// weight fit (Ceres compiles slowly; keep it out of headers).

#include "core/power/weights_from_mesh.h"

#include <ceres/ceres.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "core/input_error.h"
#include "core/power/boundary_conditions.h"
#include "core/power/hodge_star.h"

namespace voussoir {
namespace {

const char* kSource = "weights_from_mesh";

// scale * (constant + sum_k coefficient_k w_{vertex_k}): one residual over
// scalar weight blocks (an equilibrium row, linear in the weights).
class LinearResidual final : public ceres::CostFunction {
 public:
  LinearResidual(double constant, std::vector<double> coefficients, double scale)
      : constant_(constant), coefficients_(std::move(coefficients)), scale_(scale) {
    set_num_residuals(1);
    for (size_t k = 0; k < coefficients_.size(); ++k) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    double value = constant_;
    for (size_t k = 0; k < coefficients_.size(); ++k) value += coefficients_[k] * parameters[k][0];
    residuals[0] = scale_ * value;
    if (jacobians)
      for (size_t k = 0; k < coefficients_.size(); ++k)
        if (jacobians[k]) jacobians[k][0] = scale_ * coefficients_[k];
    return true;
  }

 private:
  double constant_;
  std::vector<double> coefficients_;
  double scale_;
};

// The augmented-Lagrangian term of one inequality g(w) >= 0 with g affine:
// sqrt(rho) (lambda / rho - g) while the edge is in the frozen active set,
// 0 otherwise. With the true active set {lambda / rho - g > 0} its square
// over two is max(0, lambda - rho g)^2 / (2 rho), the ALM term up to a
// constant. Freezing the set during one Ceres solve makes every residual
// linear, so each solve is one exact Gauss-Newton (semismooth Newton) step
// of the piecewise-quadratic augmented objective; the caller re-freezes the
// set and line-searches. lambda, rho and the flag live outside, so the
// problem is built once.
class HingeResidual final : public ceres::CostFunction {
 public:
  HingeResidual(double constant, std::vector<double> coefficients, const double* multiplier, const double* penalty,
                const char* active)
      : constant_(constant),
        coefficients_(std::move(coefficients)),
        multiplier_(multiplier),
        penalty_(penalty),
        active_(active) {
    set_num_residuals(1);
    for (size_t k = 0; k < coefficients_.size(); ++k) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    double g = constant_;
    for (size_t k = 0; k < coefficients_.size(); ++k) g += coefficients_[k] * parameters[k][0];
    const double root = std::sqrt(*penalty_);
    const bool active = *active_ != 0;
    residuals[0] = active ? root * (*multiplier_ / *penalty_ - g) : 0.0;
    if (jacobians)
      for (size_t k = 0; k < coefficients_.size(); ++k)
        if (jacobians[k]) jacobians[k][0] = active ? -root * coefficients_[k] : 0.0;
    return true;
  }

 private:
  double constant_;
  std::vector<double> coefficients_;
  const double* multiplier_;
  const double* penalty_;
  const char* active_;
};

// sqrt(weight) (u - anchor): the proximal term of one scaled weight. The
// fit is underdetermined (more weights than unsupported vertices), so
// without it the normal equations are singular; the anchor moves to the
// current weights after every multiplier update (the proximal method of
// multipliers), so the term vanishes at convergence.
class ProximalResidual final : public ceres::SizedCostFunction<1, 1> {
 public:
  ProximalResidual(double weight, const double* anchor) : root_(std::sqrt(weight)), anchor_(anchor) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    residuals[0] = root_ * (parameters[0][0] - *anchor_);
    if (jacobians && jacobians[0]) jacobians[0][0] = root_;
    return true;
  }

 private:
  double root_;
  const double* anchor_;
};

struct AffineRow {
  double constant = 0;
  std::vector<int> vertices;
  std::vector<double> coefficients;
};

// Validates the input; returns the topology.
TriangleEdgeTopology checked_topology(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& F,
                                      const std::vector<bool>& supported, const Eigen::VectorXd& loads) {
  const int num_vertices = static_cast<int>(vertices.rows());
  if (num_vertices < 3 || F.rows() < 1)
    throw InputError(kSource, "faces", "fewer than 3 vertices or no triangle", "give a triangulated mesh");
  if (static_cast<int>(supported.size()) != num_vertices)
    throw InputError(kSource, "supports", "the support mask has the wrong size", "");
  if (loads.size() != num_vertices)
    throw InputError(kSource, "loads",
                     "has " + std::to_string(loads.size()) + " values for " + std::to_string(num_vertices) +
                         " vertices",
                     "give one load per vertex");
  if (!vertices.allFinite() || !loads.allFinite())
    throw InputError(kSource, "vertices/loads", "not all finite", "");
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c)
      if (F(f, c) < 0 || F(f, c) >= num_vertices)
        throw InputError(kSource, "faces[" + std::to_string(f) + "]", "vertex index out of range", "");
    const Eigen::Vector2d a = vertices.row(F(f, 0)).head<2>(), b = vertices.row(F(f, 1)).head<2>(),
                          c = vertices.row(F(f, 2)).head<2>();
    const Eigen::Vector2d u = b - a, v = c - a;
    if (!(u.x() * v.y() - u.y() * v.x() > 1e-14 * std::max(u.squaredNorm(), v.squaredNorm())))
      throw InputError(kSource, "faces[" + std::to_string(f) + "]", "the triangle is degenerate or clockwise in plan",
                       "give non-degenerate counter-clockwise triangles");
  }
  try {
    return triangle_edge_topology(F, num_vertices);
  } catch (const std::invalid_argument& error) {
    throw InputError(kSource, "faces", error.what(), "give a manifold, consistently counter-clockwise mesh");
  }
}

}  // namespace

double weights_from_mesh_objective(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& F,
                                   const std::vector<bool>& supported, const Eigen::VectorXd& loads,
                                   const Eigen::VectorXd& weights) {
  const TriangleEdgeTopology topology = triangle_edge_topology(F, static_cast<int>(vertices.rows()));
  const Eigen::MatrixX2d plan = vertices.leftCols<2>();
  const Eigen::VectorXd star = hodge_star_cotan(plan, F, weights, topology);
  Eigen::VectorXd residual = -loads;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    residual(i) += star(e) * (vertices(i, 2) - vertices(j, 2));
    residual(j) += star(e) * (vertices(j, 2) - vertices(i, 2));
  }
  double objective = 0;
  for (Eigen::Index v = 0; v < residual.size(); ++v)
    if (!supported[v]) objective += residual(v) * residual(v);
  return objective;
}

WeightsFromMeshResult weights_from_mesh(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& F,
                                        const std::vector<bool>& supported, const Eigen::VectorXd& loads,
                                        const WeightsFromMeshOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  const int num_vertices = static_cast<int>(vertices.rows());
  const TriangleEdgeTopology topology = checked_topology(vertices, F, supported, loads);
  const int num_edges = static_cast<int>(topology.edges.rows());
  const Eigen::MatrixX2d plan = vertices.leftCols<2>();
  const Eigen::VectorXd z = vertices.col(2);

  Eigen::VectorXd initial = Eigen::VectorXd::Zero(num_vertices);
  if (options.initial_weights.size() != 0) {
    if (options.initial_weights.size() != num_vertices || !options.initial_weights.allFinite())
      throw InputError(kSource, "weights", "the initial weights have the wrong size or are not finite",
                       "give one finite weight per vertex, or none");
    initial = options.initial_weights;
  }
  if (options.fixed_vertex < 0 || options.fixed_vertex >= num_vertices)
    throw InputError(kSource, "fixed_vertex", "out of range", "");

  // Every unsupported vertex must be interior (all edges with two triangles).
  // Vertices in no triangle (hidden ones) are left out of the fit.
  std::vector<int> unsupported, excluded;
  std::vector<bool> in_triangle(num_vertices, false);
  {
    std::vector<bool> on_boundary(num_vertices, false);
    for (Eigen::Index e = 0; e < num_edges; ++e)
      if (topology.is_boundary(e)) on_boundary[topology.edges(e, 0)] = on_boundary[topology.edges(e, 1)] = true;
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int c = 0; c < 3; ++c) in_triangle[F(f, c)] = true;
    for (int v = 0; v < num_vertices; ++v) {
      if (!in_triangle[v]) {
        excluded.push_back(v);
        continue;
      }
      if (supported[v]) continue;
      unsupported.push_back(v);  // interior, or on an unsupported (concave) boundary segment

    }
  }
  if (!in_triangle[options.fixed_vertex])
    throw InputError(kSource, "fixed_vertex", "the fixed vertex is in no triangle", "fix a vertex of the mesh");
  if (unsupported.empty())
    throw InputError(kSource, "supports", "every vertex is supported: there is nothing to fit",
                     "leave the interior vertices unsupported");

  // Gauge: the fixed vertex and two more, non-collinear with it.
  const int v0 = options.fixed_vertex;
  int v1 = -1, v2 = -1;
  double best = -1;
  for (int v = 0; v < num_vertices; ++v)
    if (in_triangle[v] && (plan.row(v) - plan.row(v0)).squaredNorm() > best)
      best = (plan.row(v) - plan.row(v0)).squaredNorm(), v1 = v;
  best = -1;
  const Eigen::RowVector2d axis = plan.row(v1) - plan.row(v0);
  for (int v = 0; v < num_vertices; ++v) {
    if (!in_triangle[v]) continue;
    const Eigen::RowVector2d d = plan.row(v) - plan.row(v0);
    const double area = std::abs(axis.x() * d.y() - axis.y() * d.x());
    if (area > best) best = area, v2 = v;
  }
  if (!(best > 1e-12 * axis.squaredNorm()))
    throw InputError(kSource, "vertices", "the plan positions are collinear", "give a 2D mesh");

  WeightsFromMeshResult result;
  result.pinned_vertices = {v0, v1, v2};
  result.edges = topology.edges;
  result.constrained.assign(num_edges, false);
  for (int e = 0; e < num_edges; ++e) result.constrained[e] = !topology.is_boundary(e);

  // Boundary segments (Sec. 3.4): unsupported boundary vertices must be
  // concave (InputError naming a convex one); each segment k adds the
  // variables (a_k, b_k, h_k) at parameter indices num_vertices + 3k + {0,1,2}.
  // Its open boundary edges are constrained like interior ones, their dual
  // edge ends at (a_k, b_k).
  const BoundaryConditions conditions = boundary_conditions(plan, initial, topology, supported, kSource);
  const int num_segments = static_cast<int>(conditions.segments.size());
  const int num_parameters = num_vertices + 3 * num_segments;
  for (int e = 0; e < num_edges; ++e)
    if (conditions.edge_segment[e] >= 0) result.constrained[e] = true;

  // star = star0 + J w (Eq. 5); equilibrium rows a_i . w + c_i.
  const Eigen::VectorXd star0 = hodge_star_cotan(plan, F, Eigen::VectorXd::Zero(num_vertices), topology);
  const Eigen::SparseMatrix<double, Eigen::RowMajor> jacobian = hodge_star_weight_jacobian(plan, F, topology);
  std::vector<std::vector<int>> incident(num_vertices);
  for (int e = 0; e < num_edges; ++e) {
    incident[topology.edges(e, 0)].push_back(e);
    incident[topology.edges(e, 1)].push_back(e);
  }
  auto to_row = [](double constant, const std::map<int, double>& terms) {
    AffineRow row;
    row.constant = constant;
    for (const auto& [v, c] : terms) {
      row.vertices.push_back(v);
      row.coefficients.push_back(c);
    }
    return row;
  };
  // star_e as an affine function of the parameters, times factor, added to
  // (constant, terms): Eq. 5 on interior edges; on an open segment edge the
  // Eq. 5 boundary term (weighted circumcentre to the bisector's foot) plus
  // the foot to (a_k, b_k) along e_perp: star = (c_left - c_right).e_perp / |e|^2.
  auto add_edge_star = [&](int e, double factor, double& constant, std::map<int, double>& terms) {
    constant += factor * star0(e);
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(jacobian, e); it; ++it)
      terms[static_cast<int>(it.col())] += factor * it.value();
    const int segment = conditions.edge_segment[e];
    if (segment < 0) return;
    const Eigen::Vector2d p_i = plan.row(topology.edges(e, 0)).transpose(), p_j = plan.row(topology.edges(e, 1)).transpose();
    const Eigen::Vector2d edge = p_j - p_i, perpendicular(-edge.y(), edge.x());
    const double sign = topology.edge_triangles(e, 0) >= 0 ? 1.0 : -1.0;  // triangle on the left: (a, b) is c_right
    const double scale = factor * sign / edge.squaredNorm();
    const Eigen::Vector2d start_point(conditions.segments[segment].a, conditions.segments[segment].b);
    constant += scale * (p_i - start_point).dot(perpendicular);  // the variables are offsets from (a0, b0)
    terms[num_vertices + 3 * segment] -= scale * perpendicular.x();
    terms[num_vertices + 3 * segment + 1] -= scale * perpendicular.y();
  };
  std::vector<AffineRow> equilibrium_rows;
  double load_scale = 0;
  std::vector<double> balancing_densities;
  for (int i : unsupported) {
    std::map<int, double> terms;
    double constant = -loads(i), height_differences = 0;
    for (int e : incident[i]) {
      const int j = topology.edges(e, 0) == i ? topology.edges(e, 1) : topology.edges(e, 0);
      const double dz = z(i) - z(j);
      height_differences += std::abs(dz);
      add_edge_star(e, dz, constant, terms);
    }
    equilibrium_rows.push_back(to_row(constant, terms));
    load_scale = std::max(load_scale, std::abs(loads(i)));
    if (height_differences > 0) balancing_densities.push_back(std::abs(loads(i)) / height_differences);
  }
  // Units: residuals over the largest load; stars over a typical force
  // density (a uniform one that would balance a typical vertex).
  if (!(load_scale > 0)) load_scale = 1;
  double star_scale = 0;
  if (!balancing_densities.empty()) {
    std::nth_element(balancing_densities.begin(), balancing_densities.begin() + balancing_densities.size() / 2,
                     balancing_densities.end());
    star_scale = balancing_densities[balancing_densities.size() / 2];
  }
  if (!(star_scale > 0) || !std::isfinite(star_scale)) star_scale = 1;
  result.force_density_scale = star_scale;
  const double margin = options.star_margin * star_scale;

  // Rows 0..#E-1: star_e >= margin (constrained edges); then one equality
  // row per vertex of every segment: its lifted point on the segment plane,
  // ((|p|^2 - w) / 2 - a x - b y - h) / weight_unit = 0 (weight_unit below).
  std::vector<AffineRow> constraint_rows(num_edges);
  std::vector<char> is_constraint(num_edges, 0), is_equality(num_edges, 0);
  for (int e = 0; e < num_edges; ++e) {
    if (!result.constrained[e]) continue;
    std::map<int, double> terms;
    double constant = -margin;
    add_edge_star(e, 1.0, constant, terms);
    for (auto& term : terms) term.second /= star_scale;
    constraint_rows[e] = to_row(constant / star_scale, terms);
    is_constraint[e] = 1;
  }

  // Ceres optimises scaled weights u = w / weight_unit, weight_unit = mean
  // squared edge length x star scale, so that a unit change of u changes a
  // star by about one star scale: Ceres' absolute tolerances then mean the
  // same at every plan size and load level.
  double mean_squared_length = 0;
  for (int e = 0; e < num_edges; ++e)
    mean_squared_length += (plan.row(topology.edges(e, 1)) - plan.row(topology.edges(e, 0))).squaredNorm();
  mean_squared_length /= num_edges;
  const double weight_unit = mean_squared_length * star_scale;
  // (a_k, b_k) is a power-diagram point: in units of mean edge length x star scale; h_k like a weight.
  const double point_unit = std::sqrt(mean_squared_length) * star_scale;
  auto unit_of = [&](int parameter) {
    return parameter < num_vertices || (parameter - num_vertices) % 3 == 2 ? weight_unit : point_unit;
  };
  // The segment variables are offsets from the initial tuples (a0, b0, h0),
  // and each plane row's value at the start is summed in long double: the
  // lifted points are O(|p|^2) while weights are often far smaller, and a
  // plain double sum would leave a round-off floor of eps |p|^2 / weight_unit.
  for (int k = 0; k < num_segments; ++k)
    for (int v : conditions.segments[k].vertices) {
      const Eigen::Vector2d p = plan.row(v).transpose();
      const BoundarySegment& segment = conditions.segments[k];
      const long double start_value =
          0.5L * ((long double)p.x() * p.x() + (long double)p.y() * p.y() - (long double)initial(v)) -
          (long double)segment.a * p.x() - (long double)segment.b * p.y() - (long double)segment.h;
      AffineRow row;
      // g = start_value / weight_unit - (w - w0) / (2 weight_unit) - (x da + y db + dh) / weight_unit
      row.constant = static_cast<double>(start_value / weight_unit + 0.5L * (long double)initial(v) / weight_unit);
      row.vertices = {v, num_vertices + 3 * k, num_vertices + 3 * k + 1, num_vertices + 3 * k + 2};
      row.coefficients = {-0.5 / weight_unit, -p.x() / weight_unit, -p.y() / weight_unit, -1.0 / weight_unit};
      constraint_rows.push_back(row);
      is_constraint.push_back(1);
      is_equality.push_back(1);
    }
  const int num_constraints = static_cast<int>(constraint_rows.size());
  for (std::vector<AffineRow>* rows : {&equilibrium_rows, &constraint_rows})
    for (AffineRow& row : *rows)
      for (size_t k = 0; k < row.coefficients.size(); ++k) row.coefficients[k] *= unit_of(row.vertices[k]);

  // The Ceres problem, built once; multipliers and penalty are read through pointers.
  std::vector<double> weights(num_parameters);  // scaled weights, then scaled (a_k, b_k, h_k)
  for (int v = 0; v < num_vertices; ++v) weights[v] = initial(v) / weight_unit;
  // (segment offsets start at 0)
  std::vector<double> multipliers(num_constraints, 0.0);
  std::vector<char> frozen_active(is_equality);  // equality rows are always on
  double penalty = options.initial_penalty;
  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  auto blocks_of = [&](const AffineRow& row) {
    std::vector<double*> blocks;
    for (int v : row.vertices) blocks.push_back(&weights[v]);
    return blocks;
  };
  for (const AffineRow& row : equilibrium_rows)
    problem.AddResidualBlock(new LinearResidual(row.constant, row.coefficients, 1.0 / load_scale), nullptr,
                             blocks_of(row));
  for (int e = 0; e < num_constraints; ++e)
    if (is_constraint[e])
      problem.AddResidualBlock(
          new HingeResidual(constraint_rows[e].constant, constraint_rows[e].coefficients, &multipliers[e], &penalty,
                            &frozen_active[e]),
          nullptr, blocks_of(constraint_rows[e]));
  std::vector<double> anchors = weights;
  // With segments, the default proximal weight held the last updates back
  // (objective stuck near 1e-20 on the concave-segment example): a smaller one.
  const double proximal_weight = num_segments > 0 ? options.proximal_weight_with_segments : options.proximal_weight;
  for (int v = 0; v < num_parameters; ++v)
    if (problem.HasParameterBlock(&weights[v]))
      problem.AddResidualBlock(new ProximalResidual(proximal_weight, &anchors[v]), nullptr, &weights[v]);
  for (int v : result.pinned_vertices)
    if (problem.HasParameterBlock(&weights[v])) problem.SetParameterBlockConstant(&weights[v]);

  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = options.max_ceres_iterations;
  // Ceres discards a step whose relative cost decrease is below
  // function_tolerance; the last ALM updates change the cost by ~1e-18
  // relative, so that test is effectively off (the step test ends solves).
  solver_options.function_tolerance = 1e-30;
  solver_options.gradient_tolerance = 1e-30;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.num_threads = 2;
  solver_options.initial_trust_region_radius = 1e12;  // each subproblem is linear: take the Gauss-Newton step
  solver_options.logging_type = ceres::SILENT;

  auto evaluate_row = [&](const AffineRow& row) {
    double value = row.constant;
    for (size_t k = 0; k < row.vertices.size(); ++k) value += row.coefficients[k] * weights[row.vertices[k]];
    return value;
  };
  auto normalised_objective = [&] {
    double sum = 0;
    for (const AffineRow& row : equilibrium_rows) sum += std::pow(evaluate_row(row) / load_scale, 2);
    return sum;
  };
  // The augmented Lagrangian (as Ceres counts cost, half the squares) with
  // the true active set.
  auto augmented_lagrangian = [&] {
    double sum = 0.5 * normalised_objective();
    for (int v = 0; v < num_parameters; ++v)
      if (problem.HasParameterBlock(&weights[v]) && !problem.IsParameterBlockConstant(&weights[v]))
        sum += 0.5 * proximal_weight * (weights[v] - anchors[v]) * (weights[v] - anchors[v]);
    for (int e = 0; e < num_constraints; ++e)
      if (is_constraint[e]) {
        const double shortfall = multipliers[e] / penalty - evaluate_row(constraint_rows[e]);
        if (shortfall > 0 || is_equality[e]) sum += 0.5 * penalty * shortfall * shortfall;
      }
    return sum;
  };
  auto freeze_active_set = [&] {
    bool changed = false;
    for (int e = 0; e < num_constraints; ++e) {
      if (!is_constraint[e] || is_equality[e]) continue;
      const double shortfall = multipliers[e] / penalty - evaluate_row(constraint_rows[e]);
      const char active = shortfall > 0;
      // An edge at the kink to round-off (degenerate: star exactly at the
      // margin with a zero multiplier) may flip without changing anything.
      changed |= active != frozen_active[e] && std::abs(shortfall) > 1e-13;
      frozen_active[e] = active;
    }
    return changed;
  };
  // Exact line search: along u + t d the augmented Lagrangian is a convex,
  // C^1, piecewise-quadratic function of t (every row is affine in t), so
  // its minimiser is the root of the non-decreasing derivative, found by
  // bisection on precomputed row values and slopes (no Ceres call). Steps
  // beyond the Newton point (t > 1) are allowed, up to 16.
  auto exact_line_search = [&](const std::vector<double>& direction) {
    std::vector<double> values, slopes, factors;  // derivative = sum factor * max?(value + t slope) * slope
    std::vector<char> hinge;
    auto add_row = [&](const AffineRow& row, double scale, double factor, bool is_hinge) {
      double value = row.constant, slope = 0;
      for (size_t k = 0; k < row.vertices.size(); ++k) {
        value += row.coefficients[k] * weights[row.vertices[k]];
        slope += row.coefficients[k] * direction[row.vertices[k]];
      }
      values.push_back(scale * value);
      slopes.push_back(scale * slope);
      factors.push_back(factor);
      hinge.push_back(is_hinge);
    };
    for (const AffineRow& row : equilibrium_rows) add_row(row, 1.0 / load_scale, 1.0, false);
    for (int e = 0; e < num_constraints; ++e)
      if (is_constraint[e]) {
        AffineRow shortfall = constraint_rows[e];  // lambda / rho - g
        shortfall.constant = multipliers[e] / penalty - shortfall.constant;
        for (double& coefficient : shortfall.coefficients) coefficient = -coefficient;
        add_row(shortfall, 1.0, penalty, !is_equality[e]);
      }
    for (int v = 0; v < num_parameters; ++v)
      if (direction[v] != 0) {
        values.push_back(weights[v] - anchors[v]);
        slopes.push_back(direction[v]);
        factors.push_back(proximal_weight);
        hinge.push_back(false);
      }
    auto derivative = [&](double t) {
      double sum = 0;
      for (size_t k = 0; k < values.size(); ++k) {
        double value = values[k] + t * slopes[k];
        if (hinge[k] && value < 0) value = 0;
        sum += factors[k] * value * slopes[k];
      }
      return sum;
    };
    if (!(derivative(0) < 0)) return 0.0;
    double low = 0, high = 1;
    while (derivative(high) < 0 && high < 16) low = high, high *= 2;
    if (derivative(high) < 0) return high;
    for (int iteration = 0; iteration < 60; ++iteration) {
      const double middle = 0.5 * (low + high);
      (derivative(middle) < 0 ? low : high) = middle;
    }
    return 0.5 * (low + high);
  };
  // Minimises the augmented Lagrangian for the current multipliers and
  // penalty: semismooth Newton steps (one Ceres solve each, active set
  // frozen) with an exact line search on the true function. Finishes
  // when a full step leaves the active set unchanged: then the gradient of
  // the true function vanishes there. Returns false if Ceres fails.
  bool inner_converged = false;
  auto minimise_augmented_lagrangian = [&](std::string& failure) {
    inner_converged = true;
    int kink_restarts = 0;
    freeze_active_set();
    for (int step = 0; step < options.max_newton_steps; ++step) {
      ++result.newton_steps;
      const std::vector<double> start = weights;
      const double start_value = augmented_lagrangian();
      ceres::Solver::Summary summary;
      ceres::Solve(solver_options, &problem, &summary);
      result.inner_iterations += static_cast<int>(summary.iterations.size());
      if (!summary.IsSolutionUsable()) {
        failure = summary.message;
        return false;
      }
      const double predicted_decrease = start_value - summary.final_cost;
      std::vector<double> direction(num_parameters);
      for (int v = 0; v < num_parameters; ++v) direction[v] = weights[v] - start[v];
      weights = start;
      double step_length = exact_line_search(direction);
      for (int v = 0; v < num_parameters; ++v) weights[v] = start[v] + step_length * direction[v];
      if (!(augmented_lagrangian() <= start_value) || step_length <= 0) {
        // No descent measurable. A short step that ran into an edge frozen
        // inactive at the kink (star at the margin, zero multiplier) is kept
        // when it switches that edge on: the next Newton step sees it.
        if (step_length > 0) {
          const std::vector<char> before = frozen_active;
          freeze_active_set();
          if (frozen_active != before && ++kink_restarts <= options.max_newton_steps) continue;
        }
        weights = start;
        freeze_active_set();
        return true;
      }
      const bool changed = freeze_active_set();
      if (!changed && std::abs(step_length - 1) < 1e-9) return true;
      if (predicted_decrease <= 1e-15 * std::abs(start_value) + 1e-300 && !changed) return true;
    }
    inner_converged = false;  // out of Newton steps: the next update continues from here
    return true;
  };

  // Gradients below what residuals of 1e-8 of the largest load would give
  // count as zero (a mesh reproduced to round-off has no meaningful KKT ratio).
  double coefficient_scale = 0;
  for (const AffineRow& row : equilibrium_rows)
    for (double coefficient : row.coefficients) coefficient_scale = std::max(coefficient_scale, std::abs(coefficient));
  const double gradient_floor = 1e-8 * std::max(coefficient_scale / load_scale, 1e-300);
  bool converged = false;
  double previous_violation = std::numeric_limits<double>::infinity();
  double previous_objective = std::numeric_limits<double>::infinity();
  const double objective_floor = 1e-26 * static_cast<double>(unsupported.size());
  const double zero_objective = 1e-24 * static_cast<double>(unsupported.size());  // residuals ~1e-12 of the largest load
  for (int outer = 0; outer < options.max_outer_iterations; ++outer) {
    result.outer_iterations = outer + 1;
    std::string failure;
    if (!minimise_augmented_lagrangian(failure)) {
      result.message = "Ceres failed in update " + std::to_string(outer + 1) + ": " + failure;
      break;
    }
    double violation = 0;
    for (int e = 0; e < num_constraints; ++e) {
      if (!is_constraint[e]) continue;
      const double g = evaluate_row(constraint_rows[e]);
      if (is_equality[e]) {
        violation = std::max(violation, std::abs(g));
        multipliers[e] -= penalty * g;
      } else {
        violation = std::max(violation, -g);
        multipliers[e] = std::max(0.0, multipliers[e] - penalty * g);
      }
    }
    anchors = weights;
    const double objective = normalised_objective();
    // KKT stationarity of the normalised problem, grad f = sum_e lambda_e grad g_e
    // over the free weights: measures how exactly Ceres solved the update.
    std::vector<double> objective_gradient(num_parameters, 0.0), constraint_gradient(num_parameters, 0.0);
    for (const AffineRow& row : equilibrium_rows) {
      const double r = evaluate_row(row) / load_scale;
      for (size_t k = 0; k < row.vertices.size(); ++k)
        objective_gradient[row.vertices[k]] += r * row.coefficients[k] / load_scale;
    }
    for (int e = 0; e < num_constraints; ++e)
      if (is_constraint[e] && multipliers[e] != 0)
        for (size_t k = 0; k < constraint_rows[e].vertices.size(); ++k)
          constraint_gradient[constraint_rows[e].vertices[k]] += multipliers[e] * constraint_rows[e].coefficients[k];
    double stationarity = 0, gradient_size = gradient_floor;
    for (int v = 0; v < num_parameters; ++v) {
      if (v == v0 || v == v1 || v == v2) continue;
      stationarity = std::max(stationarity, std::abs(objective_gradient[v] - constraint_gradient[v]));
      gradient_size = std::max({gradient_size, std::abs(objective_gradient[v]), std::abs(constraint_gradient[v])});
    }
    result.kkt_residual = stationarity / gradient_size;
    if (options.verbose)
      std::fprintf(stderr, "weights_from_mesh: update %d penalty %.3g violation %.3g objective %.12g kkt %.3g, %d Ceres solves, %d Ceres iterations so far\n",
                   outer + 1, penalty, violation, objective, result.kkt_residual, result.newton_steps, result.inner_iterations);
    const bool stalled = std::abs(objective - previous_objective) <=
                         options.objective_tolerance * objective + objective_floor;
    // Feasible and either a KKT point, or with the objective at round-off
    // (zero is its global minimum: the mesh is reproduced).
    const bool reproduced = objective <= zero_objective;
    if (violation <= options.constraint_tolerance &&
        (reproduced || (inner_converged && stalled && result.kkt_residual <= options.kkt_tolerance))) {
      converged = true;
      break;
    }
    // Grow the penalty only after an exact minimisation that did not cut
    // the violation enough (an unfinished one is simply continued).
    if (inner_converged && violation > options.constraint_tolerance && violation > 0.25 * previous_violation) penalty = std::min(penalty * options.penalty_growth, options.max_penalty);
    previous_violation = violation;
    previous_objective = objective;
  }
  result.final_penalty = penalty;

  // Report, from Eq. 5 directly.
  result.weights = weight_unit * Eigen::Map<const Eigen::VectorXd>(weights.data(), num_vertices);
  for (int v : result.pinned_vertices) result.weights(v) = initial(v);  // exactly, not via the scaling
  // Excluded vertices inside a triangle get a weight that keeps them hidden:
  // their lifted point (p, (|p|^2 - w) / 2) a little above the plane of the
  // triangle's lifted corners.
  result.excluded_vertices = excluded;
  for (int v : excluded) {
    const Eigen::Vector2d p = plan.row(v).transpose();
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const Eigen::Vector2d a = plan.row(F(f, 0)), b = plan.row(F(f, 1)), c = plan.row(F(f, 2));
      const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      const double beta = ((p - a).x() * (c - a).y() - (p - a).y() * (c - a).x()) / area;
      const double gamma = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
      const double alpha = 1 - beta - gamma;
      if (alpha < -1e-12 || beta < -1e-12 || gamma < -1e-12) continue;
      auto lifted = [&](int corner) {
        const int k = F(f, corner);
        return 0.5 * (plan.row(k).squaredNorm() - result.weights(k));
      };
      const double plane = alpha * lifted(0) + beta * lifted(1) + gamma * lifted(2);
      result.weights(v) = p.squaredNorm() - 2 * plane - 0.01 * mean_squared_length;
      break;
    }
  }
  result.hodge_stars = hodge_star_cotan(plan, F, result.weights, topology);
  // Segment tuples, and the stars of open segment edges measured to (a_k, b_k).
  for (int k = 0; k < num_segments; ++k) {
    const BoundarySegment& segment = conditions.segments[k];
    WeightsFromMeshResult::Segment fitted;
    fitted.vertices = segment.vertices;
    fitted.closed = segment.closed;
    fitted.a = segment.a + point_unit * weights[num_vertices + 3 * k];
    fitted.b = segment.b + point_unit * weights[num_vertices + 3 * k + 1];
    fitted.h = segment.h + weight_unit * weights[num_vertices + 3 * k + 2];
    for (int v : segment.vertices)
      fitted.plane_misfit = std::max(fitted.plane_misfit,
                                     std::abs(0.5 * (plan.row(v).squaredNorm() - result.weights(v)) -
                                              fitted.a * plan(v, 0) - fitted.b * plan(v, 1) - fitted.h));
    result.max_segment_plane_misfit = std::max(result.max_segment_plane_misfit, fitted.plane_misfit);
    result.segments.push_back(fitted);
  }
  for (int e = 0; e < num_edges; ++e) {
    const int k = conditions.edge_segment[e];
    if (k < 0) continue;
    const Eigen::Vector2d p_i = plan.row(topology.edges(e, 0)).transpose(), p_j = plan.row(topology.edges(e, 1)).transpose();
    const Eigen::Vector2d edge = p_j - p_i, perpendicular(-edge.y(), edge.x());
    const Eigen::Vector2d point(result.segments[k].a, result.segments[k].b);
    const double sign = topology.edge_triangles(e, 0) >= 0 ? 1.0 : -1.0;
    result.hodge_stars(e) += sign * (p_i - point).dot(perpendicular) / edge.squaredNorm();
  }
  result.min_hodge_star = std::numeric_limits<double>::infinity();
  for (int e = 0; e < num_edges; ++e) {
    if (!result.constrained[e]) continue;
    result.min_hodge_star = std::min(result.min_hodge_star, result.hodge_stars(e));
    result.constraint_violation = std::max(result.constraint_violation, -result.hodge_stars(e));
    result.num_active_edges += multipliers[e] > 0;
  }
  if (!std::isfinite(result.min_hodge_star)) result.min_hodge_star = 0;
  Eigen::VectorXd residual = -loads;
  for (int e = 0; e < num_edges; ++e) {
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    residual(i) += result.hodge_stars(e) * (z(i) - z(j));
    residual(j) += result.hodge_stars(e) * (z(j) - z(i));
  }
  double load_squares = 0;
  for (int i : unsupported) {
    result.objective += residual(i) * residual(i);
    load_squares += loads(i) * loads(i);
    result.max_equilibrium_residual = std::max(result.max_equilibrium_residual, std::abs(residual(i)));
  }
  result.relative_objective = load_squares > 0 ? result.objective / load_squares : result.objective;
  result.max_relative_equilibrium_residual = result.max_equilibrium_residual / load_scale;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();

  if (!result.weights.allFinite()) {
    result.weights = initial;
    result.success = false;
    result.message = "the fit produced non-finite weights";
    return result;
  }
  if (result.constraint_violation > 0) {
    result.message = "after " + std::to_string(result.outer_iterations) + " updates, " +
                     "the Hodge star is still negative on some edge (min " + std::to_string(result.min_hodge_star) +
                     "): the triangulation may not be regular for any weights";
  } else if (!converged && result.message.empty()) {
    result.message = "the augmented-Lagrangian loop did not converge in " +
                     std::to_string(options.max_outer_iterations) + " updates";
  } else if (converged) {
    result.success = true;
    result.message = result.relative_objective <= 1e-20
                         ? "the mesh is reproduced: its triangulation is regular for the fitted weights"
                         : "best fit: the vertical equilibrium is met in the least-squares sense with " +
                               std::to_string(result.num_active_edges) + " edges at star = 0";
  }
  return result;
}

}  // namespace voussoir
