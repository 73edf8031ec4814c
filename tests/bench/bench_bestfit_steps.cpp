// Benchmark: best-fit against the size of the form diagram (Panozzo et al.
// 2013 Sec. 5.2; the default L-BFGS active-set descent,
// core/bestfit/active_set_descent.h): the Bumps target of
// examples/bestfit/bumps.json on its domain at finer and finer spacings.
//
//   bench_bestfit_steps [STEPS]               step cost table (default 50 steps)
//   bench_bestfit_steps STEPS SPACING         one row of it
//   bench_bestfit_steps converge [SPACING...] fits to convergence (default 0.05 0.03 0.015)
// Step cost: a row fits twice, with 0 and with STEPS descent steps (no
// polish, no stop test), so the difference of the fit times over STEPS is
// the time per step alone (diagrams, scale fit and last pass cancel). Row:
// spacing, vertices, active-set changes in the STEPS steps, fit seconds with
// 0 steps, ms per step (wall), CPU ms per step (the process's CPU time, which
// load from other work inflates less; the figures at d_H's coarsest spacing
// are in it), peak RSS MB.
// Convergence: the default fit (its step budget follows the mesh) until its
// stop test ends it. Row: spacing, vertices, step budget, steps, why it
// stopped, d_H / diagonal, fit seconds (T_bestfit), seconds with the
// figures, ms per step, peak RSS MB (of the process so far: rows run from
// coarse to fine).

#include <sys/resource.h>

#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/bestfit/bestfit.h"
#include "tests/support/bumps_problem.h"

namespace {

using namespace voussoir;
using test_support::BumpsProblem;

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

void step_cost_table(int steps, const std::vector<double>& spacings) {
  std::printf("| spacing | vertices | active-set changes | fit without steps (s) | ms per step | CPU ms per step | "
              "peak RSS (MB) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const double spacing : spacings) {
    const BumpsProblem problem(spacing);
    BestFitOptions options;
    options.method = DescentMethod::ReciprocalLBFGS;
    options.active_set.gauss_newton_polish = 0;
    options.stop.window = 0;
    options.max_iterations = 0;
    // d_H at its coarsest: the figures' share of the CPU time (which cannot
    // be split off as fit_seconds is) then stays small; d_H is not printed.
    options.hausdorff_divisions = 10;
    const std::clock_t start = std::clock();
    const BestFitResult none = best_fit(problem.input, options);
    const std::clock_t between = std::clock();
    options.max_iterations = steps;
    const BestFitResult some = best_fit(problem.input, options);
    const std::clock_t end = std::clock();
    const double per_step = some.iterations > 0 ? (some.fit_seconds - none.fit_seconds) / some.iterations : 0;
    const double cpu_per_step =
        some.iterations > 0 ? double((end - between) - (between - start)) / CLOCKS_PER_SEC / some.iterations : 0;
    std::printf("| %.3f | %lld | %d | %.2f | %.1f | %.1f | %.0f |\n", spacing,
                static_cast<long long>(problem.input.plan.rows()), some.active_set.changes, none.fit_seconds,
                1000 * per_step, 1000 * cpu_per_step, peak_rss_mb());
    std::fflush(stdout);
  }
}

void convergence_table(const std::vector<double>& spacings) {
  std::printf("| spacing | vertices | step budget | steps | stop | d_H | fit (s) | with figures (s) | ms per step | "
              "peak RSS (MB) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const double spacing : spacings) {
    const BumpsProblem problem(spacing);
    const int free_vertices = static_cast<int>(problem.input.plan.rows() - problem.input.supports.size());
    const BestFitResult result = best_fit(problem.input);
    const double per_step = result.iterations > 0 ? 1000 * (result.fit_seconds - result.reciprocal_seconds) /
                                                        result.iterations
                                                  : 0;
    std::printf("| %.3f | %lld | %d | %d | %s | %.5f | %.1f | %.1f | %.1f | %.0f |\n", spacing,
                static_cast<long long>(problem.input.plan.rows()), mesh_step_budget(free_vertices), result.iterations,
                result.success ? stop_reason_name(result.stop_reason) : "failed", result.hausdorff_normalized,
                result.fit_seconds, result.seconds, per_step, peak_rss_mb());
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "converge") == 0) {
    std::vector<double> spacings = {0.05, 0.03, 0.015};
    if (argc >= 3) spacings.clear();
    for (int k = 2; k < argc; ++k) spacings.push_back(std::atof(argv[k]));
    convergence_table(spacings);
    return 0;
  }
  const int steps = argc >= 2 ? std::atoi(argv[1]) : 50;
  std::vector<double> spacings = {0.15, 0.1, 0.07, 0.05, 0.035, 0.025};
  if (argc >= 3) spacings = {std::atof(argv[2])};
  step_cost_table(steps, spacings);
  return 0;
}
