// The only translation unit of the weight fit that includes Ceres (Ceres
// compiles slowly; keep it out of headers).

#include "core/power/augmented_lagrangian_fit.h"

#include <ceres/ceres.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace voussoir {
namespace {

// constant + sum_k coefficient_k u_{vertex_k}
double row_value(const AffineRow& row, const std::vector<double>& parameters) {
  double value = row.constant;
  for (size_t k = 0; k < row.vertices.size(); ++k) value += row.coefficients[k] * parameters[row.vertices[k]];
  return value;
}

// sum_i (r_i / load_scale)^2 over the equilibrium rows.
double normalised_objective(const ScaledFit& fit, const std::vector<double>& parameters) {
  double sum = 0;
  for (const AffineRow& row : fit.equilibrium_rows) sum += std::pow(row_value(row, parameters) / fit.load_scale, 2);
  return sum;
}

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

// The method of the header on a ScaledFit: the Ceres problem is built once
// (multipliers, penalty, active flags and proximal anchors are read through
// pointers into this object, which therefore never moves); run() is the outer
// loop of multiplier and penalty updates.
class AugmentedLagrangianFit {
 public:
  AugmentedLagrangianFit(const ScaledFit& fit, std::vector<double> start, const std::vector<int>& pinned,
                         double proximal_weight, const WeightsFromMeshOptions& options)
      : fit_(fit),
        options_(options),
        pinned_(pinned),
        weights_(point_.parameters),
        multipliers_(point_.multipliers),
        anchors_(point_.anchors),
        penalty_(point_.penalty),
        frozen_active_(fit.is_equality) {  // equality rows are always on
    point_.parameters = std::move(start);
    point_.multipliers.assign(fit.constraint_rows.size(), 0.0);
    point_.penalty = options.initial_penalty;
    point_.proximal_weight = proximal_weight;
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
        problem_.AddResidualBlock(new ProximalResidual(proximal_weight, &anchors_[v]), nullptr, &weights_[v]);
    for (int v : pinned_)
      if (problem_.HasParameterBlock(&weights_[v])) problem_.SetParameterBlockConstant(&weights_[v]);

    // Ceres evaluates the residuals and the Jacobian over the free weights;
    // the column of every parameter block in that Jacobian:
    free_column_.assign(fit.num_parameters, -1);
    point_.free.assign(fit.num_parameters, 0);
    for (int v = 0; v < fit.num_parameters; ++v)
      if (problem_.HasParameterBlock(&weights_[v]) && !problem_.IsParameterBlockConstant(&weights_[v])) {
        free_column_[v] = static_cast<int>(evaluate_options_.parameter_blocks.size());
        evaluate_options_.parameter_blocks.push_back(&weights_[v]);
        point_.free[v] = 1;
      }
    evaluate_options_.num_threads = 2;
  }
  AugmentedLagrangianFit(const AugmentedLagrangianFit&) = delete;
  AugmentedLagrangianFit& operator=(const AugmentedLagrangianFit&) = delete;

  // Multiplier and penalty updates until feasible and stationary (or the
  // budget is spent); fills the counters, kkt_residual and, when Ceres fails,
  // the message of result. True when converged.
  bool run(int num_unsupported, WeightsFromMeshResult& result);

  const AugmentedLagrangianPoint& point() const { return point_; }

 private:
  double evaluate_row(const AffineRow& row) const { return row_value(row, weights_); }
  // max_i |residual_i| / largest load over the fitted vertices.
  double max_relative_residual() const {
    double largest = 0;
    for (const AffineRow& row : fit_.equilibrium_rows)
      largest = std::max(largest, std::abs(evaluate_row(row)) / fit_.load_scale);
    return largest;
  }
  double normalised_objective() const { return voussoir::normalised_objective(fit_, weights_); }
  bool freeze_active_set();
  bool minimise_augmented_lagrangian(std::string& failure, WeightsFromMeshResult& result);

  const ScaledFit& fit_;
  const WeightsFromMeshOptions& options_;
  const std::vector<int> pinned_;
  AugmentedLagrangianPoint point_;
  // Names of point_'s parts (Ceres reads them through pointers).
  std::vector<double>& weights_;  // scaled weights, then scaled (a_k, b_k, h_k) offsets (starting at 0)
  std::vector<double>& multipliers_;
  std::vector<double>& anchors_;
  double& penalty_;
  std::vector<char> frozen_active_;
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
    const double start_value = augmented_lagrangian(fit_, point_);
    std::vector<double> direction;
    double predicted_cost = 0;
    if (!gauss_newton_step(direction, predicted_cost, failure)) return false;
    const double predicted_decrease = start_value - predicted_cost;
    double step_length = exact_line_search(fit_, point_, direction);
    for (int v = 0; v < num_parameters; ++v) weights_[v] = start[v] + step_length * direction[v];
    if (!(augmented_lagrangian(fit_, point_) <= start_value) || step_length <= 0) {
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
    double kkt_resolution = 0;
    result.kkt_residual = kkt_residual(fit_, point_, gradient_floor, &kkt_resolution);
    if (options_.verbose)
      std::fprintf(stderr, "weights_from_mesh: update %d penalty %.3g violation %.3g complementarity %.3g objective %.12g max relative residual %.3g kkt %.3g (round-off %.3g), %d Newton steps (Ceres evaluations), %d so far\n",
                   outer + 1, penalty_, violation, complementarity, objective, residual, result.kkt_residual, kkt_resolution, result.newton_steps,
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
    // At the largest penalty a violation that an update does not cut is a
    // margin the active rows cannot all keep (their stars are tied); stars at
    // half the margin are still > 0, so that counts as feasible.
    const bool margin_stuck = penalty_ >= options_.max_penalty && violation > 0.25 * previous_violation &&
                              violation <= 0.5 * options_.star_margin;
    const bool feasible = violation <= options_.constraint_tolerance || margin_stuck;
    if (reproduced || (feasible && inner_converged_ && stalled &&
                       result.kkt_residual <= std::max(options_.kkt_tolerance, kkt_resolution)))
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

double augmented_lagrangian(const ScaledFit& fit, const AugmentedLagrangianPoint& point) {
  const std::vector<double>& u = point.parameters;
  double sum = 0.5 * normalised_objective(fit, u);
  for (int v = 0; v < fit.num_parameters; ++v)
    if (point.free[v]) sum += 0.5 * point.proximal_weight * (u[v] - point.anchors[v]) * (u[v] - point.anchors[v]);
  for (size_t e = 0; e < fit.constraint_rows.size(); ++e)
    if (fit.is_constraint[e]) {
      const double shortfall = point.multipliers[e] / point.penalty - row_value(fit.constraint_rows[e], u);
      if (shortfall > 0 || fit.is_equality[e]) sum += 0.5 * point.penalty * shortfall * shortfall;
    }
  return sum;
}

// Every row is affine in t, so the derivative is a sum over precomputed row
// values and slopes (no Ceres call).
double exact_line_search(const ScaledFit& fit, const AugmentedLagrangianPoint& point,
                         const std::vector<double>& direction) {
  std::vector<double> values, slopes, factors;  // derivative = sum factor * max?(value + t slope) * slope
  std::vector<char> hinge;
  auto add_row = [&](const AffineRow& row, double scale, double factor, bool is_hinge) {
    const double value = row_value(row, point.parameters);
    double slope = 0;
    for (size_t k = 0; k < row.vertices.size(); ++k) slope += row.coefficients[k] * direction[row.vertices[k]];
    values.push_back(scale * value);
    slopes.push_back(scale * slope);
    factors.push_back(factor);
    hinge.push_back(is_hinge);
  };
  for (const AffineRow& row : fit.equilibrium_rows) add_row(row, 1.0 / fit.load_scale, 1.0, false);
  for (size_t e = 0; e < fit.constraint_rows.size(); ++e)
    if (fit.is_constraint[e]) {
      AffineRow shortfall = fit.constraint_rows[e];  // lambda / rho - g
      shortfall.constant = point.multipliers[e] / point.penalty - shortfall.constant;
      for (double& coefficient : shortfall.coefficients) coefficient = -coefficient;
      add_row(shortfall, 1.0, point.penalty, !fit.is_equality[e]);
    }
  for (int v = 0; v < fit.num_parameters; ++v)
    if (direction[v] != 0) {
      values.push_back(point.parameters[v] - point.anchors[v]);
      slopes.push_back(direction[v]);
      factors.push_back(point.proximal_weight);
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

// Measures how exactly an update was solved.
double kkt_residual(const ScaledFit& fit, const AugmentedLagrangianPoint& point, double gradient_floor,
                    double* resolution) {
  const int num_parameters = fit.num_parameters;
  std::vector<double> objective_gradient(num_parameters, 0.0), constraint_gradient(num_parameters, 0.0);
  for (const AffineRow& row : fit.equilibrium_rows) {
    const double r = row_value(row, point.parameters) / fit.load_scale;
    for (size_t k = 0; k < row.vertices.size(); ++k)
      objective_gradient[row.vertices[k]] += r * row.coefficients[k] / fit.load_scale;
  }
  for (size_t e = 0; e < fit.constraint_rows.size(); ++e)
    if (fit.is_constraint[e] && point.multipliers[e] != 0)
      for (size_t k = 0; k < fit.constraint_rows[e].vertices.size(); ++k)
        constraint_gradient[fit.constraint_rows[e].vertices[k]] +=
            point.multipliers[e] * fit.constraint_rows[e].coefficients[k];
  // The stationarity a point rounded to doubles can reach: a row's value g
  // carries a round-off of a few ulps of its terms, and the multiplier update
  // lambda - rho g turns it into rho times that on the gradient.
  std::vector<double> roundoff(num_parameters, 0.0);
  if (resolution)
    for (size_t e = 0; e < fit.constraint_rows.size(); ++e) {
      if (!fit.is_constraint[e] || point.multipliers[e] == 0) continue;
      const AffineRow& row = fit.constraint_rows[e];
      double size = std::abs(row.constant);
      for (size_t k = 0; k < row.vertices.size(); ++k)
        size += std::abs(row.coefficients[k] * point.parameters[row.vertices[k]]);
      const double error = 8 * std::numeric_limits<double>::epsilon() * point.penalty * size;
      for (size_t k = 0; k < row.vertices.size(); ++k) roundoff[row.vertices[k]] += error * std::abs(row.coefficients[k]);
    }
  double stationarity = 0, gradient_size = gradient_floor, largest_roundoff = 0;
  for (int v = 0; v < num_parameters; ++v) {
    if (!point.free[v]) continue;
    stationarity = std::max(stationarity, std::abs(objective_gradient[v] - constraint_gradient[v]));
    gradient_size = std::max({gradient_size, std::abs(objective_gradient[v]), std::abs(constraint_gradient[v])});
    largest_roundoff = std::max(largest_roundoff, roundoff[v]);
  }
  if (resolution) *resolution = largest_roundoff / gradient_size;
  return stationarity / gradient_size;
}

AugmentedLagrangianSolution augmented_lagrangian_fit(const ScaledFit& fit, std::vector<double> start,
                                                     const std::vector<int>& pinned, double proximal_weight,
                                                     const WeightsFromMeshOptions& options,
                                                     WeightsFromMeshResult& result) {
  AugmentedLagrangianFit solver(fit, std::move(start), pinned, proximal_weight, options);
  AugmentedLagrangianSolution solution;
  solution.converged = solver.run(static_cast<int>(fit.equilibrium_rows.size()), result);
  solution.point = solver.point();
  return solution;
}

}  // namespace voussoir
