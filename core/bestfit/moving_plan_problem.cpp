#include "core/bestfit/moving_plan_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/bestfit/fit_objective.h"

namespace voussoir {

MovingPlanProblem::MovingPlanProblem(const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges,
                                     const std::vector<bool>& in_form, const std::vector<bool>& supported,
                                     const HeightTarget& target, FitObjective& objective,
                                     const Eigen::MatrixX2d& support_plan, const Eigen::VectorXd& support_heights,
                                     const Eigen::MatrixX2d& anchor, double plan_weight)
    : faces_(faces), edges_(edges), in_form_(in_form), supported_(supported), target_(target),
      objective_(objective), support_plan_(support_plan), support_heights_(support_heights), anchor_(anchor),
      plan_weight_(plan_weight) {
  find_enclosed_support_groups();
  const int n = static_cast<int>(supported.size());
  height_probes_ = load_probes(n, faces, supported);
  // A group's members move in plan with it, so their columns of dp/dx, dp/dy count.
  std::vector<bool> fixed_in_plan = supported;
  for (int v = 0; v < n; ++v)
    if (moves_[static_cast<size_t>(v)]) fixed_in_plan[static_cast<size_t>(v)] = false;
  plan_probes_ = load_probes(n, faces, fixed_in_plan);
}

MovingPlanProblem::~MovingPlanProblem() = default;

Eigen::VectorXd MovingPlanProblem::densities(const Eigen::VectorXd& log_densities) const {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(log_densities.size());
  for (Eigen::Index e = 0; e < w.size(); ++e)
    if (in_form_[static_cast<size_t>(e)]) w(e) = std::exp(log_densities(e));
  return w;
}

bool MovingPlanProblem::evaluate(const Eigen::VectorXd& log_densities, const Eigen::VectorXd& loads,
                                 PlanState& state) {
  const Eigen::Index n = support_plan_.rows();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd w = densities(log_densities);
  state.log_densities = log_densities;
  state.plan.resize(n, 2);
  if (groups_.empty()) {
    if (!objective_.set_force_densities(w, zero, support_plan_.col(0))) return false;
    state.plan.col(0) = objective_.heights();
    if (!objective_.resolve(zero, support_plan_.col(1))) return false;
    state.plan.col(1) = objective_.heights();
  } else if (!solve_plan_with_groups(w, state.plan)) {
    return false;
  }
  if (!objective_.set_force_densities(w, loads, support_heights_)) return false;
  state.heights = objective_.heights();
  if (!state.plan.allFinite() || !state.heights.allFinite()) return false;
  state.targets = target_.heights(state.plan);
  return measure(state);
}

bool MovingPlanProblem::reheight(const Eigen::VectorXd& loads, PlanState& state) {
  if (!objective_.resolve(loads, support_heights_)) return false;
  state.heights = objective_.heights();
  return state.heights.allFinite() && measure(state);
}

// A step is judged by the surface it makes under its own weight, so the loads
// cannot run away (a steeper surface weighs more and rises further).
bool MovingPlanProblem::reload(const LoadsOfSurface& loads_of, PlanState& state) {
  if (!objective_.resolve(loads_of(state.plan, state.heights), support_heights_)) return false;
  state.heights = objective_.heights();
  if (!state.heights.allFinite()) return false;
  return measure(state);
}

bool MovingPlanProblem::settle(const LoadsOfSurface& loads_of, PlanState& state, int rounds, double tolerance) {
  for (int round = 0; round < rounds; ++round) {
    const Eigen::VectorXd before = state.heights;
    if (!reload(loads_of, state)) return false;
    if ((state.heights - before).cwiseAbs().maxCoeff() <= tolerance * state.heights.cwiseAbs().maxCoeff()) break;
  }
  return true;
}

bool MovingPlanProblem::measure(PlanState& state) const {
  const Eigen::Index n = state.plan.rows();
  state.energy = 0;
  for (Eigen::Index v = 0; v < n; ++v) {
    if (!supported_[static_cast<size_t>(v)]) state.energy += std::pow(state.heights(v) - state.targets(v), 2);
    if (!supported_[static_cast<size_t>(v)] || moves_[static_cast<size_t>(v)])
      state.energy += plan_weight_ * (state.plan.row(v) - anchor_.row(v)).squaredNorm();
  }
  state.smallest_area = smallest_face_area(state.plan, faces_);
  return std::isfinite(state.energy);
}

// dH/dx, dH/dy at every vertex by central differences.
Eigen::MatrixX2d MovingPlanProblem::target_slopes(const Eigen::MatrixX2d& plan, double difference_step) const {
  Eigen::MatrixX2d slope = Eigen::MatrixX2d::Zero(plan.rows(), 2);
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::MatrixX2d ahead = plan, behind = plan;
    ahead.col(axis).array() += difference_step;
    behind.col(axis).array() -= difference_step;
    slope.col(axis) = (target_.heights(ahead) - target_.heights(behind)) / (2 * difference_step);
  }
  return slope;
}

// The adjoints (moving_plan_descent.h), with loads_of
//     (K - dp/dz)^T lambda_z = 2 r,  K lambda_x = -2 r dH/dx + 2 mu (x - A_x) + (dp/dx)^T lambda_z,
// then grad_u f = w o grad_w f, grad_w f = -sum_c (C lambda_c) o (C c).
Eigen::VectorXd MovingPlanProblem::gradient(const PlanState& state, double difference_step,
                                            const LoadsOfSurface* loads_of) const {
  const Eigen::Index n = state.plan.rows();
  Eigen::VectorXd residual = state.heights - state.targets;
  const Eigen::MatrixX2d slope = target_slopes(state.plan, difference_step);
  for (Eigen::Index v = 0; v < n; ++v)
    if (supported_[static_cast<size_t>(v)]) residual(v) = 0;
  Eigen::SparseMatrix<double> load_slopes[3];  // dp/dz, dp/dx, dp/dy
  if (loads_of) {
    const Eigen::VectorXd loads = (*loads_of)(state.plan, state.heights);
    load_slopes[0] = loads_jacobian([&](const Eigen::VectorXd& z) { return (*loads_of)(state.plan, z); },
                                    state.heights, loads, height_probes_);
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::MatrixX2d moved = state.plan;
      load_slopes[1 + axis] = loads_jacobian(
          [&](const Eigen::VectorXd& c) {
            moved.col(axis) = c;
            return (*loads_of)(moved, state.heights);
          },
          state.plan.col(axis), loads, plan_probes_);
    }
  }
  const Eigen::VectorXd adjoint_z = objective_.adjoint(2 * residual, loads_of ? &load_slopes[0] : nullptr);
  Eigen::MatrixX2d plan_source(n, 2);
  for (int axis = 0; axis < 2; ++axis) {
    plan_source.col(axis) =
        -2 * residual.cwiseProduct(slope.col(axis)) + 2 * plan_weight_ * (state.plan.col(axis) - anchor_.col(axis));
    if (loads_of) plan_source.col(axis) += load_slopes[1 + axis].transpose() * adjoint_z;
  }
  for (Eigen::Index v = 0; v < n; ++v)
    if (supported_[static_cast<size_t>(v)] && !moves_[static_cast<size_t>(v)]) plan_source.row(v).setZero();
  Eigen::VectorXd adjoint_x, adjoint_y;
  if (groups_.empty()) {
    adjoint_x = objective_.solve(plan_source.col(0));
    adjoint_y = objective_.solve(plan_source.col(1));
  } else {
    // A group moves as one: its sources add up at its representative, whose
    // adjoint every member shares.
    for (Eigen::Index v = 0; v < n; ++v)
      if (representative_[v] != v) plan_source.row(representative_[v]) += plan_source.row(v);
    adjoint_x = plan_objective_->solve(plan_source.col(0));
    adjoint_y = plan_objective_->solve(plan_source.col(1));
    for (Eigen::Index v = 0; v < n; ++v)
      if (representative_[v] != v)
        adjoint_x(v) = adjoint_x(representative_[v]), adjoint_y(v) = adjoint_y(representative_[v]);
  }
  const Eigen::VectorXd w = densities(state.log_densities);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(edges_.rows());
  for (Eigen::Index e = 0; e < edges_.rows(); ++e) {
    if (!in_form_[static_cast<size_t>(e)]) continue;
    const int a = edges_(e, 0), b = edges_(e, 1);
    const double gw = -((adjoint_z(a) - adjoint_z(b)) * (state.heights(a) - state.heights(b)) +
                        (adjoint_x(a) - adjoint_x(b)) * (state.plan(a, 0) - state.plan(b, 0)) +
                        (adjoint_y(a) - adjoint_y(b)) * (state.plan(a, 1) - state.plan(b, 1)));
    g(e) = gw * w(e);
  }
  return g;
}

void MovingPlanProblem::find_enclosed_support_groups() {
  const int n = static_cast<int>(supported_.size());
  representative_.resize(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) representative_[v] = v;
  moves_.assign(static_cast<size_t>(n), false);
  std::vector<bool> on_boundary(static_cast<size_t>(n), false);
  std::map<std::pair<int, int>, int> uses;
  for (const auto& face : faces_)
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [edge, count] : uses)
    if (count == 1) on_boundary[edge.first] = on_boundary[edge.second] = true;

  std::vector<int> parent(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) parent[v] = v;
  auto root = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (Eigen::Index e = 0; e < edges_.rows(); ++e)
    if (supported_[edges_(e, 0)] && supported_[edges_(e, 1)]) parent[root(edges_(e, 0))] = root(edges_(e, 1));
  std::map<int, std::vector<int>> members;
  std::vector<bool> touches_boundary(static_cast<size_t>(n), false);
  for (int v = 0; v < n; ++v)
    if (supported_[v]) {
      members[root(v)].push_back(v);
      if (on_boundary[v]) touches_boundary[root(v)] = true;
    }
  for (auto& [group_root, group] : members)
    if (!touches_boundary[group_root]) groups_.push_back(group);
  if (groups_.empty()) return;
  std::vector<bool> plan_supported = supported_;
  for (const auto& group : groups_) {
    for (int v : group) representative_[v] = group.front(), moves_[v] = true;
    plan_supported[group.front()] = false;
  }
  Eigen::MatrixX2i mapped = edges_;
  for (Eigen::Index e = 0; e < edges_.rows(); ++e)
    for (int c = 0; c < 2; ++c) mapped(e, c) = static_cast<int>(representative_[edges_(e, c)]);
  plan_objective_ = std::make_unique<FitObjective>(n, mapped, plan_supported);
}

// K'(w) x = f(w): every group one unknown (its representative) carrying its
// members at their offsets d_i from it; the offsets enter the right-hand side
// as w_e d_i.
bool MovingPlanProblem::solve_plan_with_groups(const Eigen::VectorXd& w, Eigen::MatrixX2d& plan) {
  const Eigen::Index n = support_plan_.rows();
  Eigen::MatrixX2d offsets_load = Eigen::MatrixX2d::Zero(n, 2);
  for (Eigen::Index e = 0; e < edges_.rows(); ++e) {
    if (w(e) == 0) continue;
    for (int c = 0; c < 2; ++c) {
      const int member = edges_(e, c), other = edges_(e, 1 - c);
      if (!moves_[static_cast<size_t>(member)] || moves_[static_cast<size_t>(other)]) continue;
      const Eigen::RowVector2d offset = support_plan_.row(member) - support_plan_.row(representative_[member]);
      offsets_load.row(other) += w(e) * offset;
      offsets_load.row(representative_[member]) -= w(e) * offset;
    }
  }
  if (!plan_objective_->set_force_densities(w, offsets_load.col(0), support_plan_.col(0))) return false;
  plan.col(0) = plan_objective_->heights();
  if (!plan_objective_->resolve(offsets_load.col(1), support_plan_.col(1))) return false;
  plan.col(1) = plan_objective_->heights();
  for (Eigen::Index v = 0; v < n; ++v)
    if (representative_[v] != v)
      plan.row(v) = plan.row(representative_[v]) + support_plan_.row(v) - support_plan_.row(representative_[v]);
  return true;
}

double smallest_face_area(const Eigen::MatrixX2d& plan, const std::vector<std::vector<int>>& faces) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& face : faces) {
    double twice = 0;
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      twice += plan(a, 0) * plan(b, 1) - plan(b, 0) * plan(a, 1);
    }
    smallest = std::min(smallest, 0.5 * twice);
  }
  return smallest;
}


}  // namespace voussoir
