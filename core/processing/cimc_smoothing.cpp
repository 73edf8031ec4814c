#include "core/processing/cimc_smoothing.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/power/locally_regular_triangulation.h"
#include "core/processing/power_mesh.h"
#include "core/processing/weighted_edge_flips.h"

namespace voussoir {
namespace {

using RowSparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// d(4 A_i)/d w_m for all i, m on the mesh's triangulation (Liu Eq. 7 differentiated,
// star affine in w with Jacobian from hodge_star_weight_jacobian).
Eigen::SparseMatrix<double> area_jacobian(const PowerMesh& mesh) {
  const RowSparse star_jacobian = hodge_star_weight_jacobian(mesh.V, mesh.F, mesh.topology);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(star_jacobian.nonZeros()) * 2 + 4 * mesh.topology.edges.rows());
  for (Eigen::Index e = 0; e < mesh.topology.edges.rows(); ++e) {
    const int i = mesh.topology.edges(e, 0), j = mesh.topology.edges(e, 1);
    const double length_squared = (mesh.V.row(j) - mesh.V.row(i)).squaredNorm();
    const double lever_i = length_squared - mesh.w(j) + mesh.w(i), lever_j = length_squared - mesh.w(i) + mesh.w(j);
    for (RowSparse::InnerIterator it(star_jacobian, e); it; ++it) {
      entries.emplace_back(i, static_cast<int>(it.col()), it.value() * lever_i);
      entries.emplace_back(j, static_cast<int>(it.col()), it.value() * lever_j);
    }
    const double star = mesh.hodge_star(e);
    entries.emplace_back(i, i, star);
    entries.emplace_back(i, j, -star);
    entries.emplace_back(j, j, star);
    entries.emplace_back(j, i, -star);
  }
  Eigen::SparseMatrix<double> jacobian(mesh.V.rows(), mesh.V.rows());
  jacobian.setFromTriplets(entries.begin(), entries.end());
  return jacobian;
}

struct Measure {
  SmoothingIteration state;
  double merit = 0;  // sum of squared relative residuals
};

Measure measure(const PowerMesh& mesh, const std::vector<bool>& free, const Eigen::VectorXd& loads, double H) {
  Measure m;
  double worst = 0;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    if (!free[i]) continue;
    const double area = mesh.power_cell_areas(i);
    const double relative =
        area > 0 ? std::abs(2 * loads(i) - area * H) / (area * H) : std::numeric_limits<double>::infinity();
    worst = std::max(worst, relative);
    m.merit += std::isfinite(relative) ? relative * relative : std::numeric_limits<double>::infinity();
  }
  const SpreadStatistics spread = spread_statistics(mesh.power_cell_areas, free);
  m.state.max_relative_residual = worst;
  m.state.area_relative_std = spread.relative_std;
  m.state.area_min_over_max = spread.maximum > 0 ? spread.minimum / spread.maximum : 0;
  return m;
}

double median_curvature(const PowerMesh& mesh, const std::vector<bool>& free, const Eigen::VectorXd& loads) {
  std::vector<double> values;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
    if (free[i] && mesh.power_cell_areas(i) > 0) values.push_back(2 * loads(i) / mesh.power_cell_areas(i));
  if (values.empty()) return 0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// Liu Sec. 4.2: the regular triangulation with hidden-vertex removal, then every
// hidden vertex reset onto its lifted triangle and inserted back. Returns the
// number reset, -1 when a hidden vertex cannot be placed.
int reset_hidden_vertices(const Eigen::MatrixX2d& V, Eigen::VectorXd& w, Eigen::MatrixX3i& F, double lift) {
  const LocallyRegularResult regular = locally_regular_triangulation(V, w, F);
  if (!regular.success) return -1;
  F = regular.triangles;
  const Eigen::VectorXd phi = 0.5 * (V.rowwise().squaredNorm() - w);  // Liu Eq. 9
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (int v : regular.hidden_vertices) {
    const Eigen::Vector2d p = V.row(v).transpose();
    int found = -1;
    Eigen::Vector3d best(-1, -1, -1);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      const double area = cross(b - a, c - a);
      const Eigen::Vector3d barycentric(cross(b - p, c - p) / area, cross(c - p, a - p) / area, cross(a - p, b - p) / area);
      if (barycentric.minCoeff() > best.minCoeff()) {
        best = barycentric;
        found = static_cast<int>(f);
      }
    }
    if (found < 0 || best.minCoeff() < -1e-9) return -1;
    // Weight putting the lifted point on the lifted triangle's plane.
    double phi_v = 0;
    for (int k = 0; k < 3; ++k) phi_v += best(k) * phi(F(found, k));
    w(v) = p.squaredNorm() - 2 * phi_v;
    const int a = F(found, 0), b = F(found, 1), c = F(found, 2);
    {
      // Lowered just below the plane (weight raised) so the reinserted cell is open
      // and dA_v/dw_v > 0 (see CimcSmoothingOptions::reset_lift).
      const double scale = ((V.row(a) - V.row(b)).squaredNorm() + (V.row(b) - V.row(c)).squaredNorm() +
                            (V.row(c) - V.row(a)).squaredNorm()) / 3;
      w(v) += lift * scale;
    }
    int on_edge = -1;
    for (int k = 0; k < 3; ++k)
      if (best(k) < 1e-9) on_edge = k;
    if (on_edge < 0) {
      F.row(found) << a, b, v;
      F.conservativeResize(F.rows() + 2, 3);
      F.row(F.rows() - 2) << b, c, v;
      F.row(F.rows() - 1) << c, a, v;
    } else {
      // On the edge opposite corner on_edge: split both triangles of that edge.
      const int apex = F(found, on_edge), e0 = F(found, (on_edge + 1) % 3), e1 = F(found, (on_edge + 2) % 3);
      F.row(found) << apex, e0, v;
      F.conservativeResize(F.rows() + 1, 3);
      F.row(F.rows() - 1) << apex, v, e1;
      for (Eigen::Index g = 0; g < F.rows() - 1; ++g)
        for (int k = 0; k < 3; ++k)
          if (F(g, k) == e1 && F(g, (k + 1) % 3) == e0) {
            const int other = F(g, (k + 2) % 3);
            F.row(g) << e1, v, other;
            F.conservativeResize(F.rows() + 1, 3);
            F.row(F.rows() - 1) << v, e0, other;
            g = F.rows();
            break;
          }
    }
  }
  return static_cast<int>(regular.hidden_vertices.size());
}

enum class Rule { Full, Diagonal, Sequential, Averaging };

// Liu Eq. 7 at one vertex from its own triangles (the power cell of i depends only on w_i
// and its 1-ring): 4 A_i = sum_j star_ij (|e_ij|^2 - w_j + w_i) and its derivative
// d(4 A_i)/d w_i = sum_j [star_ij + d star_ij/d w_i (|e_ij|^2 - w_j + w_i)], summed per
// triangle (i, j, k) over its two edges at i (each interior edge gets both halves of Liu Eq. 5).
struct LocalArea {
  double four_area = 0, derivative = 0;
};

LocalArea local_power_cell_area(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const Eigen::MatrixX3i& F,
                                const std::vector<int>& faces, int i) {
  LocalArea local;
  for (const int f : faces) {
    int corner = 0;
    while (F(f, corner) != i) ++corner;
    const int j = F(f, (corner + 1) % 3), k = F(f, (corner + 2) % 3);
    const Eigen::Vector2d p_i = V.row(i), p_j = V.row(j), p_k = V.row(k);
    const Eigen::Vector2d u = p_j - p_i, v = p_k - p_i;
    const double doubled_area = std::abs(u.x() * v.y() - u.y() * v.x());
    const double cot_i = u.dot(v) / doubled_area;
    const double cot_j = (p_i - p_j).dot(p_k - p_j) / doubled_area;
    const double cot_k = (p_i - p_k).dot(p_j - p_k) / doubled_area;
    // Edge i-j (apex k) and edge i-k (apex j): half stars of Liu Eq. 5 and their w_i-derivatives.
    const double length_ij = u.squaredNorm(), length_ik = v.squaredNorm();
    const double star_ij = 0.5 * (cot_k + ((w(i) - w(k)) * cot_j + (w(j) - w(k)) * cot_i) / length_ij);
    const double star_ik = 0.5 * (cot_j + ((w(i) - w(j)) * cot_k + (w(k) - w(j)) * cot_i) / length_ik);
    const double lever_ij = length_ij - w(j) + w(i), lever_ik = length_ik - w(k) + w(i);
    local.four_area += star_ij * lever_ij + star_ik * lever_ik;
    local.derivative += star_ij + 0.5 * cot_j / length_ij * lever_ij + star_ik + 0.5 * cot_k / length_ik * lever_ik;
  }
  return local;
}

// One Gauss-Seidel sweep of Liu Eq. 8 on the fixed triangulation F: the free vertices in
// order, each updated with the already-updated weights of its neighbours,
// w_i <- w_i - lambda (4 A_i - 8 F_i / H) / (d(4 A_i)/d w_i). Returns the new weights.
Eigen::VectorXd eq8_sequential_sweep(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                     const std::vector<std::vector<int>>& vertex_faces, const Eigen::VectorXd& w,
                                     const std::vector<int>& free_vertices, const Eigen::VectorXd& loads, double H,
                                     double lambda) {
  Eigen::VectorXd updated = w;
  for (const int i : free_vertices) {
    const LocalArea local = local_power_cell_area(V, updated, F, vertex_faces[i], i);
    if (!(local.derivative != 0)) continue;
    updated(i) -= lambda * (local.four_area - 8 * loads(i) / H) / local.derivative;
  }
  return updated;
}

std::vector<std::vector<int>> faces_of_vertices(const Eigen::MatrixX3i& F, int n) {
  std::vector<std::vector<int>> faces(static_cast<size_t>(n));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) faces[F(f, c)].push_back(static_cast<int>(f));
  return faces;
}

// Fig. 5f: the step to the mean of the neighbours' weights at every free vertex. #V.
Eigen::VectorXd averaging_step(const PowerMesh& mesh, const FreeVertices& free) {
  const Eigen::Index n = mesh.V.rows();
  Eigen::VectorXd step = Eigen::VectorXd::Zero(n), sum = Eigen::VectorXd::Zero(n), count = Eigen::VectorXd::Zero(n);
  for (Eigen::Index e = 0; e < mesh.topology.edges.rows(); ++e) {
    const int i = mesh.topology.edges(e, 0), j = mesh.topology.edges(e, 1);
    sum(i) += mesh.w(j), count(i) += 1;
    sum(j) += mesh.w(i), count(j) += 1;
  }
  for (int i : free.list) step(i) = sum(i) / count(i) - mesh.w(i);
  return step;
}

// The Newton step on g_i(w) = 4 A_i(w) - 8 F_i / H (Liu Eq. 6-7) at the free vertices:
// Liu Eq. 8 (the Jacobian's diagonal) or the full sparse Jacobian. False when that is singular.
bool newton_step(const PowerMesh& mesh, const FreeVertices& free, const Eigen::VectorXd& loads, double H, Rule rule,
                 Eigen::VectorXd& step) {
  step = Eigen::VectorXd::Zero(mesh.V.rows());
  const std::vector<int>& list = free.list;
  Eigen::VectorXd g(static_cast<Eigen::Index>(list.size()));
  for (size_t k = 0; k < list.size(); ++k)
    g(static_cast<Eigen::Index>(k)) = 4 * mesh.power_cell_areas(list[k]) - 8 * loads(list[k]) / H;
  const Eigen::SparseMatrix<double> jacobian = area_jacobian(mesh);
  if (rule == Rule::Diagonal) {
    for (size_t k = 0; k < list.size(); ++k) step(list[k]) = -g(static_cast<Eigen::Index>(k)) / jacobian.coeff(list[k], list[k]);
    return true;
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (int col = 0; col < jacobian.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(jacobian, col); it; ++it)
      if (free.index[it.row()] >= 0 && free.index[col] >= 0)
        entries.emplace_back(free.index[it.row()], free.index[col], it.value());
  Eigen::SparseMatrix<double> reduced(g.size(), g.size());
  reduced.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(reduced);
  if (lu.info() != Eigen::Success) return false;
  const Eigen::VectorXd delta = lu.solve(-g);
  for (size_t k = 0; k < list.size(); ++k) step(list[k]) = delta(static_cast<Eigen::Index>(k));
  return true;
}

// What one iteration shares with its damped trials.
struct SmoothingProblem {
  const FreeVertices& free;
  const Eigen::VectorXd& loads;
  double H;
  Rule rule;
  const CimcSmoothingOptions& options;
};

// A damped trial: its mesh, measure and what its flips did.
struct SmoothingTrial {
  PowerMesh mesh;
  Measure measure;
  WeightedEdgeFlipsResult flips;
  int reset = 0;  // hidden vertices reset onto their lifted triangle
};

// The trial weights made regular by edge flips; a vertex that would hide is reset onto its
// lifted triangle when asked (Liu Sec. 4.2). False when the trial keeps no valid triangulation.
bool regularise_trial(const PowerMesh& mesh, const SmoothingProblem& problem, SmoothingTrial& trial) {
  trial.flips = flip_to_locally_regular(trial.mesh.V, trial.mesh.w, trial.mesh.F);
  trial.reset = 0;
  if (trial.flips.success || !problem.options.reset_hidden_vertices || problem.options.keep_topology)
    return trial.flips.success;
  trial.reset = reset_hidden_vertices(trial.mesh.V, trial.mesh.w, trial.mesh.F, problem.options.reset_lift);
  if (trial.reset < 0) return false;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
    if (!problem.free.is_free[i]) trial.mesh.w(i) = mesh.w(i);  // (only free vertices can hide: boundary ones never do)
  trial.flips = flip_to_locally_regular(trial.mesh.V, trial.mesh.w, trial.mesh.F);
  trial.flips.success = true;  // degenerate (zero-star) edges of the inserted vertices are fine
  return true;
}

// The damped step: lambda halved from options.damping (1 for averaging) until the trial keeps
// every vertex (and the topology, if asked) and, for the full Newton step, lowers the merit.
// Returns false when no trial was accepted; lambda is the one taken.
bool damped_step(const PowerMesh& mesh, const Measure& current, const Eigen::VectorXd& step,
                 const std::vector<std::vector<int>>& vertex_faces, const SmoothingProblem& problem,
                 SmoothingTrial& trial, double& lambda) {
  const CimcSmoothingOptions& options = problem.options;
  lambda = problem.rule == Rule::Averaging ? 1.0 : options.damping;
  for (int halving = 0; halving <= options.max_halvings; ++halving, lambda *= 0.5) {
    trial.mesh.V = mesh.V;
    trial.mesh.w = problem.rule == Rule::Sequential
                       ? eq8_sequential_sweep(mesh.V, mesh.F, vertex_faces, mesh.w, problem.free.list, problem.loads,
                                              problem.H, lambda)
                       : Eigen::VectorXd(mesh.w + lambda * step);
    trial.mesh.F = mesh.F;
    if (!regularise_trial(mesh, problem, trial)) continue;    // would hide a vertex
    if (options.keep_topology && trial.flips.flips > 0) continue;  // topology must stay
    if (trial.flips.flips > 0 || trial.reset > 0) {
      update_power_mesh(trial.mesh);
    } else {
      trial.mesh.topology = mesh.topology;
      update_power_mesh_weights(trial.mesh);
    }
    trial.measure = measure(trial.mesh, problem.free.is_free, problem.loads, problem.H);
    // A reset vertex has an empty cell (infinite relative residual): taken as in the paper.
    if (!std::isfinite(trial.measure.merit) && trial.reset == 0) continue;
    // The full Newton step is globalised by a decrease of the residual merit.
    if (problem.rule == Rule::Full && trial.reset == 0 && trial.measure.merit > current.merit &&
        halving < options.max_halvings)
      continue;
    return true;
  }
  return false;
}

// Newton or Liu Eq. 8 iterations (or Fig. 5f averaging) until the residual is below tolerance.
// Returns why they stopped; mesh and current hold the state reached.
SmoothingStop smoothing_iterations(const SmoothingProblem& problem, PowerMesh& mesh, Measure& current,
                                   CimcSmoothingResult& result) {
  const CimcSmoothingOptions& options = problem.options;
  const int n = static_cast<int>(mesh.V.rows());
  std::vector<std::vector<int>> vertex_faces;  // Rule::Sequential: triangles at each vertex of mesh.F
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    if (current.state.max_relative_residual < options.tolerance && problem.rule != Rule::Averaging) break;
    Eigen::VectorXd step = Eigen::VectorXd::Zero(n);
    if (problem.rule == Rule::Averaging) {
      step = averaging_step(mesh, problem.free);
    } else if (problem.rule == Rule::Sequential) {
      vertex_faces = faces_of_vertices(mesh.F, n);  // the sweep itself runs in the damping loop (lambda per vertex)
    } else if (!newton_step(mesh, problem.free, problem.loads, problem.H, problem.rule, step)) {
      result.message = "the Newton system is singular at iteration " + std::to_string(iteration + 1);
      return SmoothingStop::SingularNewton;
    }
    SmoothingTrial trial;
    double lambda = 0;
    if (!damped_step(mesh, current, step, vertex_faces, problem, trial, lambda)) {
      result.message = "iteration " + std::to_string(iteration + 1) +
                       ": no damped step keeps every vertex (and the topology, if asked); stopped";
      return SmoothingStop::NoAcceptableStep;
    }
    mesh = std::move(trial.mesh);
    current = trial.measure;
    current.state.damping = lambda;
    current.state.flips = trial.flips.flips;
    current.state.hidden_reset = trial.reset;
    result.total_flips += trial.flips.flips;
    result.history.push_back(current.state);
    ++result.iterations;
    if (!report_progress(options.progress, double(result.iterations) / options.max_iterations, "CIMC iterations")) {
      result.message = cancelled_message();
      return SmoothingStop::Cancelled;
    }
  }
  return current.state.max_relative_residual < options.tolerance ? SmoothingStop::Converged
                                                                 : SmoothingStop::IterationLimit;
}

// Smoothing of Liu Sec. 4.2 by one rule: the free vertices and H, the iterations, then
// heights from vertical equilibrium (Liu Eq. 2) unless cancelled.
CimcSmoothingResult run(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::VectorXd& w,
                        const std::vector<bool>& supported, const Eigen::VectorXd& loads,
                        const Eigen::VectorXd& heights, const CimcSmoothingOptions& options, Rule rule) {
  const auto start = std::chrono::steady_clock::now();
  CimcSmoothingResult result;
  PowerMesh mesh{V, w, F, {}, {}, {}};
  update_power_mesh(mesh);
  const FreeVertices free = free_vertices(mesh, supported);
  const double H = options.mean_curvature > 0 ? options.mean_curvature : median_curvature(mesh, free.is_free, loads);
  result.mean_curvature = H;
  Measure current = measure(mesh, free.is_free, loads, H);
  result.history.push_back(current.state);
  if (free.list.empty()) {
    result.stop = SmoothingStop::NothingToSmooth;
    result.message = "no interior unsupported vertex to smooth";
  } else if (!(H > 0)) {
    result.stop = SmoothingStop::NonPositiveCurvature;
    result.message = "mean curvature H is not positive (loads or cell areas <= 0)";
  } else {
    result.stop = smoothing_iterations({free, loads, H, rule, options}, mesh, current, result);
  }
  result.cancelled = result.stop == SmoothingStop::Cancelled;
  result.final_relative_residual = current.state.max_relative_residual;
  result.success = result.stop == SmoothingStop::Converged;
  if (result.stop == SmoothingStop::IterationLimit)
    result.message = "residual " + std::to_string(current.state.max_relative_residual) + " above tolerance after " +
                     std::to_string(result.iterations) + " iterations";
  result.weights = mesh.w;
  result.triangles = mesh.F;
  result.edges = mesh.topology.edges;
  result.force_densities = mesh.hodge_star;
  result.power_cell_areas = mesh.power_cell_areas;
  // Cancelled: the state reached is returned as it is, without the heights
  // solve (the scene-level job discards a cancelled run and writes nothing).
  if (!result.cancelled) {
    PowerMeshEquilibrium equilibrium;
    const VerticalEquilibriumResult solved = equilibrium.solve(mesh, supported, loads, heights);
    result.heights_solved = solved.success;
    result.heights = solved.success ? solved.heights : heights;
    if (!solved.success) {
      result.success = false;
      result.message += (result.message.empty() ? "" : "; ") + std::string("heights: ") + solved.message;
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

CimcSmoothingResult cimc_smoothing(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::VectorXd& w,
                                   const std::vector<bool>& supported, const Eigen::VectorXd& loads,
                                   const Eigen::VectorXd& heights, const CimcSmoothingOptions& options) {
  const Rule rule = options.update == NewtonUpdate::Full          ? Rule::Full
                    : options.update == NewtonUpdate::Eq8Sequential ? Rule::Sequential
                                                                    : Rule::Diagonal;
  return run(V, F, w, supported, loads, heights, options, rule);
}

CimcSmoothingResult weight_averaging_smoothing(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                               const Eigen::VectorXd& w, const std::vector<bool>& supported,
                                               const Eigen::VectorXd& loads, const Eigen::VectorXd& heights,
                                               const CimcSmoothingOptions& options) {
  return run(V, F, w, supported, loads, heights, options, Rule::Averaging);
}

Eigen::MatrixXd power_cell_area_jacobian_dense(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                               const Eigen::VectorXd& w) {
  PowerMesh mesh{V, w, F, {}, {}, {}};
  update_power_mesh(mesh);
  return Eigen::MatrixXd(area_jacobian(mesh));
}

}  // namespace voussoir
