#include "core/processing/weight_editing_qp.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace voussoir {
namespace {

// residual = scale * expression(x), parameters: one block of size 1 per variable.
class AffineCost final : public ceres::CostFunction {
 public:
  AffineCost(const AffineExpression& expression, double target, double scale, bool hinge, const double* penalty)
      : expression_(expression), target_(target), scale_(scale), hinge_(hinge), penalty_(penalty) {
    set_num_residuals(1);
    for (size_t k = 0; k < expression.terms.size(); ++k) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    double value = expression_.constant - target_;
    for (size_t k = 0; k < expression_.terms.size(); ++k) value += expression_.terms[k].second * parameters[k][0];
    double factor = scale_;
    if (hinge_) {
      // sqrt(mu) * scale * max(0, target - value): active only when violated.
      const double active = value < 0 ? scale_ * std::sqrt(*penalty_) : 0.0;
      residuals[0] = -active * value;
      if (jacobians)
        for (size_t k = 0; k < expression_.terms.size(); ++k)
          if (jacobians[k]) jacobians[k][0] = -active * expression_.terms[k].second;
      return true;
    }
    residuals[0] = factor * value;
    if (jacobians)
      for (size_t k = 0; k < expression_.terms.size(); ++k)
        if (jacobians[k]) jacobians[k][0] = factor * expression_.terms[k].second;
    return true;
  }

 private:
  const AffineExpression& expression_;
  double target_, scale_;
  bool hinge_;
  const double* penalty_;
};

}  // namespace

AffineQpResult solve_affine_qp(int num_variables, const std::vector<AffineExpression>& objective,
                               const std::vector<AffineExpression>& constraints, const std::vector<double>& bounds,
                               const std::vector<double>& constraint_scales, const Eigen::VectorXd& x0,
                               const AffineQpOptions& options) {
  AffineQpResult result;
  result.x = x0;
  if (num_variables == 0) {
    result.success = true;
    for (size_t c = 0; c < constraints.size(); ++c)
      if (constraints[c].evaluate(result.x) < bounds[c]) result.success = false;
    result.message = result.success ? "" : "no free variable and a constraint is violated";
    return result;
  }
  double penalty = options.initial_penalty;
  std::vector<double> values(static_cast<size_t>(num_variables));
  for (int i = 0; i < num_variables; ++i) values[static_cast<size_t>(i)] = x0(i);
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  // The blocks are built here from checked expressions: skip Ceres' per-block checks.
  problem_options.disable_all_safety_checks = true;
  ceres::Problem problem(problem_options);
  auto add = [&](const AffineExpression& expression, double target, double scale, bool hinge) {
    if (expression.terms.empty()) return;
    std::vector<double*> blocks;
    for (const auto& term : expression.terms) blocks.push_back(&values[static_cast<size_t>(term.first)]);
    problem.AddResidualBlock(new AffineCost(expression, target, scale, hinge, &penalty), nullptr, blocks);
  };
  for (const AffineExpression& expression : objective) add(expression, 0.0, 1.0, false);
  // Penalised towards twice the bound, so the solution clears the bound itself.
  for (size_t c = 0; c < constraints.size(); ++c) add(constraints[c], 2 * bounds[c], constraint_scales[c], true);
  for (int i = 0; i < num_variables; ++i)
    if (!problem.HasParameterBlock(&values[static_cast<size_t>(i)])) problem.AddParameterBlock(&values[static_cast<size_t>(i)], 1);

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  // A few hundred scalar unknowns: Eigen's simplicial Cholesky beats CHOLMOD's
  // supernodal set-up per iteration (measured by bench_processing profile).
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE))
    solver_options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  solver_options.max_num_iterations = 100;
  solver_options.function_tolerance = 1e-12;
  solver_options.gradient_tolerance = 1e-14;
  solver_options.parameter_tolerance = 1e-10;
  solver_options.initial_trust_region_radius = 1e8;  // a quadratic problem: start close to Gauss-Newton
  // Every variable is a weight of the same units and the objective's own rows
  // are the identity: column scaling buys nothing and costs two passes per iteration.
  solver_options.jacobi_scaling = false;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  for (result.rounds = 1; result.rounds <= options.max_rounds; ++result.rounds, penalty *= 100) {
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options, &problem, &summary);
    result.solver_iterations += static_cast<int>(summary.iterations.size());
    for (int i = 0; i < num_variables; ++i) result.x(i) = values[static_cast<size_t>(i)];
    bool feasible = true;
    result.min_constraint_slack = std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < constraints.size(); ++c) {
      const double slack = constraints[c].evaluate(result.x) - bounds[c];
      result.min_constraint_slack = std::min(result.min_constraint_slack, slack / std::max(std::abs(bounds[c]), 1e-300));
      if (slack < 0) feasible = false;
    }
    if (!summary.IsSolutionUsable()) {
      result.message = "Ceres: " + summary.message;
      return result;
    }
    if (feasible) {
      result.success = true;
      break;
    }
  }
  if (!result.success) {
    result.rounds = std::min(result.rounds, options.max_rounds);
    result.message = "the constraints cannot all be met (min relative slack " +
                     std::to_string(result.min_constraint_slack) + " after " + std::to_string(result.rounds) +
                     " penalty rounds)";
  }
  result.objective = 0;
  for (const AffineExpression& expression : objective) {
    const double value = expression.evaluate(result.x);
    result.objective += value * value;
  }
  return result;
}

}  // namespace voussoir
