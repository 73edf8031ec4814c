#include "core/processing/stress_potential_remeshing.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/power/hodge_star.h"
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

StressPotentialRemeshingResult stress_potential_remeshing(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                          const Eigen::VectorXd& w, const std::vector<bool>& supported,
                                                          const Eigen::VectorXd& loads, const Eigen::VectorXd& heights,
                                                          const StressPotentialRemeshingOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  StressPotentialRemeshingResult result;
  const int n = static_cast<int>(V.rows());
  // Step 1: Phi_0, analytic or estimated (Liu Eq. 9 + butterfly subdivision).
  const std::unique_ptr<StressPotentialField> phi0 =
      options.analytic_potential ? make_quadratic_potential(*options.analytic_potential)
                                 : make_subdivided_potential(V, F, stress_potential_from_weights(V, w),
                                                             options.subdivision_levels);
  PowerMesh mesh{V, Eigen::VectorXd(n), F, {}, {}, {}};
  Eigen::MatrixX3i neighbors, trial_neighbors;  // adjacency of mesh.F, kept across the flips of every iteration
  Eigen::VectorXd face_areas;                    // signed areas of mesh.F this iteration
  for (int i = 0; i < n; ++i) mesh.w(i) = phi0->weight(V.row(i).transpose());
  {
    const WeightedEdgeFlipsResult flips = flip_to_locally_regular(mesh.V, mesh.w, mesh.F, neighbors);
    result.total_flips += flips.flips;
    if (!flips.success) {
      result.message = "the sampled weights w_0(p_i) hide a vertex of the input (Phi_0 is not locally convex there)";
      return result;
    }
  }
  update_power_mesh(mesh);
  const std::vector<bool> boundary = boundary_vertex_mask(mesh.topology, n);
  std::vector<bool> fixed(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) fixed[i] = boundary[i] || supported[i];
  std::vector<int> free_index(static_cast<size_t>(n), -1);  // position in free_vertices
  for (int i = 0, k = 0; i < n; ++i)
    if (!fixed[i]) free_index[i] = k++;
  result.initial_edges = mesh.topology.edges;
  result.initial_force_densities = mesh.hodge_star;
  const ForceDensityStatistics before = interior_statistics(mesh);
  result.mean_interior_force_density_before = before.mean;
  result.max_interior_force_density_before = before.maximum;
  result.discretization_error_before = stress_potential_discretization_error(mesh.V, mesh.F, mesh.w, *phi0);

  const double L = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  const double threshold = options.movement_threshold * L;
  // Liu Eq. 14 applied to s Phi (same minimiser of Eq. 11, E scales by s): s = 1 / largest
  // Hessian eigenvalue keeps the fixed-point step from overshooting for stiff potentials.
  const double largest = largest_hessian_eigenvalue(V, *phi0);
  const double step_scale = largest > 1 ? 1 / largest : 1.0;
  std::vector<int> free_vertices;
  for (int i = 0; i < n; ++i)
    if (!fixed[i]) free_vertices.push_back(i);
  const int m = static_cast<int>(free_vertices.size());
  bool converged = false;
  // Without acceleration: per-vertex relaxation, halved when a vertex's step reverses
  // direction and grown back by 1.25 otherwise (ends the limit cycles flips can cause).
  Eigen::VectorXd relaxation = Eigen::VectorXd::Ones(m);
  Eigen::MatrixX2d previous_step = Eigen::MatrixX2d::Zero(m, 2);
  // Anderson acceleration of the fixed-point map x -> x + step(x) over the free
  // positions x: the last memory + 1 steps f_k and images g_k = x_k + f_k.
  const int memory = std::max(0, options.anderson_memory);
  Eigen::MatrixXd history_f(2 * m, memory + 1), history_g(2 * m, memory + 1), dF(2 * m, memory), dG(2 * m, memory);
  int stored = 0;  // steps stored since the last restart
  auto restart_acceleration = [&] { stored = 0; };
  double previous_step_norm = std::numeric_limits<double>::infinity();
  Eigen::MatrixX2d weighted_sum(n, 2), step(m, 2), displacement(m, 2);
  Eigen::VectorXd area_sum(n);
  Eigen::VectorXd x(2 * m), f(2 * m);
  PowerMesh trial;
  trial.w = mesh.w;
  for (int iteration = 0; iteration < options.max_iterations && !converged; ++iteration) {
    // (a) Liu Eq. 14: area-weighted mean of the one-ring's weighted circumcentres (the
    // gradients of the lifted triangles) plus grad w_0 / 2 = p - grad Phi_0.
    weighted_sum.setZero();
    area_sum.setZero();
    face_areas.resize(mesh.F.rows());
    for (Eigen::Index f_index = 0; f_index < mesh.F.rows(); ++f_index) {
      const int a = mesh.F(f_index, 0), b = mesh.F(f_index, 1), c = mesh.F(f_index, 2);
      const double area = signed_area(mesh.V, a, b, c);
      face_areas(f_index) = area;  // reused by the fold check below
      const Eigen::Vector2d center = weighted_circumcenter(mesh.V.row(a).transpose(), mesh.V.row(b).transpose(),
                                                           mesh.V.row(c).transpose(), mesh.w(a), mesh.w(b), mesh.w(c));
      for (const int corner : {a, b, c}) {
        weighted_sum.row(corner) += area * center.transpose();
        area_sum(corner) += area;
      }
    }
    // Movement (d) that the plain step would make: |step| + |w_0(p + step) - w_0(p)|, the
    // weight change bounded by its Taylor expansion (grad w_0 = 2p - 2 grad Phi_0,
    // Hess w_0 = 2I - 2 Hess Phi_0), so no extra evaluation of Phi_0 is needed.
    double plain_movement = 0;
    for (int k = 0; k < m; ++k) {
      const int i = free_vertices[k];
      step.row(k).setZero();
      if (area_sum(i) <= 0) continue;
      const Eigen::Vector2d p = mesh.V.row(i).transpose();
      const Eigen::Vector2d mean_center = weighted_sum.row(i).transpose() / area_sum(i);
      Eigen::Vector2d gradient;
      Eigen::Matrix2d hessian;
      phi0->gradient_and_hessian(p, gradient, hessian);
      const Eigen::Vector2d mismatch = mean_center - gradient;
      Eigen::Vector2d s;
      if (options.metric_preconditioning) {
        // Newton-like step in the local metric Hess Phi_0 (eigenvalues clamped
        // from below); Liu Eq. 14 is this step for Phi_0 = |p|^2 / 2.
        const double half_trace = 0.5 * (hessian(0, 0) + hessian(1, 1));
        const double half_difference = 0.5 * (hessian(0, 0) - hessian(1, 1));
        const double radius = std::sqrt(half_difference * half_difference + hessian(0, 1) * hessian(0, 1));
        if (half_trace - radius >= 0.1 * largest) {
          s = hessian.inverse() * mismatch;  // positive definite enough: no clamping
        } else {
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> local(hessian);
          const Eigen::Vector2d clamped = local.eigenvalues().cwiseMax(0.1 * largest);
          s = local.eigenvectors() * clamped.cwiseInverse().asDiagonal() * local.eigenvectors().transpose() * mismatch;
        }
      } else {
        s = step_scale * mismatch;
      }
      if (memory == 0) {
        if (s.dot(previous_step.row(k).transpose()) < 0) relaxation(k) *= 0.5;
        else relaxation(k) = std::min(1.0, 1.25 * relaxation(k));
        previous_step.row(k) = s.transpose();
        s *= relaxation(k);
      }
      step.row(k) = s.transpose();
      const Eigen::Matrix2d weight_hessian = 2 * Eigen::Matrix2d::Identity() - 2 * hessian;
      const double weight_change = std::abs((2 * p - 2 * gradient).dot(s)) + 0.5 * s.squaredNorm() * weight_hessian.norm();
      plain_movement = std::max(plain_movement, s.norm() + weight_change);
    }
    displacement = step;
    // (d) on the plain step: once Liu Eq. 14 itself would move every vertex by less than the
    // threshold, take that step (not an extrapolated one) and stop after it.
    const bool last_step = plain_movement < threshold;
    if (memory > 0 && !last_step) {
      // Restart when the plain step grew (the map changed or the extrapolation misled).
      const double step_norm = step.norm();
      if (step_norm > previous_step_norm) restart_acceleration();
      previous_step_norm = step_norm;
      for (int k = 0; k < m; ++k) {
        x(2 * k) = mesh.V(free_vertices[k], 0), x(2 * k + 1) = mesh.V(free_vertices[k], 1);
        f(2 * k) = step(k, 0), f(2 * k + 1) = step(k, 1);
      }
      // Ring buffer of the last memory + 1 steps and images (columns).
      const int slot = stored % (memory + 1);
      history_f.col(slot) = f;
      history_g.col(slot) = x + f;
      ++stored;
      const int columns = std::min(stored, memory + 1) - 1;
      if (columns >= 1) {
        // gamma = argmin |f_k - dF gamma|, x_{k+1} = g_k - dG gamma (Walker & Ni 2011), with
        // dF, dG the differences of consecutive steps / images, oldest first. Small dense
        // products by hand (Eigen's general product allocates and blocks for big matrices).
        for (int j = 0; j < columns; ++j) {
          const int newer = (stored - columns + j) % (memory + 1), older = (stored - columns + j - 1) % (memory + 1);
          dF.col(j) = history_f.col(newer) - history_f.col(older);
          dG.col(j) = history_g.col(newer) - history_g.col(older);
        }
        Eigen::MatrixXd normal(columns, columns);
        Eigen::VectorXd right(columns);
        for (int j = 0; j < columns; ++j) {
          right(j) = dF.col(j).dot(f);
          for (int l = 0; l <= j; ++l) normal(j, l) = normal(l, j) = dF.col(j).dot(dF.col(l));
        }
        normal.diagonal().array() += 1e-12 * normal.trace() + std::numeric_limits<double>::min();
        const Eigen::VectorXd gamma = normal.ldlt().solve(right);
        Eigen::VectorXd next = history_g.col((stored - 1) % (memory + 1));
        for (int j = 0; j < columns; ++j) next -= gamma(j) * dG.col(j);
        if (next.allFinite())
          for (int k = 0; k < m; ++k)
            displacement.row(k) << next(2 * k) - x(2 * k), next(2 * k + 1) - x(2 * k + 1);
      }
    }
    WeightedEdgeFlipsResult flips;
    bool accepted = false;
    trial.V = mesh.V;
    for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
      // Shorten the steps of vertices whose triangles would fold.
      for (int fold = 0; fold < 30; ++fold) {
        for (int k = 0; k < m; ++k) trial.V.row(free_vertices[k]) = mesh.V.row(free_vertices[k]) + displacement.row(k);
        bool folded = false;
        for (Eigen::Index f_index = 0; f_index < mesh.F.rows(); ++f_index) {
          const double area0 = face_areas(f_index);
          if (signed_area(trial.V, mesh.F(f_index, 0), mesh.F(f_index, 1), mesh.F(f_index, 2)) > 1e-3 * area0) continue;
          folded = true;
          for (int c = 0; c < 3; ++c) {
            const int vertex = mesh.F(f_index, c);
            if (!fixed[vertex]) displacement.row(free_index[vertex]) *= 0.5;
          }
        }
        if (!folded) break;
        restart_acceleration();
      }
      // (b) w_i' = w_0(p_i') (boundary and supported vertices do not move), (c) regular
      // triangulation from the previous one.
      for (const int i : free_vertices) trial.w(i) = phi0->weight(trial.V.row(i).transpose());
      trial.F = mesh.F;
      trial_neighbors = neighbors;
      flips = flip_to_locally_regular(trial.V, trial.w, trial.F, trial_neighbors);
      if (flips.success) {
        accepted = true;
      } else {
        displacement *= 0.5;
        restart_acceleration();
      }
    }
    if (!accepted) {
      result.message = "iteration " + std::to_string(iteration + 1) + ": the update would hide a vertex; stopped";
      break;
    }
    if (flips.flips > 0) restart_acceleration();  // the map changed with the triangulation
    // (d) the largest movement |p' - p| + |w' - w| of this iteration (accelerated or not),
    // and of the plain step from the same positions: both below the threshold.
    double movement = 0;
    for (int k = 0; k < m; ++k) {
      const int i = free_vertices[k];
      movement = std::max(movement, displacement.row(k).norm() + std::abs(trial.w(i) - mesh.w(i)));
    }
    std::swap(mesh.V, trial.V);
    std::swap(mesh.w, trial.w);
    std::swap(mesh.F, trial.F);
    trial.w = mesh.w;
    neighbors.swap(trial_neighbors);
    result.total_flips += flips.flips;
    ++result.iterations;
    result.final_movement = std::max(movement, plain_movement) / L;
    result.movement_history.push_back(result.final_movement);
    converged = movement < threshold && plain_movement < threshold;
    if (!converged &&
        !report_progress(options.progress, double(result.iterations) / options.max_iterations, "remeshing iterations")) {
      result.cancelled = true;
      result.message = cancelled_message();
      break;
    }
  }
  // Cancelled: only the plan, weights and triangulation reached are returned,
  // without the final statistics, loads and heights (the scene-level job
  // discards a cancelled run and writes nothing).
  if (result.cancelled) {
    result.positions = mesh.V;
    result.weights = mesh.w;
    result.triangles = mesh.F;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }
  update_power_mesh(mesh);
  const ForceDensityStatistics after = interior_statistics(mesh);
  result.mean_interior_force_density_after = after.mean;
  result.max_interior_force_density_after = after.maximum;
  result.discretization_error_after = stress_potential_discretization_error(mesh.V, mesh.F, mesh.w, *phi0);
  // (e) loads from the initial mesh's piecewise-linear pressure, then heights.
  // The pressure F_i^0 / A(p_i^0) lives on the input mesh M^0 (V, F), whose one-rings the
  // input loads were given on (w_0's flips of step 1 would change them, so a constant
  // pressure would no longer be constant).
  result.loads = transfer_loads_piecewise_linear(V, F, loads, mesh.V, mesh.F);
  PowerMeshEquilibrium equilibrium;
  const VerticalEquilibriumResult solved = equilibrium.solve(mesh, supported, result.loads, heights);
  result.heights = solved.success ? solved.heights : heights;
  if (!solved.success) result.message += (result.message.empty() ? "" : "; ") + std::string("heights: ") + solved.message;
  if (result.message.empty() && !converged)
    result.message = "movement " + std::to_string(result.final_movement) + " L still above the threshold after " +
                     std::to_string(result.iterations) + " iterations";
  result.success = converged && solved.success;
  result.positions = mesh.V;
  result.weights = mesh.w;
  result.triangles = mesh.F;
  result.edges = mesh.topology.edges;
  result.force_densities = mesh.hodge_star;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
