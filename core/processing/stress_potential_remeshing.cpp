#include "core/processing/stress_potential_remeshing.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/power/hodge_star.h"
#include "core/processing/anderson_acceleration.h"
#include "core/processing/power_mesh.h"
#include "core/processing/weighted_edge_flips.h"

namespace voussoir {
namespace {

double signed_area(const Eigen::MatrixX2d& V, int a, int b, int c) {
  const Eigen::Vector2d u = V.row(b) - V.row(a), v = V.row(c) - V.row(a);
  return 0.5 * (u.x() * v.y() - u.y() * v.x());
}

struct ForceDensityStatistics {
  double mean = 0, maximum = 0;
};

ForceDensityStatistics interior_statistics(const PowerMesh& mesh) {
  ForceDensityStatistics s;
  int count = 0;
  for (Eigen::Index e = 0; e < mesh.hodge_star.size(); ++e) {
    if (mesh.topology.is_boundary(e)) continue;
    s.mean += mesh.hodge_star(e);
    s.maximum = std::max(s.maximum, mesh.hodge_star(e));
    ++count;
  }
  if (count) s.mean /= count;
  return s;
}

// Largest Hessian eigenvalue of the least-squares quadratic through the samples
// (the step normalisation of Liu Eq. 14, see the header of stress_potential_remeshing.cpp).
double largest_hessian_eigenvalue(const Eigen::MatrixX2d& V, const StressPotentialField& phi0) {
  Eigen::Matrix2d mean = Eigen::Matrix2d::Zero();
  for (Eigen::Index i = 0; i < V.rows(); ++i) mean += phi0.hessian(V.row(i).transpose());
  mean /= std::max<Eigen::Index>(1, V.rows());
  if (mean.norm() > 0) return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(mean).eigenvalues().maxCoeff();
  // Piecewise-linear field: fit a x^2 + b y^2 + c xy + d x + e y + f to sampled values.
  Eigen::MatrixXd A(V.rows(), 6);
  Eigen::VectorXd rhs(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const double x = V(i, 0), y = V(i, 1);
    A.row(i) << x * x, y * y, x * y, x, y, 1;
    rhs(i) = phi0.value(V.row(i).transpose());
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(rhs);
  Eigen::Matrix2d H;
  H << 2 * c(0), c(2), c(2), 2 * c(1);
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(H).eigenvalues().maxCoeff();
}

}  // namespace

Eigen::VectorXd one_ring_areas(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(V.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const double area = std::abs(signed_area(V, F(f, 0), F(f, 1), F(f, 2)));
    for (int c = 0; c < 3; ++c) areas(F(f, c)) += area;
  }
  return areas;
}

Eigen::VectorXd transfer_loads_piecewise_linear(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F0,
                                                const Eigen::VectorXd& loads0, const Eigen::MatrixX2d& V_new,
                                                const Eigen::MatrixX3i& F_new) {
  const Eigen::VectorXd areas0 = one_ring_areas(V0, F0);
  Eigen::VectorXd pressure(V0.rows());
  for (Eigen::Index i = 0; i < V0.rows(); ++i) pressure(i) = areas0(i) > 0 ? loads0(i) / areas0(i) : 0;
  const auto field = make_piecewise_linear_field(V0, F0, pressure);
  const Eigen::VectorXd areas = one_ring_areas(V_new, F_new);
  Eigen::VectorXd loads(V_new.rows());
  for (Eigen::Index i = 0; i < V_new.rows(); ++i) loads(i) = areas(i) * field->value(V_new.row(i).transpose());
  return loads;
}

double stress_potential_discretization_error(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                             const Eigen::VectorXd& w, const StressPotentialField& phi0) {
  const Eigen::VectorXd phi = stress_potential_from_weights(V, w);
  double error = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const double area = std::abs(signed_area(V, F(f, 0), F(f, 1), F(f, 2)));
    double sum = 0;
    for (int c = 0; c < 3; ++c) {
      const int a = F(f, c), b = F(f, (c + 1) % 3);
      const Eigen::Vector2d midpoint = 0.5 * (V.row(a) + V.row(b)).transpose();
      sum += 0.5 * (phi(a) + phi(b)) - phi0.value(midpoint);
    }
    error += area * sum / 3;
  }
  return error;
}

namespace {

// The iterate of steps (a)-(c): the current mesh and what each iteration reuses.
struct RemeshingState {
  PowerMesh mesh;
  Eigen::MatrixX3i neighbors;  // adjacency of mesh.F, kept across the flips of every iteration
  Eigen::VectorXd face_areas;  // signed areas of mesh.F this iteration (the fold check)
  FreeVertices free;
};

// Constants of the iteration: the stopping threshold of step (d) and the step scales of Liu Eq. 14.
struct RemeshingScales {
  double L = 0;          // diagonal of the plan bounding box
  double threshold = 0;  // movement_threshold x L
  double largest = 0;    // largest Hessian eigenvalue of Phi_0 (the metric step's clamp)
  // Liu Eq. 14 applied to s Phi (same minimiser of Eq. 11, E scales by s): s = 1 / largest
  // Hessian eigenvalue keeps the fixed-point step from overshooting for stiff potentials.
  double step_scale = 1;
};

RemeshingScales remeshing_scales(const Eigen::MatrixX2d& V, const StressPotentialField& phi0,
                                 const StressPotentialRemeshingOptions& options) {
  RemeshingScales scales;
  scales.L = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  scales.threshold = options.movement_threshold * scales.L;
  scales.largest = largest_hessian_eigenvalue(V, phi0);
  scales.step_scale = scales.largest > 1 ? 1 / scales.largest : 1.0;
  return scales;
}

// Step 1: Phi_0, analytic or estimated from the input weights (Liu Eq. 9 + butterfly subdivision).
std::unique_ptr<StressPotentialField> target_potential(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                       const Eigen::VectorXd& w,
                                                       const StressPotentialRemeshingOptions& options) {
  if (options.analytic_potential) return make_quadratic_potential(*options.analytic_potential);
  return make_subdivided_potential(V, F, stress_potential_from_weights(V, w), options.subdivision_levels);
}

// Liu Eq. 10 on the input plan: w_i = w_0(p_i), the triangulation made locally regular,
// then the free vertices and the input's figures (*_before). False when a vertex hides.
bool start_from_target_weights(const StressPotentialField& phi0, const std::vector<bool>& supported,
                               RemeshingState& state, StressPotentialRemeshingResult& result) {
  PowerMesh& mesh = state.mesh;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) mesh.w(i) = phi0.weight(mesh.V.row(i).transpose());
  const WeightedEdgeFlipsResult flips = flip_to_locally_regular(mesh.V, mesh.w, mesh.F, state.neighbors);
  result.total_flips += flips.flips;
  if (!flips.success) {
    result.stop = RemeshingStop::InputHidesVertex;
    result.message = "the sampled weights w_0(p_i) hide a vertex of the input (Phi_0 is not locally convex there)";
    return false;
  }
  update_power_mesh(mesh);
  state.free = free_vertices(mesh, supported);
  result.initial_edges = mesh.topology.edges;
  result.initial_force_densities = mesh.hodge_star;
  const ForceDensityStatistics before = interior_statistics(mesh);
  result.mean_interior_force_density_before = before.mean;
  result.max_interior_force_density_before = before.maximum;
  result.discretization_error_before = stress_potential_discretization_error(mesh.V, mesh.F, mesh.w, phi0);
  return true;
}

// Liu Eq. 14, its first term: per vertex, the sums over its one-ring of |T_j| c_j and of
// |T_j|, c_j the weighted circumcentres (the gradients of the lifted triangles).
void one_ring_circumcenter_sums(RemeshingState& state, Eigen::MatrixX2d& weighted_sum, Eigen::VectorXd& area_sum) {
  const PowerMesh& mesh = state.mesh;
  weighted_sum.setZero(mesh.V.rows(), 2);
  area_sum.setZero(mesh.V.rows());
  state.face_areas.resize(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    const double area = signed_area(mesh.V, a, b, c);
    state.face_areas(f) = area;
    const Eigen::Vector2d center = weighted_circumcenter(mesh.V.row(a).transpose(), mesh.V.row(b).transpose(),
                                                         mesh.V.row(c).transpose(), mesh.w(a), mesh.w(b), mesh.w(c));
    for (const int corner : {a, b, c}) {
      weighted_sum.row(corner) += area * center.transpose();
      area_sum(corner) += area;
    }
  }
}

// Liu Eq. 14 at one vertex: mismatch = mean c - grad Phi_0 (= grad w_0 / 2 + mean c - p),
// as a Newton-like step in the local metric Hess Phi_0 (eigenvalues clamped from below at
// 0.1 largest; Liu Eq. 14 itself for Phi_0 = |p|^2 / 2), or scaled by step_scale.
Eigen::Vector2d eq14_vertex_step(const Eigen::Vector2d& mismatch, const Eigen::Matrix2d& hessian, bool metric,
                                 const RemeshingScales& scales) {
  if (!metric) return scales.step_scale * mismatch;
  const double half_trace = 0.5 * (hessian(0, 0) + hessian(1, 1));
  const double half_difference = 0.5 * (hessian(0, 0) - hessian(1, 1));
  const double radius = std::sqrt(half_difference * half_difference + hessian(0, 1) * hessian(0, 1));
  if (half_trace - radius >= 0.1 * scales.largest) return hessian.inverse() * mismatch;  // no clamping needed
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> local(hessian);
  const Eigen::Vector2d clamped = local.eigenvalues().cwiseMax(0.1 * scales.largest);
  return local.eigenvectors() * clamped.cwiseInverse().asDiagonal() * local.eigenvectors().transpose() * mismatch;
}

// Without acceleration: per-vertex relaxation, halved when a vertex's step reverses
// direction and grown back by 1.25 otherwise (ends the limit cycles flips can cause).
struct StepRelaxation {
  Eigen::VectorXd factor;        // #free
  Eigen::MatrixX2d previous;     // #free by 2 unrelaxed steps of the last iteration
  Eigen::Vector2d apply(int k, const Eigen::Vector2d& s) {
    if (s.dot(previous.row(k).transpose()) < 0) factor(k) *= 0.5;
    else factor(k) = std::min(1.0, 1.25 * factor(k));
    previous.row(k) = s.transpose();
    return s * factor(k);
  }
};

// Step (a) at every free vertex (#free by 2 into step). Returns the movement (d) the plain
// step would make: |step| + |w_0(p + step) - w_0(p)|, the weight change bounded by its
// Taylor expansion (grad w_0 = 2p - 2 grad Phi_0, Hess w_0 = 2I - 2 Hess Phi_0), so no
// extra evaluation of Phi_0 is needed.
double eq14_steps(RemeshingState& state, const StressPotentialField& phi0, const StressPotentialRemeshingOptions& options,
                  const RemeshingScales& scales, StepRelaxation* relaxation, Eigen::MatrixX2d& step) {
  Eigen::MatrixX2d weighted_sum;
  Eigen::VectorXd area_sum;
  one_ring_circumcenter_sums(state, weighted_sum, area_sum);
  const std::vector<int>& free = state.free.list;
  step.resize(static_cast<Eigen::Index>(free.size()), 2);
  double plain_movement = 0;
  for (int k = 0; k < static_cast<int>(free.size()); ++k) {
    const int i = free[k];
    step.row(k).setZero();
    if (area_sum(i) <= 0) continue;
    const Eigen::Vector2d p = state.mesh.V.row(i).transpose();
    Eigen::Vector2d gradient;
    Eigen::Matrix2d hessian;
    phi0.gradient_and_hessian(p, gradient, hessian);
    const Eigen::Vector2d mismatch = weighted_sum.row(i).transpose() / area_sum(i) - gradient;
    Eigen::Vector2d s = eq14_vertex_step(mismatch, hessian, options.metric_preconditioning, scales);
    if (relaxation) s = relaxation->apply(k, s);
    step.row(k) = s.transpose();
    const Eigen::Matrix2d weight_hessian = 2 * Eigen::Matrix2d::Identity() - 2 * hessian;
    const double weight_change = std::abs((2 * p - 2 * gradient).dot(s)) + 0.5 * s.squaredNorm() * weight_hessian.norm();
    plain_movement = std::max(plain_movement, s.norm() + weight_change);
  }
  return plain_movement;
}

// Anderson acceleration of the iteration over the free positions (anderson_acceleration.h),
// restarted when the plain step grew (the map changed or the extrapolation misled).
// Replaces displacement (#free by 2) by the extrapolated one when there is one.
void accelerate_step(const RemeshingState& state, const Eigen::MatrixX2d& step, double& previous_step_norm,
                     AndersonAcceleration& anderson, Eigen::MatrixX2d& displacement) {
  const double step_norm = step.norm();
  if (step_norm > previous_step_norm) anderson.restart();
  previous_step_norm = step_norm;
  const std::vector<int>& free = state.free.list;
  const Eigen::Index m = step.rows();
  Eigen::VectorXd x(2 * m), f(2 * m), next;
  for (Eigen::Index k = 0; k < m; ++k) {
    x(2 * k) = state.mesh.V(free[k], 0), x(2 * k + 1) = state.mesh.V(free[k], 1);
    f(2 * k) = step(k, 0), f(2 * k + 1) = step(k, 1);
  }
  if (!anderson.extrapolate(x, f, next)) return;
  for (Eigen::Index k = 0; k < m; ++k) displacement.row(k) << next(2 * k) - x(2 * k), next(2 * k + 1) - x(2 * k + 1);
}

// Moves the free vertices of trial_V by displacement, halving the displacement of the
// free corners of every triangle that would fold (area below 1e-3 of its current one),
// up to 30 times. Returns true when a step was shortened.
bool shorten_folding_steps(const RemeshingState& state, Eigen::MatrixX2d& displacement, Eigen::MatrixX2d& trial_V) {
  const PowerMesh& mesh = state.mesh;
  const std::vector<int>& free = state.free.list;
  bool shortened = false;
  for (int fold = 0; fold < 30; ++fold) {
    for (size_t k = 0; k < free.size(); ++k) trial_V.row(free[k]) = mesh.V.row(free[k]) + displacement.row(k);
    bool folded = false;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      if (signed_area(trial_V, mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)) > 1e-3 * state.face_areas(f)) continue;
      folded = true;
      for (int c = 0; c < 3; ++c) {
        const int vertex = mesh.F(f, c);
        if (state.free.is_free[vertex]) displacement.row(state.free.index[vertex]) *= 0.5;
      }
    }
    if (!folded) break;
    shortened = true;
  }
  return shortened;
}

// Steps (b)-(c) for a displacement: no triangle folds, w_i' = w_0(p_i') at the free vertices
// (boundary and supported vertices do not move) and the regular triangulation by edge flips
// from the previous one; a step that would hide a vertex is halved, 12 times at most.
// trial.w holds mesh.w on entry. Returns false when no step was accepted.
bool apply_step(const RemeshingState& state, const StressPotentialField& phi0, Eigen::MatrixX2d& displacement,
                AndersonAcceleration& anderson, PowerMesh& trial, Eigen::MatrixX3i& trial_neighbors,
                WeightedEdgeFlipsResult& flips) {
  trial.V = state.mesh.V;
  for (int attempt = 0; attempt < 12; ++attempt) {
    if (shorten_folding_steps(state, displacement, trial.V)) anderson.restart();
    for (const int i : state.free.list) trial.w(i) = phi0.weight(trial.V.row(i).transpose());
    trial.F = state.mesh.F;
    trial_neighbors = state.neighbors;
    flips = flip_to_locally_regular(trial.V, trial.w, trial.F, trial_neighbors);
    if (flips.success) return true;
    displacement *= 0.5;
    anderson.restart();
  }
  return false;
}

// Step (d): the largest movement |p' - p| + |w' - w| of the step taken (accelerated or not).
double step_movement(const RemeshingState& state, const Eigen::MatrixX2d& displacement, const PowerMesh& trial) {
  double movement = 0;
  for (size_t k = 0; k < state.free.list.size(); ++k) {
    const int i = state.free.list[k];
    movement = std::max(movement, displacement.row(k).norm() + std::abs(trial.w(i) - state.mesh.w(i)));
  }
  return movement;
}

// Steps (a)-(d) until the movement of the step taken and of the plain step from the same
// positions are both below the threshold (an accelerated iteration stops where the plain one
// would). Returns why the iterations ended.
RemeshingStop iterate_to_fixed_point(const StressPotentialField& phi0, const StressPotentialRemeshingOptions& options,
                            const RemeshingScales& scales, RemeshingState& state, StressPotentialRemeshingResult& result) {
  const Eigen::Index m = static_cast<Eigen::Index>(state.free.list.size());
  const int memory = std::max(0, options.anderson_memory);
  StepRelaxation relaxation{Eigen::VectorXd::Ones(m), Eigen::MatrixX2d::Zero(m, 2)};
  AndersonAcceleration anderson(2 * m, memory);
  double previous_step_norm = std::numeric_limits<double>::infinity();
  Eigen::MatrixX2d step, displacement;
  PowerMesh trial;
  trial.w = state.mesh.w;
  Eigen::MatrixX3i trial_neighbors;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    const double plain_movement = eq14_steps(state, phi0, options, scales, memory == 0 ? &relaxation : nullptr, step);
    displacement = step;
    // Once Liu Eq. 14 itself would move every vertex by less than the threshold, take that
    // step (not an extrapolated one) and stop after it.
    if (memory > 0 && !(plain_movement < scales.threshold))
      accelerate_step(state, step, previous_step_norm, anderson, displacement);
    WeightedEdgeFlipsResult flips;
    if (!apply_step(state, phi0, displacement, anderson, trial, trial_neighbors, flips)) {
      result.message = "iteration " + std::to_string(iteration + 1) + ": the update would hide a vertex; stopped";
      return RemeshingStop::StepHidesVertex;
    }
    if (flips.flips > 0) anderson.restart();  // the map changed with the triangulation
    const double movement = step_movement(state, displacement, trial);
    std::swap(state.mesh.V, trial.V);
    std::swap(state.mesh.w, trial.w);
    std::swap(state.mesh.F, trial.F);
    trial.w = state.mesh.w;
    state.neighbors.swap(trial_neighbors);
    result.total_flips += flips.flips;
    ++result.iterations;
    result.final_movement = std::max(movement, plain_movement) / scales.L;
    result.movement_history.push_back(result.final_movement);
    if (movement < scales.threshold && plain_movement < scales.threshold) return RemeshingStop::Converged;
    if (!report_progress(options.progress, double(result.iterations) / options.max_iterations, "remeshing iterations")) {
      result.message = cancelled_message();
      return RemeshingStop::Cancelled;
    }
  }
  return RemeshingStop::IterationLimit;
}

// Step (e) and the figures after: loads from the initial mesh's piecewise-linear pressure,
// then heights from vertical equilibrium (Liu Eq. 2). The pressure F_i^0 / A(p_i^0) lives on
// the input mesh M^0 (V, F), whose one-rings the input loads were given on (w_0's flips of
// step 1 would change them, so a constant pressure would no longer be constant).
void finish_with_heights(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const std::vector<bool>& supported,
                         const Eigen::VectorXd& loads, const Eigen::VectorXd& heights, const StressPotentialField& phi0,
                         PowerMesh& mesh, StressPotentialRemeshingResult& result) {
  update_power_mesh(mesh);
  const ForceDensityStatistics after = interior_statistics(mesh);
  result.mean_interior_force_density_after = after.mean;
  result.max_interior_force_density_after = after.maximum;
  result.discretization_error_after = stress_potential_discretization_error(mesh.V, mesh.F, mesh.w, phi0);
  result.loads = transfer_loads_piecewise_linear(V, F, loads, mesh.V, mesh.F);
  PowerMeshEquilibrium equilibrium;
  const VerticalEquilibriumResult solved = equilibrium.solve(mesh, supported, result.loads, heights);
  result.heights_solved = solved.success;
  result.heights = solved.success ? solved.heights : heights;
  if (!solved.success) result.message += (result.message.empty() ? "" : "; ") + std::string("heights: ") + solved.message;
  if (result.stop == RemeshingStop::IterationLimit && result.message.empty())
    result.message = "movement " + std::to_string(result.final_movement) + " L still above the threshold after " +
                     std::to_string(result.iterations) + " iterations";
  result.success = result.stop == RemeshingStop::Converged && solved.success;
  result.edges = mesh.topology.edges;
  result.force_densities = mesh.hodge_star;
}

}  // namespace

StressPotentialRemeshingResult stress_potential_remeshing(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                          const Eigen::VectorXd& w, const std::vector<bool>& supported,
                                                          const Eigen::VectorXd& loads, const Eigen::VectorXd& heights,
                                                          const StressPotentialRemeshingOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  StressPotentialRemeshingResult result;
  const std::unique_ptr<StressPotentialField> phi0 = target_potential(V, F, w, options);
  RemeshingState state{PowerMesh{V, Eigen::VectorXd(V.rows()), F, {}, {}, {}}, {}, {}, {}};
  if (!start_from_target_weights(*phi0, supported, state, result)) return result;
  result.stop = iterate_to_fixed_point(*phi0, options, remeshing_scales(V, *phi0, options), state, result);
  result.cancelled = result.stop == RemeshingStop::Cancelled;
  // Cancelled: only the plan, weights and triangulation reached are returned, without the
  // final statistics, loads and heights (the scene-level job writes nothing).
  if (!result.cancelled) finish_with_heights(V, F, supported, loads, heights, *phi0, state.mesh, result);
  result.positions = state.mesh.V;
  result.weights = state.mesh.w;
  result.triangles = state.mesh.F;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
