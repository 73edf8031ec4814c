// Smoothing, remeshing and editing on the power-diagram parameterisation
// (Liu et al. 2013 Sec. 4-6): the paper's Table 1 workloads and the
// reproductions of Fig. 5, 6 and 8, each printing the paper's figure beside ours.
//
//   bench_processing table              Table 1 rows + one unconstrained edit at 10k vertices
//   bench_processing fig5               CIMC smoothing vs weight averaging (Fig. 5)
//   bench_processing fig6 [PNG_DIR]     remeshing a grid, Phi = x^2 + 5y^2 + xy (Fig. 6), histogram PNGs
//   bench_processing fig8               face stress deviation before/after remeshing (Fig. 8)
//   bench_processing reset-hidden [N [CELLS [AMPLITUDE [LIFT]]]]  Sec. 4.2 hidden-vertex reset vs the default on N random
//                                       cases (CELLS x CELLS grid, weights up to AMPLITUDE cell areas; 300 10 0.4)
//   bench_processing profile            Fig. 6c time split (Phi_0 construction vs iterations)
//   bench_processing remesh-sweep [N [M]]  remeshing over N random grid-like plans (analytic and estimated Phi_0;
//                                       40), Anderson memory M (default 5; 0 = plain iteration)
//   bench_processing examples DIR       writes the example scenes of examples/processing/

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/power/mesh_from_weights.h"
#include "core/processing/cimc_smoothing.h"
#include "core/processing/face_stress_tensor.h"
#include "core/processing/plan_grid_triangulation.h"
#include "core/processing/power_mesh.h"
#include "core/processing/stress_potential.h"
#include "core/processing/stress_potential_remeshing.h"
#include "core/processing/weight_edit_session.h"
#include "core/processing/weight_editing.h"
#include "core/processing/weighted_edge_flips.h"
#include "core/scene_io.h"
#include "tests/bench/histogram_png.h"
#include "tests/bench/processing_workloads.h"

using namespace voussoir;
using namespace voussoir::bench;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Median wall time of `repeats` runs of f.
double median_seconds(int repeats, const std::function<void()>& f) {
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    f();
    times.push_back(seconds_since(start));
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// ---------------------------------------------------------------------- modes

int fig5() {
  const SmoothingCase c = fig5_case(12);
  std::printf("Fig. 5: supported boundary, H = 1, F_i = 0.03, %ld vertices (paper: 172), random initial weights\n",
              static_cast<long>(c.mesh.V.rows()));
  CimcSmoothingOptions options;
  options.mean_curvature = 1;
  options.max_iterations = 35;
  const CimcSmoothingResult newton = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
  CimcSmoothingOptions eq8 = options;
  eq8.update = NewtonUpdate::Eq8Diagonal;
  const CimcSmoothingResult diagonal = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, eq8);
  CimcSmoothingOptions sequential_options = options;
  sequential_options.update = NewtonUpdate::Eq8Sequential;
  const CimcSmoothingResult sequential =
      cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, sequential_options);
  // How many iterations the two Liu Eq. 8 variants need to reach the tolerance, when let run.
  auto iterations_to_tolerance = [&](NewtonUpdate update) {
    CimcSmoothingOptions long_run = options;
    long_run.update = update;
    long_run.max_iterations = 3000;
    const CimcSmoothingResult r = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, long_run);
    return r.success ? r.iterations : -1;
  };
  const int diagonal_to_tolerance = iterations_to_tolerance(NewtonUpdate::Eq8Diagonal);
  const int sequential_to_tolerance = iterations_to_tolerance(NewtonUpdate::Eq8Sequential);
  // Why the point iterations are slow: their iteration matrices linearised at the CIMC
  // solution (J = d(4A)/dw over the free vertices, a weighted Laplacian; D its diagonal,
  // L / U its strict lower / upper parts in the sweep order): Jacobi I - D^-1 J,
  // Gauss-Seidel -(D + L)^-1 U. Spectral radius rho: about -1 / log10(rho) sweeps per decade.
  double jacobi_radius = 0, gauss_seidel_radius = 0;
  {
    const Eigen::MatrixXd full = power_cell_area_jacobian_dense(c.mesh.V, newton.triangles, newton.weights);
    std::vector<int> free_vertices;
    const std::vector<bool> boundary = boundary_vertex_mask(triangle_edge_topology(newton.triangles, static_cast<int>(c.w.size())),
                                                            static_cast<int>(c.w.size()));
    for (int i = 0; i < static_cast<int>(c.w.size()); ++i)
      if (!boundary[i] && !c.supported[i]) free_vertices.push_back(i);
    const int m = static_cast<int>(free_vertices.size());
    Eigen::MatrixXd J(m, m);
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) J(a, b) = full(free_vertices[a], free_vertices[b]);
    const Eigen::MatrixXd D = J.diagonal().asDiagonal();
    const Eigen::MatrixXd jacobi = Eigen::MatrixXd::Identity(m, m) - D.inverse() * J;
    const Eigen::MatrixXd lower = J.triangularView<Eigen::Lower>(), upper = J.triangularView<Eigen::StrictlyUpper>();
    const Eigen::MatrixXd gauss_seidel = -lower.inverse() * upper;
    jacobi_radius = Eigen::EigenSolver<Eigen::MatrixXd>(jacobi, false).eigenvalues().cwiseAbs().maxCoeff();
    gauss_seidel_radius = Eigen::EigenSolver<Eigen::MatrixXd>(gauss_seidel, false).eigenvalues().cwiseAbs().maxCoeff();
  }
  // Over-relaxed sweep (SOR, lambda > 1 per vertex) with Young's optimum for the linearisation,
  // omega = 2 / (1 + sqrt(1 - rho_Jacobi^2)): outside the paper (lambda starts at 1), shown for scale.
  const double omega = 2 / (1 + std::sqrt(std::max(0.0, 1 - jacobi_radius * jacobi_radius)));
  CimcSmoothingOptions sor_options = options;
  sor_options.update = NewtonUpdate::Eq8Sequential;
  sor_options.damping = omega;
  const CimcSmoothingResult sor = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, sor_options);
  CimcSmoothingOptions averaging_options = options;
  averaging_options.max_iterations = 500;
  const CimcSmoothingResult averaging =
      weight_averaging_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, averaging_options);
  std::printf("\nmax |2F_i - A_i H| / (A_i H) per iteration (power-cell area std/mean in brackets)\n");
  std::printf("%5s  %-26s %-26s %-26s %-26s\n", "iter", "CIMC, full Newton", "Liu Eq. 8, all at once", "Eq. 8, sequential sweep",
              "weight averaging (5f)");
  auto cell = [](const CimcSmoothingResult& r, size_t k) {
    char text[64];
    if (k < r.history.size())
      std::snprintf(text, sizeof(text), "%.3e [%.4f]", r.history[k].max_relative_residual, r.history[k].area_relative_std);
    else
      std::snprintf(text, sizeof(text), "(converged)");
    return std::string(text);
  };
  for (size_t k : {0, 1, 2, 3, 4, 5, 6, 8, 10, 15, 20, 25, 30, 35}) {
    std::printf("%5zu  %-26s %-26s %-26s %-26s\n", k, cell(newton, k).c_str(), cell(diagonal, k).c_str(),
                cell(sequential, k).c_str(), cell(averaging, k).c_str());
  }
  std::printf("%5d  %-26s %-26s %-26s %-26s\n", 500, "", "", "", cell(averaging, 500).c_str());
  std::printf("\n%-34s %-44s %s\n", "", "paper (Fig. 5, Sec. 4.2)", "ours");
  std::printf("%-34s %-44s %d iterations to %.2e, %.4f s\n", "CIMC smoothing", "smooth after 35 iterations, 0.05 s",
              newton.iterations, newton.final_relative_residual, newton.seconds);
  std::printf("%-34s %-44s residual %.2e after 35 iterations\n", "Liu Eq. 8, all vertices at once", "(the paper's update rule)",
              diagonal.final_relative_residual);
  std::printf("%-34s %-44s residual %.2e after %d sweeps%s\n", "Liu Eq. 8, sequential (Gauss-Seidel)",
              "\"applying this formula to each vertex\"", sequential.final_relative_residual, sequential.iterations,
              sequential.success ? " (below 1e-6)" : "");
  std::printf("%-34s %-44s all at once: %d, sequential: %d (-1: not within 3000)\n", "Liu Eq. 8 iterations to 1e-6", "(35)",
              diagonal_to_tolerance, sequential_to_tolerance);
  std::printf("%-34s %-44s all at once %.4f (%.0f per decade), sequential %.4f (%.0f per decade)\n",
              "Liu Eq. 8 linearised at the solution", "spectral radius of the iteration", jacobi_radius,
              -1 / std::log10(jacobi_radius), gauss_seidel_radius, -1 / std::log10(gauss_seidel_radius));
  std::printf("%-34s %-44s residual %.2e after %d sweeps%s\n", "Liu Eq. 8 sequential, over-relaxed", "(not in the paper: lambda = 1)",
              sor.final_relative_residual, sor.iterations, sor.success ? " (below 1e-6)" : "");
  std::printf("%-34s %-44s lambda = %.3f (Young's optimum from the Jacobi radius)\n", "", "", omega);
  std::printf("%-34s %-44s residual %.2e after 500 iterations\n", "weight averaging", "does not converge after 500",
              averaging.final_relative_residual);
  const bool ok = newton.success && newton.iterations <= 35 && averaging.final_relative_residual > 1e-2;
  std::printf("\nresult: CIMC residual below 1e-6 within 35 iterations: %s; averaging stays above 1e-2: %s\n",
              newton.success && newton.iterations <= 35 ? "yes" : "NO", averaging.final_relative_residual > 1e-2 ? "yes" : "NO");
  return ok ? 0 : 1;
}

int fig6(const std::string& png_dir) {
  const RemeshCase c = fig6_case();
  std::printf("Fig. 6: grid-like plan, %ld vertices (paper: 289), Phi = x^2 + 5y^2 + xy\n", static_cast<long>(c.mesh.V.rows()));
  StressPotentialRemeshingOptions analytic;
  analytic.analytic_potential = parse_quadratic_potential("fig6");
  const StressPotentialRemeshingResult b = stress_potential_remeshing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, analytic);
  const StressPotentialRemeshingResult e = stress_potential_remeshing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, {});
  auto reduction = [](const StressPotentialRemeshingResult& r) {
    return 100 * (r.mean_interior_force_density_before - r.mean_interior_force_density_after) / r.mean_interior_force_density_before;
  };
  std::printf("\n%-28s %-22s %s\n", "", "paper", "ours");
  std::printf("%-28s %-22s %.1f%% (mean %.3f -> %.3f, max %.2f -> %.2f), %d iterations, %.3f s\n",
              "(b) analytic Phi", "-24% mean, 90 it", -reduction(b), b.mean_interior_force_density_before,
              b.mean_interior_force_density_after, b.max_interior_force_density_before, b.max_interior_force_density_after,
              b.iterations, b.seconds);
  std::printf("%-28s %-22s %.1f%% (mean %.3f -> %.3f, max %.2f -> %.2f), %d iterations, %.3f s\n",
              "(c) estimated Phi_0", "-25% mean, 100 it", -reduction(e), e.mean_interior_force_density_before,
              e.mean_interior_force_density_after, e.max_interior_force_density_before, e.max_interior_force_density_after,
              e.iterations, e.seconds);
  std::printf("discretisation error Liu Eq. 11: (b) %.5f -> %.5f, (c) %.5f -> %.5f; converged: (b) %s (c) %s\n",
              b.discretization_error_before, b.discretization_error_after, e.discretization_error_before,
              e.discretization_error_after, b.success ? "yes" : b.message.c_str(), e.success ? "yes" : e.message.c_str());
  std::printf("total load: %.6f before, %.6f (b), %.6f (c)\n", c.loads.sum(), b.loads.sum(), e.loads.sum());
  if (!png_dir.empty()) {
    const int n = static_cast<int>(c.mesh.V.rows());
    const std::vector<double> before = interior_values(c.mesh.F, n, b.initial_force_densities);
    Eigen::MatrixX3i F0 = c.mesh.F;
    const std::vector<double> after_b = interior_values(b.triangles, n, b.force_densities);
    const std::vector<double> after_e = interior_values(e.triangles, n, e.force_densities);
    const double top = 1.05 * std::max({*std::max_element(before.begin(), before.end()),
                                         *std::max_element(after_b.begin(), after_b.end()),
                                         *std::max_element(after_e.begin(), after_e.end())});
    const std::string path = png_dir + "/fig6_force_density_histograms.png";
    char tb[64], tc[64], ta[64];
    std::snprintf(ta, sizeof(ta), "(a) grid, mean %.2f", b.mean_interior_force_density_before);
    std::snprintf(tb, sizeof(tb), "(b) analytic, mean %.2f", b.mean_interior_force_density_after);
    std::snprintf(tc, sizeof(tc), "(c) estimated, mean %.2f", e.mean_interior_force_density_after);
    if (write_histograms(path, {ta, tb, tc}, {before, after_b, after_e}, top)) std::printf("wrote %s\n", path.c_str());
    else std::printf("could not write %s\n", path.c_str());
  }
  return b.success && e.success ? 0 : 1;
}

int fig8() {
  const PlanTriangulation mesh = ellipse_mesh(10, 0.3, 8);
  const int n = static_cast<int>(mesh.V.rows());
  std::printf("Fig. 8: s = (-2x^2 - 4y^2 - xy + 1)/4, Phi = (x^2 + y^2)/2, unstructured ellipse mesh of %d vertices\n", n);
  const Eigen::VectorXd w = Eigen::VectorXd::Zero(n);  // Liu Eq. 10 with Phi = |p|^2 / 2
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, n);
  const std::vector<bool> supported = boundary_vertex_mask(topology, n);
  PowerMesh initial{mesh.V, w, mesh.F, {}, {}, {}};
  update_power_mesh(initial);
  // Loads: -Laplacian(s) = 3 per unit area, over the one-ring (the remeshing load distribution keeps it).
  const Eigen::VectorXd loads = 3.0 / 3 * one_ring_areas(mesh.V, mesh.F);
  Eigen::VectorXd heights(n);
  for (int i = 0; i < n; ++i) {
    const double x = mesh.V(i, 0), y = mesh.V(i, 1);
    heights(i) = (-2 * x * x - 4 * y * y - x * y + 1) / 4;
  }
  const Eigen::Matrix2d sigma = airy_stress_from_hessian(Eigen::Matrix2d::Identity());
  const auto stress_before = face_stress_tensors(initial.V, initial.F, initial.topology.edges, initial.hodge_star);
  const StressDeviation before = face_stress_deviation(initial.V, initial.F, stress_before, sigma);
  StressPotentialRemeshingOptions options;  // Phi_0 estimated from the initial mesh (butterfly), as in the paper
  const StressPotentialRemeshingResult result = stress_potential_remeshing(mesh.V, mesh.F, w, supported, loads, heights, options);
  const auto stress_after = face_stress_tensors(result.positions, result.triangles, result.edges, result.force_densities);
  const StressDeviation after = face_stress_deviation(result.positions, result.triangles, stress_after, sigma);
  // Height error against s (the loads follow s's Laplacian).
  double height_error_before = 0, height_error_after = 0;
  {
    PowerMeshEquilibrium equilibrium;
    const VerticalEquilibriumResult solved = equilibrium.solve(initial, supported, loads, heights);
    for (int i = 0; i < n; ++i) {
      height_error_before = std::max(height_error_before, std::abs(solved.heights(i) - heights(i)));
      const double x = result.positions(i, 0), y = result.positions(i, 1);
      height_error_after = std::max(height_error_after, std::abs(result.heights(i) - (-2 * x * x - 4 * y * y - x * y + 1) / 4));
    }
  }
  std::printf("\n%-36s %-12s %-12s %s\n", "|sigma_f - sigma|_F (sigma = I)", "initial", "remeshed", "paper");
  std::printf("%-36s %-12.4f %-12.4f %s\n", "maximum", before.maximum, after.maximum, "shown in Fig. 8 (image only; lower after)");
  std::printf("%-36s %-12.4f %-12.4f %s\n", "area-weighted mean", before.area_weighted_mean, after.area_weighted_mean,
              "shown in Fig. 8 (image only; lower after)");
  std::printf("%-36s %-12.4f %-12.4f\n", "max |z - s(x, y)|", height_error_before, height_error_after);
  std::printf("remeshing: %d iterations, %s, %.3f s\n", result.iterations, result.success ? "converged" : result.message.c_str(),
              result.seconds);
  return after.area_weighted_mean < before.area_weighted_mean ? 0 : 1;
}

int table() {
  std::printf("Liu et al. 2013 Table 1 workloads (median of repeated runs; paper: 2.83 GHz Core Quad, OOQP)\n\n");
  std::printf("%-34s %9s %11s %12s %12s %9s\n", "workload", "vertices", "iterations", "paper s", "ours s", "speed-up");
  auto row = [](const char* name, long vertices, const std::string& iterations, double paper, double ours) {
    std::printf("%-34s %9ld %11s %12.3f %12.5f %8.0fx\n", name, vertices, iterations.c_str(), paper, ours, paper / ours);
  };
  {
    const SmoothingCase c = fig5_case(12);
    CimcSmoothingOptions options;
    options.mean_curvature = 1;
    CimcSmoothingResult r;
    const double t = median_seconds(9, [&] { r = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options); });
    row("Fig. 5 CIMC smoothing", c.mesh.V.rows(), std::to_string(r.iterations), 0.05, t);
  }
  {
    const RemeshCase c = fig6_case();
    StressPotentialRemeshingOptions analytic;
    analytic.analytic_potential = parse_quadratic_potential("fig6");
    StressPotentialRemeshingResult r;
    double t = median_seconds(5, [&] { r = stress_potential_remeshing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, analytic); });
    row("Fig. 6b remeshing (analytic)", c.mesh.V.rows(), std::to_string(r.iterations), 0.3, t);
    t = median_seconds(5, [&] { r = stress_potential_remeshing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, {}); });
    row("Fig. 6c remeshing (estimated)", c.mesh.V.rows(), std::to_string(r.iterations), 0.1, t);
  }
  {
    const RemeshCase c = fig7_case();
    StressPotentialRemeshingResult r;
    const double t = median_seconds(5, [&] { r = stress_potential_remeshing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, {}); });
    row("Fig. 7 remeshing (two holes)", c.mesh.V.rows(), std::to_string(r.iterations), 0.9, t);
  }
  {
    const Scene base = editing_scene(27, 3);
    const Eigen::VectorXd desired = base.weights + falloff_weight_change(base.vertices, 27 * 28 / 2 + 13, 0.3 / (27.0 * 27), 0.01);
    WeightEditResult r;
    const double t = median_seconds(9, [&] { Scene scene = base; r = edit_weights_keep_topology(scene, desired); });
    // The paper times the QP (OOQP); ours also rebuilds the scene from the solved
    // weights (mesh_from_weights + its JSON fields), timed alone to subtract it.
    const Eigen::VectorXd solved = r.weights;
    const double t_apply = median_seconds(9, [&] { Scene scene = base; edit_weights(scene, solved); });
    row("Sec. 5 QP edit, Liu Eq. 15 solve", base.num_vertices(), r.success ? "-" : "FAILED", 0.2, std::max(t - t_apply, 1e-9));
    row("Sec. 5 QP edit + scene rebuild", base.num_vertices(), r.success ? "-" : "FAILED", 0.2, t);
  }
  {
    const SmoothingCase c = fig5_case(27, 9);
    CimcSmoothingOptions options;
    options.mean_curvature = 1;
    options.max_iterations = 5;
    CimcSmoothingResult r;
    const double t = median_seconds(5, [&] { r = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options); });
    row("Fig. 1 smoothing, 5 iterations", c.mesh.V.rows(), std::to_string(r.iterations), 0.3, t);
  }
  {
    Scene scene = editing_scene(99, 4);
    MeshFromWeightsWorkspace workspace;
    WeightEditOptions options;
    options.workspace = &workspace;
    const Eigen::VectorXd base = scene.weights;
    const Eigen::VectorXd change = falloff_weight_change(scene.vertices, 99 * 50, 0.1 / (99.0 * 99), 0.002);
    int step = 0, failures = 0;
    edit_weights(scene, base, options);  // warm the workspace
    const double t = median_seconds(21, [&] {
      const WeightEditResult r = edit_weights(scene, base + ((step++ % 2) ? 1.0 : -1.0) * change, options);
      failures += !r.success;
    });
    std::printf("%-34s %9d %11s %12s %12.5f %9s%s\n", "edit 10k via mesh_from_weights", scene.num_vertices(), "-",
                "0.016", t, t < 0.016 ? "met" : "NOT met", failures ? " (some edits failed)" : "");
    {
      // The documented edit API routed through a session (WeightEditOptions::session).
      Scene routed = scene;
      WeightEditSession routed_session(routed);
      WeightEditOptions routed_options;
      routed_options.session = &routed_session;
      int routed_failures = 0;
      const double t_routed = median_seconds(21, [&] {
        const WeightEditResult r = edit_weights(routed, base + ((step++ % 2) ? 1.0 : -1.0) * change, routed_options);
        routed_failures += !r.success;
      });
      std::printf("%-34s %9d %11s %12s %12.5f %9s%s\n", "edit 10k, edit_weights + session", routed.num_vertices(), "-",
                  "0.016", t_routed, t_routed < 0.016 ? "met" : "NOT met", routed_failures ? " (some edits failed)" : "");
    }
    WeightEditSession session(scene);
    failures = 0;
    int flips = 0;
    const double t_session = median_seconds(21, [&] {
      const WeightEditResult r = session.set_weights(base + ((step++ % 2) ? 1.0 : -1.0) * change);
      failures += !r.success;
      flips += r.edge_flips;
    });
    std::printf("%-34s %9d %11s %12s %12.5f %9s (%d flips over 21 edits, %d factorisations, last CG %d it, "
                "residual %.1e)%s\n",
                "edit 10k, WeightEditSession (goal)", scene.num_vertices(), "-", "0.016", t_session,
                t_session < 0.016 ? "met" : "NOT met", flips, session.factorisations(), session.last_cg_iterations(),
                session.relative_residual(), failures ? " (some edits failed)" : "");
    // A drag: the centre weight grows step by step (edges flip along the way).
    WeightEditSession drag(scene);
    const Eigen::VectorXd bump = falloff_weight_change(scene.vertices, 99 * 50, 0.5 / (99.0 * 99), 0.002);
    failures = 0;
    flips = 0;
    int k = 0;
    std::vector<double> times;
    for (k = 1; k <= 20; ++k) {
      const auto start = Clock::now();
      const WeightEditResult r = drag.set_weights(base + (k / 20.0) * bump);
      times.push_back(seconds_since(start));
      failures += !r.success;
      flips += r.edge_flips;
    }
    std::sort(times.begin(), times.end());
    std::printf("%-34s %9d %11s %12s %12.5f %9s (median; max %.5f s; %d flips over 20 edits, %d factorisations, "
                "residual %.1e)%s\n",
                "drag at 10k with flips (goal)", scene.num_vertices(), "-", "0.016", times[10],
                times[10] < 0.016 ? "met" : "NOT met", times.back(), flips, drag.factorisations(), drag.relative_residual(),
                failures ? " (some edits failed)" : "");
  }
  return 0;
}


int examples(const std::string& dir) {
  {
    const SmoothingCase c = fig5_case(12);
    write_scene(scene_from(c.mesh, c.w, c.supported, c.loads), dir + "/fig5_spiky.json");
  }
  {
    const RemeshCase c = fig6_case();
    write_scene(scene_from(c.mesh, c.w, c.supported, c.loads), dir + "/fig6_grid.json");
  }
  write_scene(editing_scene(12, 2), dir + "/edit_grid.json");
  write_scene(solved_segment_arc_scene(10), dir + "/segment_arc.json");
  std::printf("wrote %s/fig5_spiky.json, fig6_grid.json, edit_grid.json, segment_arc.json\n", dir.c_str());
  return 0;
}

}  // namespace

// Where the Fig. 6c time goes: the estimated Phi_0's construction (butterfly twice + the
// least-squares grid) against the remeshing iterations.
int profile() {
  const RemeshCase c = fig6_case();
  const Eigen::VectorXd phi = stress_potential_from_weights(c.mesh.V, c.w);
  const double t_build = median_seconds(9, [&] { make_subdivided_potential(c.mesh.V, c.mesh.F, phi, 2); });
  const double t_butterfly = median_seconds(9, [&] {
    Eigen::MatrixX2d V = c.mesh.V;
    Eigen::MatrixX3i F = c.mesh.F;
    Eigen::VectorXd values = phi;
    for (int level = 0; level < 2; ++level) butterfly_subdivide(V, F, values, true);
  });
  StressPotentialRemeshingResult r;
  const double t_total = median_seconds(9, [&] { r = stress_potential_remeshing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, {}); });
  std::printf("Fig. 6c: total %.5f s (%d iterations), Phi_0 construction %.5f s (of which butterfly x2 %.5f s)\n",
              t_total, r.iterations, t_build, t_butterfly);
  // The Sec. 5 QP edit against the same weights applied without the QP (mesh_from_weights + scene fields).
  const Scene base = editing_scene(27, 3);
  const Eigen::VectorXd desired = base.weights + falloff_weight_change(base.vertices, 27 * 28 / 2 + 13, 0.3 / (27.0 * 27), 0.01);
  WeightEditResult edit;
  const double t_qp = median_seconds(9, [&] { Scene scene = base; edit = edit_weights_keep_topology(scene, desired); });
  const Eigen::VectorXd solved = edit.weights;
  const double t_apply = median_seconds(9, [&] { Scene scene = base; edit_weights(scene, solved); });
  std::printf("Sec. 5 QP edit: total %.5f s, applying the solved weights alone %.5f s\n", t_qp, t_apply);
  return 0;
}

// Sec. 4.2's hidden-vertex reset over many random rough cases (n x n cells,
// supported boundary, weights up to `amplitude` cell areas): how often CIMC converges with
// the paper's reset (undamped, and with the default step halving) against the
// default, which halves steps so no vertex hides.
int reset_hidden(int cases, int n, double amplitude, double lift) {
  struct Tally {
    int converged = 0, stopped = 0, resets = 0, cases_with_reset = 0, iterations = 0, cases = 0;
  };
  auto run = [&](bool reset, int max_halvings, double lift, Tally& tally, unsigned seed) {
    const double cell = 0.06;
    const double side = n * std::sqrt(cell);
    SmoothingCase c;
    c.mesh = plan_grid_triangulation(n, -side / 2, -side / 2, side / 2, side / 2, 0.25, seed);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1, 1);
    c.supported = plan_grid_boundary(n);
    c.w.resize(c.mesh.V.rows());
    for (Eigen::Index i = 0; i < c.w.size(); ++i) c.w(i) = c.supported[i] ? 0.0 : amplitude * cell * unit(random);
    if (!flip_to_locally_regular(c.mesh.V, c.w, c.mesh.F).success) return;  // the input itself hides a vertex
    ++tally.cases;
    c.loads = Eigen::VectorXd::Constant(c.w.size(), 0.5 * cell);
    c.heights = Eigen::VectorXd::Zero(c.w.size());
    CimcSmoothingOptions options;
    options.mean_curvature = 1;
    options.reset_hidden_vertices = reset;
    options.reset_lift = lift;
    if (max_halvings >= 0) options.max_halvings = max_halvings;
    const CimcSmoothingResult r = cimc_smoothing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
    int resets = 0;
    for (const SmoothingIteration& it : r.history) resets += it.hidden_reset;
    tally.resets += resets;
    tally.cases_with_reset += resets > 0;
    tally.iterations += r.iterations;
    if (r.success) {
      ++tally.converged;
    } else {
      ++tally.stopped;
      if (tally.stopped <= 3 && reset)
        std::printf("  seed %u (max_halvings %d): %d resets, %d iterations: %s\n", seed, max_halvings, resets,
                    r.iterations, r.message.c_str());
    }
  };
  Tally exact_reset, undamped_reset, halving_reset, halving_default;
  for (int seed = 0; seed < cases; ++seed) {
    run(true, 0, 0.0, exact_reset, static_cast<unsigned>(seed));
    run(true, 0, lift, undamped_reset, static_cast<unsigned>(seed));
    run(true, -1, lift, halving_reset, static_cast<unsigned>(seed));
    run(false, -1, 0.0, halving_default, static_cast<unsigned>(seed));
  }
  auto print = [&](const char* name, const Tally& t) {
    std::printf("%-44s converged %3d / %d, stopped %3d, cases with a reset %3d, resets %4d, mean iterations %.1f\n", name,
                t.converged, t.cases, t.stopped, t.cases_with_reset, t.resets, double(t.iterations) / std::max(1, t.cases));
  };
  print("exact reset (lift 0), undamped", exact_reset);
  print("reset (lift LIFT), undamped", undamped_reset);
  print("reset (lift LIFT) + step halving", halving_reset);
  print("default: halve until no vertex hides", halving_default);
  return 0;
}

// Remeshing robustness over N random grid-like plans (sizes 8-20 cells, jitter up to 0.3
// cells, random or alternating diagonals), each with the analytic Fig. 6 potential and the
// butterfly-estimated Phi_0: how many converge, iteration ranges, mean force-density change.
int remesh_sweep(int cases, int anderson_memory) {
  std::mt19937 random(11);
  int converged[2] = {0, 0}, min_it[2] = {1 << 30, 1 << 30}, max_it[2] = {0, 0};
  long total_it[2] = {0, 0};
  double reduction[2] = {0, 0}, seconds[2] = {0, 0};
  for (int k = 0; k < cases; ++k) {
    const int n = 8 + static_cast<int>(random() % 13);
    const double jitter = 0.3 * std::uniform_real_distribution<double>(0.2, 1)(random);
    const RemeshCase c =
        fig6_grid_case(n, jitter, 100 + k, k % 2 ? GridDiagonals::Random : GridDiagonals::Alternating);
    for (int estimated = 0; estimated < 2; ++estimated) {
      StressPotentialRemeshingOptions options;
      options.anderson_memory = anderson_memory;
      if (!estimated) options.analytic_potential = parse_quadratic_potential("fig6");
      const StressPotentialRemeshingResult r =
          stress_potential_remeshing(c.mesh.V, c.mesh.F, c.w, c.supported, c.loads, c.heights, options);
      if (r.success) ++converged[estimated];
      else std::printf("case %d (%d cells, jitter %.2f, %s Phi_0): %s\n", k, n, jitter, estimated ? "estimated" : "analytic", r.message.c_str());
      min_it[estimated] = std::min(min_it[estimated], r.iterations);
      max_it[estimated] = std::max(max_it[estimated], r.iterations);
      total_it[estimated] += r.iterations;
      reduction[estimated] += r.mean_interior_force_density_after / r.mean_interior_force_density_before - 1;
      seconds[estimated] += r.seconds;
    }
  }
  for (int estimated = 0; estimated < 2; ++estimated)
    std::printf("%-10s converged %d/%d, iterations %d-%d (mean %.1f), mean force density %+.1f%% on average, %.4f s per case\n",
                estimated ? "estimated" : "analytic", converged[estimated], cases, min_it[estimated], max_it[estimated],
                static_cast<double>(total_it[estimated]) / cases, 100 * reduction[estimated] / cases, seconds[estimated] / cases);
  return converged[0] == cases && converged[1] == cases ? 0 : 1;
}

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "table";
  if (mode == "fig5") return fig5();
  if (mode == "fig6") return fig6(argc > 2 ? argv[2] : "");
  if (mode == "fig8") return fig8();
  if (mode == "table") return table();
  if (mode == "profile") return profile();
  if (mode == "remesh-sweep") return remesh_sweep(argc > 2 ? std::atoi(argv[2]) : 40, argc > 3 ? std::atoi(argv[3]) : StressPotentialRemeshingOptions{}.anderson_memory);
  if (mode == "reset-hidden")
    return reset_hidden(argc > 2 ? std::atoi(argv[2]) : 300, argc > 3 ? std::atoi(argv[3]) : 10, argc > 4 ? std::atof(argv[4]) : 0.4,
                        argc > 5 ? std::atof(argv[5]) : CimcSmoothingOptions{}.reset_lift);
  if (mode == "examples" && argc > 2) return examples(argv[2]);
  std::fprintf(stderr, "usage: bench_processing [table | fig5 | fig6 [PNG_DIR] | fig8 | profile | remesh-sweep [N [M]] | reset-hidden ... | examples DIR]\n");
  return 2;
}
