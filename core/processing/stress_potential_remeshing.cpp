#include "core/processing/stress_potential_remeshing.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>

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
// (the step normalisation of Eq. 14, see the header of stress_potential_remeshing.cpp).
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
  // Step 1: Phi_0, analytic or estimated (Eq. 9 + butterfly subdivision).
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
  result.initial_edges = mesh.topology.edges;
  result.initial_force_densities = mesh.hodge_star;
  const ForceDensityStatistics before = interior_statistics(mesh);
  result.mean_interior_force_density_before = before.mean;
  result.max_interior_force_density_before = before.maximum;
  result.discretization_error_before = stress_potential_discretization_error(mesh.V, mesh.F, mesh.w, *phi0);
  const Eigen::MatrixX3i initial_triangles = mesh.F;

  const double L = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  // Eq. 14 applied to s Phi (same minimiser of Eq. 11, E scales by s): s = 1 / largest
  // Hessian eigenvalue keeps the fixed-point step from overshooting for stiff potentials.
  const double largest = largest_hessian_eigenvalue(V, *phi0);
  const double step_scale = largest > 1 ? 1 / largest : 1.0;
  bool converged = false;
  // Per-vertex relaxation: halved whenever a vertex's step reverses direction,
  // which ends the limit cycles a discontinuous triangulation change can cause.
  Eigen::VectorXd relaxation = Eigen::VectorXd::Ones(n);
  Eigen::MatrixX2d previous_displacement = Eigen::MatrixX2d::Zero(n, 2);
  for (int iteration = 0; iteration < options.max_iterations && !converged; ++iteration) {
    // (a) Eq. 14: area-weighted mean of the one-ring's weighted circumcentres (the
    // gradients of the lifted triangles) plus grad w_0 / 2 = p - grad Phi_0.
    const Eigen::MatrixX2d centers = weighted_circumcenters(mesh.V, mesh.F, mesh.w);
    Eigen::MatrixX2d weighted_sum = Eigen::MatrixX2d::Zero(n, 2);
    Eigen::VectorXd area_sum = Eigen::VectorXd::Zero(n);
    face_areas.resize(mesh.F.rows());
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      const double area = signed_area(mesh.V, mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2));
      face_areas(f) = area;  // reused by the fold check below
      for (int c = 0; c < 3; ++c) {
        weighted_sum.row(mesh.F(f, c)) += area * centers.row(f);
        area_sum(mesh.F(f, c)) += area;
      }
    }
    Eigen::MatrixX2d displacement = Eigen::MatrixX2d::Zero(n, 2);
    for (int i = 0; i < n; ++i) {
      if (fixed[i] || area_sum(i) <= 0) continue;
      const Eigen::Vector2d p = mesh.V.row(i).transpose();
      const Eigen::Vector2d mean_center = weighted_sum.row(i).transpose() / area_sum(i);
      Eigen::Vector2d gradient;
      Eigen::Matrix2d hessian;
      phi0->gradient_and_hessian(p, gradient, hessian);
      const Eigen::Vector2d mismatch = mean_center - gradient;
      if (options.metric_preconditioning) {
        // Newton-like step in the local metric Hess Phi_0 (eigenvalues clamped
        // from below); Eq. 14 is this step for Phi_0 = |p|^2 / 2.
        const double half_trace = 0.5 * (hessian(0, 0) + hessian(1, 1));
        const double radius = std::hypot(0.5 * (hessian(0, 0) - hessian(1, 1)), hessian(0, 1));
        Eigen::Matrix2d inverse;
        if (half_trace - radius >= 0.1 * largest) {
          inverse = hessian.inverse();  // positive definite enough: no clamping
        } else {
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> local(hessian);
          const Eigen::Vector2d clamped = local.eigenvalues().cwiseMax(0.1 * largest);
          inverse = local.eigenvectors() * clamped.cwiseInverse().asDiagonal() * local.eigenvectors().transpose();
        }
        displacement.row(i) = (inverse * mismatch).transpose();
      } else {
        displacement.row(i) = (step_scale * mismatch).transpose();
      }
    }
    for (int i = 0; i < n; ++i) {
      if (displacement.row(i).dot(previous_displacement.row(i)) < 0) relaxation(i) *= 0.5;
      displacement.row(i) *= relaxation(i);
    }
    PowerMesh trial;
    WeightedEdgeFlipsResult flips;
    bool accepted = false;
    for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
      // Shorten the steps of vertices whose triangles would fold.
      for (int fold = 0; fold < 30; ++fold) {
        trial.V = mesh.V + displacement;
        bool folded = false;
        for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
          const double area0 = face_areas(f);
          if (signed_area(trial.V, mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)) > 1e-3 * area0) continue;
          folded = true;
          for (int c = 0; c < 3; ++c) displacement.row(mesh.F(f, c)) *= 0.5;
        }
        if (!folded) break;
      }
      // (b) w_i' = w_0(p_i'), (c) regular triangulation from the previous one.
      trial.w.resize(n);
      for (int i = 0; i < n; ++i) trial.w(i) = phi0->weight(trial.V.row(i).transpose());
      trial.F = mesh.F;
      trial_neighbors = neighbors;
      flips = flip_to_locally_regular(trial.V, trial.w, trial.F, trial_neighbors);
      if (flips.success) accepted = true;
      else displacement *= 0.5;
    }
    if (!accepted) {
      result.message = "iteration " + std::to_string(iteration + 1) + ": the update would hide a vertex; stopped";
      break;
    }
    // (d) movement.
    double movement = 0;
    for (int i = 0; i < n; ++i)
      movement = std::max(movement, displacement.row(i).norm() + std::abs(trial.w(i) - mesh.w(i)));
    mesh = std::move(trial);
    neighbors.swap(trial_neighbors);
    previous_displacement = displacement;
    result.total_flips += flips.flips;
    ++result.iterations;
    result.final_movement = movement / L;
    converged = movement < options.movement_threshold * L;
  }
  update_power_mesh(mesh);
  const ForceDensityStatistics after = interior_statistics(mesh);
  result.mean_interior_force_density_after = after.mean;
  result.max_interior_force_density_after = after.maximum;
  result.discretization_error_after = stress_potential_discretization_error(mesh.V, mesh.F, mesh.w, *phi0);
  // (e) loads from the initial mesh's piecewise-linear pressure, then heights.
  result.loads = transfer_loads_piecewise_linear(V, initial_triangles, loads, mesh.V, mesh.F);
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
