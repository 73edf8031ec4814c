// The only translation unit of voussoir_power that includes Ceres for the
// weight fit (Ceres compiles slowly; keep it out of headers).

#include "core/power/weights_from_mesh.h"

#include <ceres/ceres.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "core/input_error.h"
#include "core/power/boundary_conditions.h"
#include "core/power/hodge_star.h"
#include "core/power/weight_fit_qp.h"
#include "core/power/weight_fit_report.h"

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
// constant. Freezing the set during one Newton step makes every residual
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


// The augmented-Lagrangian method of the header on a ScaledFit: the Ceres
// problem is built once (multipliers, penalty, active flags and proximal
// anchors are read through pointers into this object, which therefore never
// moves); run() is the outer loop of multiplier and penalty updates.
class AugmentedLagrangianFit {
 public:
  AugmentedLagrangianFit(const ScaledFit& fit, std::vector<double> start, const std::vector<int>& pinned,
                         double proximal_weight, const WeightsFromMeshOptions& options)
      : fit_(fit),
        options_(options),
        pinned_(pinned),
        proximal_weight_(proximal_weight),
        weights_(std::move(start)),
        multipliers_(fit.constraint_rows.size(), 0.0),
        frozen_active_(fit.is_equality),  // equality rows are always on
        penalty_(options.initial_penalty) {
    const int num_constraints = static_cast<int>(fit.constraint_rows.size());
    auto blocks_of = [&](const AffineRow& row) {
      std::vector<double*> blocks;
      for (int v : row.vertices) blocks.push_back(&weights_[v]);
      return blocks;
    };
    for (const AffineRow& row : fit.equilibrium_rows)
      problem_.AddResidualBlock(new LinearResidual(row.constant, row.coefficients, 1.0 / fit.load_scale), nullptr,
                                blocks_of(row));
    for (int e = 0; e < num_constraints; ++e)
      if (fit.is_constraint[e])
        problem_.AddResidualBlock(new HingeResidual(fit.constraint_rows[e].constant, fit.constraint_rows[e].coefficients,
                                                    &multipliers_[e], &penalty_, &frozen_active_[e]),
                                  nullptr, blocks_of(fit.constraint_rows[e]));
    anchors_ = weights_;
    for (int v = 0; v < fit.num_parameters; ++v)
      if (problem_.HasParameterBlock(&weights_[v]))
        problem_.AddResidualBlock(new ProximalResidual(proximal_weight_, &anchors_[v]), nullptr, &weights_[v]);
    for (int v : pinned_)
      if (problem_.HasParameterBlock(&weights_[v])) problem_.SetParameterBlockConstant(&weights_[v]);

    // Ceres evaluates the residuals and the Jacobian over the free weights;
    // the column of every parameter block in that Jacobian:
    free_column_.assign(fit.num_parameters, -1);
    for (int v = 0; v < fit.num_parameters; ++v)
      if (problem_.HasParameterBlock(&weights_[v]) && !problem_.IsParameterBlockConstant(&weights_[v])) {
        free_column_[v] = static_cast<int>(evaluate_options_.parameter_blocks.size());
        evaluate_options_.parameter_blocks.push_back(&weights_[v]);
      }
    evaluate_options_.num_threads = 2;
  }

  // Multiplier and penalty updates until feasible and stationary (or the
  // budget is spent); fills the counters, kkt_residual and, when Ceres fails,
  // the message of result. True when converged.
  bool run(int num_unsupported, WeightsFromMeshResult& result);

  const std::vector<double>& weights() const { return weights_; }
  const std::vector<double>& multipliers() const { return multipliers_; }
  double penalty() const { return penalty_; }

 private:
  double evaluate_row(const AffineRow& row) const {
    double value = row.constant;
    for (size_t k = 0; k < row.vertices.size(); ++k) value += row.coefficients[k] * weights_[row.vertices[k]];
    return value;
  }
  // max_i |residual_i| / largest load over the fitted vertices.
  double max_relative_residual() const {
    double largest = 0;
    for (const AffineRow& row : fit_.equilibrium_rows)
      largest = std::max(largest, std::abs(evaluate_row(row)) / fit_.load_scale);
    return largest;
  }
  double normalised_objective() const {
    double sum = 0;
    for (const AffineRow& row : fit_.equilibrium_rows) sum += std::pow(evaluate_row(row) / fit_.load_scale, 2);
    return sum;
  }
  double augmented_lagrangian() const;
  bool freeze_active_set();
  double exact_line_search(const std::vector<double>& direction) const;
  bool minimise_augmented_lagrangian(std::string& failure, WeightsFromMeshResult& result);
  double kkt_residual(double gradient_floor) const;

  const ScaledFit& fit_;
  const WeightsFromMeshOptions& options_;
  const std::vector<int> pinned_;
  const double proximal_weight_;
  std::vector<double> weights_;  // scaled weights, then scaled (a_k, b_k, h_k) offsets (starting at 0)
  std::vector<double> multipliers_;
  std::vector<char> frozen_active_;
  double penalty_;
  std::vector<double> anchors_;
  bool inner_converged_ = false;
  ceres::Problem problem_;
  ceres::Problem::EvaluateOptions evaluate_options_;
  std::vector<int> free_column_;  // #parameters: column in the Jacobian, -1 when pinned
  // The Gauss-Newton matrix J^T J has the same pattern at every step (a
  // hinge switched off has zero, not absent, Jacobian entries): its
  // symbolic analysis (fill-reducing ordering, elimination tree) is done
  // once and kept; every Newton step is one numeric factorisation.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> cholesky_;
  std::vector<Eigen::SparseMatrix<double>::StorageIndex> analysed_pattern_;
  bool gauss_newton_step(std::vector<double>& direction, double& predicted_cost, std::string& failure);
};

// The Gauss-Newton step of the augmented Lagrangian with the frozen active
// set (then every residual is affine, so this is its exact minimiser):
// J^T J d = -J^T r from Ceres' residuals r and Jacobian J at the current
// weights. predicted_cost: |r + J d|^2 / 2. False (with a message) when the
// evaluation or the factorisation fails.
bool AugmentedLagrangianFit::gauss_newton_step(std::vector<double>& direction, double& predicted_cost,
                                               std::string& failure) {
  double cost = 0;
  std::vector<double> residuals;
  ceres::CRSMatrix crs;
  if (!problem_.Evaluate(evaluate_options_, &cost, &residuals, nullptr, &crs)) {
    failure = "Ceres could not evaluate the residuals";
    return false;
  }
  using Sparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  const Eigen::Map<const Sparse> jacobian(crs.num_rows, crs.num_cols, static_cast<Eigen::Index>(crs.values.size()),
                                          crs.rows.data(), crs.cols.data(), crs.values.data());
  const Eigen::Map<const Eigen::VectorXd> r(residuals.data(), static_cast<Eigen::Index>(residuals.size()));
  const Eigen::SparseMatrix<double> normal = Eigen::SparseMatrix<double>(jacobian.transpose()) * jacobian;
  const std::vector<Eigen::SparseMatrix<double>::StorageIndex> pattern(
      normal.innerIndexPtr(), normal.innerIndexPtr() + normal.nonZeros());
  if (pattern != analysed_pattern_) {
    cholesky_.analyzePattern(normal);
    analysed_pattern_ = pattern;
  }
  cholesky_.factorize(normal);
  if (cholesky_.info() != Eigen::Success) {
    failure = "the Gauss-Newton matrix is not positive definite";
    return false;
  }
  const Eigen::VectorXd step = cholesky_.solve(-(jacobian.transpose() * r));
  if (!step.allFinite()) {
    failure = "the Gauss-Newton step is not finite";
    return false;
  }
  predicted_cost = 0.5 * (r + jacobian * step).squaredNorm();
  direction.assign(fit_.num_parameters, 0.0);
  for (int v = 0; v < fit_.num_parameters; ++v)
    if (free_column_[v] >= 0) direction[v] = step(free_column_[v]);
  return true;
}

// The augmented Lagrangian (as Ceres counts cost, half the squares) with
// the true active set.
double AugmentedLagrangianFit::augmented_lagrangian() const {
  double sum = 0.5 * normalised_objective();
  for (int v = 0; v < fit_.num_parameters; ++v)
    if (problem_.HasParameterBlock(&weights_[v]) && !problem_.IsParameterBlockConstant(&weights_[v]))
      sum += 0.5 * proximal_weight_ * (weights_[v] - anchors_[v]) * (weights_[v] - anchors_[v]);
  for (size_t e = 0; e < fit_.constraint_rows.size(); ++e)
    if (fit_.is_constraint[e]) {
      const double shortfall = multipliers_[e] / penalty_ - evaluate_row(fit_.constraint_rows[e]);
      if (shortfall > 0 || fit_.is_equality[e]) sum += 0.5 * penalty_ * shortfall * shortfall;
    }
  return sum;
}

// Freezes the active set {lambda / rho - g > 0} of the inequality rows; true
// when it changed.
bool AugmentedLagrangianFit::freeze_active_set() {
  bool changed = false;
  for (size_t e = 0; e < fit_.constraint_rows.size(); ++e) {
    if (!fit_.is_constraint[e] || fit_.is_equality[e]) continue;
    const double shortfall = multipliers_[e] / penalty_ - evaluate_row(fit_.constraint_rows[e]);
    const char active = shortfall > 0;
    // An edge at the kink to round-off (degenerate: star exactly at the
    // margin with a zero multiplier) may flip without changing anything.
    changed |= active != frozen_active_[e] && std::abs(shortfall) > 1e-13;
    frozen_active_[e] = active;
  }
  return changed;
}

// Exact line search: along u + t d the augmented Lagrangian is a convex,
// C^1, piecewise-quadratic function of t (every row is affine in t), so
// its minimiser is the root of the non-decreasing derivative, found by
// bisection on precomputed row values and slopes (no Ceres call). Steps
// beyond the Newton point (t > 1) are allowed, up to 16.
double AugmentedLagrangianFit::exact_line_search(const std::vector<double>& direction) const {
  std::vector<double> values, slopes, factors;  // derivative = sum factor * max?(value + t slope) * slope
  std::vector<char> hinge;
  auto add_row = [&](const AffineRow& row, double scale, double factor, bool is_hinge) {
    double value = row.constant, slope = 0;
    for (size_t k = 0; k < row.vertices.size(); ++k) {
      value += row.coefficients[k] * weights_[row.vertices[k]];
      slope += row.coefficients[k] * direction[row.vertices[k]];
    }
    values.push_back(scale * value);
    slopes.push_back(scale * slope);
    factors.push_back(factor);
    hinge.push_back(is_hinge);
  };
  for (const AffineRow& row : fit_.equilibrium_rows) add_row(row, 1.0 / fit_.load_scale, 1.0, false);
  for (size_t e = 0; e < fit_.constraint_rows.size(); ++e)
    if (fit_.is_constraint[e]) {
      AffineRow shortfall = fit_.constraint_rows[e];  // lambda / rho - g
      shortfall.constant = multipliers_[e] / penalty_ - shortfall.constant;
      for (double& coefficient : shortfall.coefficients) coefficient = -coefficient;
      add_row(shortfall, 1.0, penalty_, !fit_.is_equality[e]);
    }
  for (int v = 0; v < fit_.num_parameters; ++v)
    if (direction[v] != 0) {
      values.push_back(weights_[v] - anchors_[v]);
      slopes.push_back(direction[v]);
      factors.push_back(proximal_weight_);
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
}

// Minimises the augmented Lagrangian for the current multipliers and
// penalty: semismooth Newton steps (one Ceres evaluation and one numeric
// Cholesky each, active set frozen) with an exact line search on the true
// function. Finishes
// when a full step leaves the active set unchanged: then the gradient of
// the true function vanishes there. Returns false if a step fails.
bool AugmentedLagrangianFit::minimise_augmented_lagrangian(std::string& failure, WeightsFromMeshResult& result) {
  const int num_parameters = fit_.num_parameters;
  inner_converged_ = true;
  int kink_restarts = 0;
  freeze_active_set();
  for (int step = 0; step < options_.max_newton_steps; ++step) {
    ++result.newton_steps;
    ++result.inner_iterations;
    const std::vector<double> start = weights_;
    const double start_value = augmented_lagrangian();
    std::vector<double> direction;
    double predicted_cost = 0;
    if (!gauss_newton_step(direction, predicted_cost, failure)) return false;
    const double predicted_decrease = start_value - predicted_cost;
    double step_length = exact_line_search(direction);
    for (int v = 0; v < num_parameters; ++v) weights_[v] = start[v] + step_length * direction[v];
    if (!(augmented_lagrangian() <= start_value) || step_length <= 0) {
      // No descent measurable. A short step that ran into an edge frozen
      // inactive at the kink (star at the margin, zero multiplier) is kept
      // when it switches that edge on: the next Newton step sees it.
      if (step_length > 0) {
        const std::vector<char> before = frozen_active_;
        freeze_active_set();
        if (frozen_active_ != before && ++kink_restarts <= options_.max_newton_steps) continue;
      }
      weights_ = start;
      freeze_active_set();
      return true;
    }
    const bool changed = freeze_active_set();
    if (!changed && std::abs(step_length - 1) < 1e-9) return true;
    if (predicted_decrease <= 1e-15 * std::abs(start_value) + 1e-300 && !changed) return true;
  }
  inner_converged_ = false;  // out of Newton steps: the next update continues from here
  return true;
}

// KKT stationarity of the normalised problem, grad f = sum_e lambda_e grad g_e
// over the free weights, relative to the larger gradient (at least
// gradient_floor): measures how exactly the update was solved.
double AugmentedLagrangianFit::kkt_residual(double gradient_floor) const {
  const int num_parameters = fit_.num_parameters;
  std::vector<double> objective_gradient(num_parameters, 0.0), constraint_gradient(num_parameters, 0.0);
  for (const AffineRow& row : fit_.equilibrium_rows) {
    const double r = evaluate_row(row) / fit_.load_scale;
    for (size_t k = 0; k < row.vertices.size(); ++k)
      objective_gradient[row.vertices[k]] += r * row.coefficients[k] / fit_.load_scale;
  }
  for (size_t e = 0; e < fit_.constraint_rows.size(); ++e)
    if (fit_.is_constraint[e] && multipliers_[e] != 0)
      for (size_t k = 0; k < fit_.constraint_rows[e].vertices.size(); ++k)
        constraint_gradient[fit_.constraint_rows[e].vertices[k]] +=
            multipliers_[e] * fit_.constraint_rows[e].coefficients[k];
  double stationarity = 0, gradient_size = gradient_floor;
  for (int v = 0; v < num_parameters; ++v) {
    if (std::find(pinned_.begin(), pinned_.end(), v) != pinned_.end()) continue;
    stationarity = std::max(stationarity, std::abs(objective_gradient[v] - constraint_gradient[v]));
    gradient_size = std::max({gradient_size, std::abs(objective_gradient[v]), std::abs(constraint_gradient[v])});
  }
  return stationarity / gradient_size;
}

bool AugmentedLagrangianFit::run(int num_unsupported, WeightsFromMeshResult& result) {
  // Gradients below what residuals of 1e-8 of the largest load would give
  // count as zero (a mesh reproduced to round-off has no meaningful KKT ratio).
  double coefficient_scale = 0;
  for (const AffineRow& row : fit_.equilibrium_rows)
    for (double coefficient : row.coefficients) coefficient_scale = std::max(coefficient_scale, std::abs(coefficient));
  const double gradient_floor = 1e-8 * std::max(coefficient_scale / fit_.load_scale, 1e-300);
  double previous_violation = std::numeric_limits<double>::infinity();
  double previous_objective = std::numeric_limits<double>::infinity();
  const double objective_floor = 1e-26 * static_cast<double>(num_unsupported);
  const double zero_objective = 1e-24 * static_cast<double>(num_unsupported);  // residuals ~1e-12 of the largest load
  for (int outer = 0; outer < options_.max_outer_iterations; ++outer) {
    result.outer_iterations = outer + 1;
    std::string failure;
    if (!minimise_augmented_lagrangian(failure, result)) {
      result.message = "a Newton step failed in update " + std::to_string(outer + 1) + ": " + failure;
      return false;
    }
    // violation: max(0, -g) (|g| for equalities); complementarity (printed
    // with --verbose): the ALM measure max |min(g, lambda / rho)|, which is
    // also |lambda_new - lambda_old| / rho.
    double violation = 0, complementarity = 0;
    for (size_t e = 0; e < fit_.constraint_rows.size(); ++e) {
      if (!fit_.is_constraint[e]) continue;
      const double g = evaluate_row(fit_.constraint_rows[e]);
      if (fit_.is_equality[e]) {
        violation = std::max(violation, std::abs(g));
        complementarity = std::max(complementarity, std::abs(g));
        multipliers_[e] -= penalty_ * g;
      } else {
        violation = std::max(violation, -g);
        complementarity = std::max(complementarity, std::abs(std::min(g, multipliers_[e] / penalty_)));
        multipliers_[e] = std::max(0.0, multipliers_[e] - penalty_ * g);
      }
    }
    anchors_ = weights_;
    const double objective = normalised_objective();
    const double residual = max_relative_residual();
    result.kkt_residual = kkt_residual(gradient_floor);
    if (options_.verbose)
      std::fprintf(stderr, "weights_from_mesh: update %d penalty %.3g violation %.3g complementarity %.3g objective %.12g max relative residual %.3g kkt %.3g, %d Newton steps (Ceres evaluations), %d so far\n",
                   outer + 1, penalty_, violation, complementarity, objective, residual, result.kkt_residual, result.newton_steps,
                   result.inner_iterations);
    const bool stalled = std::abs(objective - previous_objective) <=
                         options_.objective_tolerance * objective + objective_floor;
    // Reproduced: the objective at round-off, or every residual within
    // reproduction_tolerance of the largest load and the objective no longer
    // halving per update; with every star >= half the margin, so > 0. A
    // best-fit result has many edges at star = 0 (its q >= 0 bounds are
    // active), which the margin lifts: that leaves residuals of the margin's
    // order at a degenerate KKT point, whose stationarity ratio is round-off
    // and where feasibility to 1e-10 stalls, so neither test below passes.
    // Otherwise (a mesh no weights balance): feasible and a KKT point.
    const bool reproduced =
        (objective <= zero_objective || (residual <= options_.reproduction_tolerance && objective > 0.5 * previous_objective)) &&
        violation <= 0.5 * options_.star_margin;
    if (reproduced || (violation <= options_.constraint_tolerance && inner_converged_ && stalled &&
                       result.kkt_residual <= options_.kkt_tolerance))
      return true;
    // Grow the penalty only after an exact minimisation that did not cut
    // the violation enough (an unfinished one is simply continued), not when
    // the complementarity measure stalls (docs/power-diagrams.md).
    if (inner_converged_ && violation > options_.constraint_tolerance && violation > 0.25 * previous_violation)
      penalty_ = std::min(penalty_ * options_.penalty_growth, options_.max_penalty);
    previous_violation = violation;
    previous_objective = objective;
  }
  return false;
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
  const FitVertices fit_vertices = classify_fit_vertices(F, supported, options.fixed_vertex);

  WeightsFromMeshResult result;
  result.pinned_vertices = gauge_vertices(plan, fit_vertices.in_triangle, options.fixed_vertex);
  result.edges = topology.edges;
  result.constrained.assign(num_edges, false);
  for (int e = 0; e < num_edges; ++e) result.constrained[e] = !topology.is_boundary(e);

  // Boundary segments (Liu Sec. 3.4): unsupported boundary vertices must be
  // concave (InputError naming a convex one); each segment k adds the
  // variables (a_k, b_k, h_k). Its open boundary edges are constrained like
  // interior ones, their dual edge ends at (a_k, b_k).
  const BoundaryConditions conditions = boundary_conditions(plan, initial, topology, supported, kSource);
  const int num_segments = static_cast<int>(conditions.segments.size());
  for (int e = 0; e < num_edges; ++e)
    if (conditions.edge_segment[e] >= 0) result.constrained[e] = true;

  const ScaledFit fit = scaled_fit(plan, z, F, topology, conditions, fit_vertices.unsupported, result.constrained,
                                   loads, initial, options.star_margin);
  result.force_density_scale = fit.star_scale;

  std::vector<double> start(fit.num_parameters, 0.0);  // segment offsets start at 0
  for (int v = 0; v < num_vertices; ++v) start[v] = initial(v) / fit.weight_unit;
  const double proximal_weight = num_segments > 0 ? options.proximal_weight_with_segments : options.proximal_weight;
  AugmentedLagrangianFit solver(fit, std::move(start), result.pinned_vertices, proximal_weight, options);
  const bool converged = solver.run(static_cast<int>(fit_vertices.unsupported.size()), result);
  result.final_penalty = solver.penalty();

  // Report, from Liu Eq. 5 directly.
  result.weights = fit.weight_unit * Eigen::Map<const Eigen::VectorXd>(solver.weights().data(), num_vertices);
  for (int v : result.pinned_vertices) result.weights(v) = initial(v);  // exactly, not via the scaling
  result.excluded_vertices = fit_vertices.excluded;
  hide_excluded_vertices(plan, F, fit_vertices.excluded, fit.mean_squared_length, result.weights);
  result.hodge_stars = hodge_star_cotan(plan, F, result.weights, topology);
  report_segments(plan, topology, conditions, fit, solver.weights(), result);
  report_fit_quality(topology, z, loads, fit_vertices.unsupported, solver.multipliers(), fit.load_scale, result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();

  if (!result.weights.allFinite()) {
    result.weights = initial;
    result.success = false;
    result.message = "the fit produced non-finite weights";
    return result;
  }
  set_status(converged, options, result);
  return result;
}

}  // namespace voussoir
