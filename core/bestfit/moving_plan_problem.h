#pragma once
// f(w) of the moving-plan descent and its gradient (Panozzo et al. 2013 Sec.
// 5.2, Panozzo Eq. 18-19 with V = V(w), and the Appendix's adjoint gradient);
// the descent itself is moving_plan_descent.h, whose header derives both.
// One evaluation factorises K(w) and solves for V(w) = (x, y) and z(w);
// gradient() reuses that factorisation (three adjoint solves). Kept apart
// from the descent so the gradient can be checked against finite
// differences (tests/bestfit/test_moving_plan_problem.cpp).
//
// Inputs
//   faces (CCW), edges #E by 2, in_form #E (edges of Gamma), supported #V
//   target          H(x, y)
//   objective       K(w) factorisations of z (fit_objective.h)
//   support_plan    #V by 2, read at supports; support_heights #V, read at supports
//   anchor          #V by 2 plan A of the plan term, plan_weight its mu

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "core/bestfit/height_target.h"
#include "core/bestfit/loads_jacobian.h"

namespace voussoir {

class FitObjective;

using LoadsOfSurface = std::function<Eigen::VectorXd(const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights)>;

// One evaluation of f at u = log w: V(w), z(w) and the targets there.
struct PlanState {
  Eigen::VectorXd log_densities;  // #E (meaningful on Gamma)
  Eigen::MatrixX2d plan;          // #V by 2
  Eigen::VectorXd heights, targets;
  double energy = 0;
  double smallest_area = 0;
};

class MovingPlanProblem {
 public:
  MovingPlanProblem(const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges,
                    const std::vector<bool>& in_form, const std::vector<bool>& supported, const HeightTarget& target,
                    FitObjective& objective, const Eigen::MatrixX2d& support_plan,
                    const Eigen::VectorXd& support_heights, const Eigen::MatrixX2d& anchor, double plan_weight);
  ~MovingPlanProblem();

  // #E w = exp(u) on Gamma, 0 elsewhere.
  Eigen::VectorXd densities(const Eigen::VectorXd& log_densities) const;
  // Factorises K(w) and solves for x, y and z under `loads`; false when K is
  // singular or the result not finite.
  bool evaluate(const Eigen::VectorXd& log_densities, const Eigen::VectorXd& loads, PlanState& state);
  // Heights for new loads with the factorisation of the last evaluation (the state's w).
  bool reheight(const Eigen::VectorXd& loads, PlanState& state);
  // One round of the loads' fixed point: heights under the loads of the
  // state's own surface (no factorisation).
  bool reload(const LoadsOfSurface& loads_of, PlanState& state);
  // Rounds of reload until the heights change by less than `tolerance` of
  // their largest (at most `rounds`): f of the state under its own weight.
  bool settle(const LoadsOfSurface& loads_of, PlanState& state, int rounds, double tolerance);
  // grad_u f at the state of the last evaluate (its factorisation is still in
  // the objective), dH by central differences of step difference_step. With
  // loads_of the loads follow the surface: dp/dz, dp/dx and dp/dy enter the
  // adjoints (dp/dx, dp/dy also at the supported vertices of a group, which
  // move with it).
  Eigen::VectorXd gradient(const PlanState& state, double difference_step, const LoadsOfSurface* loads_of) const;

 private:
  const std::vector<std::vector<int>>& faces_;
  const Eigen::MatrixX2i& edges_;
  const std::vector<bool>& in_form_;
  const std::vector<bool>& supported_;
  const HeightTarget& target_;
  FitObjective& objective_;
  Eigen::MatrixX2d support_plan_;
  Eigen::VectorXd support_heights_;
  Eigen::MatrixX2d anchor_;
  double plan_weight_;
  // Supported vertices joined by supported edges and enclosed by faces (a
  // pillar, a supported curve or hole inside the domain): Gamma*'s cycle around
  // such a group closes only if the group takes no net horizontal reaction, so
  // in plan it translates rigidly with the diagram until its reactions balance.
  std::vector<std::vector<int>> groups_;
  std::vector<Eigen::Index> representative_;  // #V: first vertex of its group, else itself
  std::vector<bool> moves_;                   // #V: a supported vertex of a group
  std::unique_ptr<FitObjective> plan_objective_;  // the plan's K, each group one unknown
  LoadProbes height_probes_;  // dp/dz: columns of unsupported vertices
  LoadProbes plan_probes_;    // dp/dx, dp/dy: those and the members of groups

  bool measure(PlanState& state) const;
  Eigen::MatrixX2d target_slopes(const Eigen::MatrixX2d& plan, double difference_step) const;
  void find_enclosed_support_groups();
  bool solve_plan_with_groups(const Eigen::VectorXd& w, Eigen::MatrixX2d& plan);
};

// Smallest signed plan area over the faces (CCW faces: > 0 when none is folded).
double smallest_face_area(const Eigen::MatrixX2d& plan, const std::vector<std::vector<int>>& faces);

}  // namespace voussoir
