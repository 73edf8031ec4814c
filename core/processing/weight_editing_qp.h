#pragma once
// The quadratic program behind the topology-preserving edits (Liu et al. 2013,
// Liu Eq. 15), in generic affine form, solved with Ceres (the only translation
// unit of this module that includes Ceres: weight_editing_qp.cpp):
//     minimise   sum_r (objective_r(x))^2
//     subject to constraint_c(x) >= bound_c
// with every objective_r and constraint_c affine in x. Ceres has bounds but no
// general inequality constraints, so this is an exterior quadratic penalty
// sqrt(mu) * scale_c * max(0, 2 bound_c - constraint_c(x)) with mu raised by 100
// per round until every constraint holds (the doubled bound leaves a margin).
// Each round is a Levenberg-Marquardt solve with sparse normal Cholesky; the
// problem is convex, so the result is the penalty problem's unique minimum.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace voussoir {

struct AffineExpression {
  std::vector<std::pair<int, double>> terms;  // (variable, coefficient); a variable at most once
  double constant = 0;
  double evaluate(const Eigen::VectorXd& x) const {
    double value = constant;
    for (const auto& [variable, coefficient] : terms) value += coefficient * x(variable);
    return value;
  }
};

struct AffineQpOptions {
  int max_rounds = 8;
  double initial_penalty = 1.0;
};

struct AffineQpResult {
  bool success = false;          // every constraint >= its bound
  std::string message;
  Eigen::VectorXd x;
  double objective = 0;
  double min_constraint_slack = 0;  // min_c (constraint_c - bound_c) / |bound_c|
  int rounds = 0;
  int solver_iterations = 0;  // Ceres iterations over all rounds
};

// constraint_scales: per constraint, converts its units to the objective's
// (e.g. mean |e|^2 for Hodge stars against weights). x0: start.
AffineQpResult solve_affine_qp(int num_variables, const std::vector<AffineExpression>& objective,
                               const std::vector<AffineExpression>& constraints, const std::vector<double>& bounds,
                               const std::vector<double>& constraint_scales, const Eigen::VectorXd& x0,
                               const AffineQpOptions& options = {});

}  // namespace voussoir
