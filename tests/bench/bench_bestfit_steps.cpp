// Benchmark: the cost of one best-fit descent step (Panozzo et al. 2013
// Sec. 5.2; the default L-BFGS active-set descent, core/bestfit/active_set_descent.h)
// against the size of the form diagram: the Bumps target of
// examples/bestfit/bumps.json on its domain at finer and finer spacings.
// A row fits twice, with 0 and with STEPS descent steps (no polish, no stop
// test), so the difference of the fit times over STEPS is the time per step
// alone (diagrams, scale fit and last pass cancel).
//
//   bench_bestfit_steps [STEPS]           the table (default 50 steps)
//   bench_bestfit_steps STEPS SPACING     one row
// Row: spacing, vertices, active-set changes in the STEPS steps, fit seconds with 0 steps, ms per step, peak RSS MB.

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/bestfit/bestfit.h"
#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/support_selection.h"
#include "core/network.h"

int main(int argc, char** argv) {
  using namespace voussoir;
  const int steps = argc >= 2 ? std::atoi(argv[1]) : 50;
  const auto target = make_formula_target(
      "0.6*(1-x^2)*(1-y^2) + 0.12*(exp(-((x-0.45)^2+(y-0.45)^2)/0.03) + exp(-((x+0.45)^2+(y-0.45)^2)/0.03) + "
      "exp(-((x-0.45)^2+(y+0.45)^2)/0.03) + exp(-((x+0.45)^2+(y+0.45)^2)/0.03))",
      "bench");
  PlanDomain domain;
  domain.outer = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  std::printf("| spacing | vertices | active-set changes | fit without steps (s) | ms per step | peak RSS (MB) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::vector<double> spacings = {0.15, 0.1, 0.07, 0.05, 0.035, 0.025};
  if (argc >= 3) spacings = {std::atof(argv[2])};
  for (const double spacing : spacings) {
    const FormDiagram diagram = triangulate_domain(domain, spacing);
    SupportSelection selection;
    selection.whole_boundary = true;
    BestFitInput input;
    input.plan = diagram.vertices;
    input.faces = diagram.faces;
    input.edges = edges_from_faces(diagram.faces);
    input.supports = select_supports(diagram.vertices, diagram.boundary_loops, selection);
    input.target = target.get();
    BestFitOptions options;
    options.method = DescentMethod::ReciprocalLBFGS;
    options.active_set.gauss_newton_polish = 0;
    options.stop.window = 0;
    options.max_iterations = 0;
    const BestFitResult none = best_fit(input, options);
    options.max_iterations = steps;
    const BestFitResult some = best_fit(input, options);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double per_step = some.iterations > 0 ? (some.fit_seconds - none.fit_seconds) / some.iterations : 0;
    std::printf("| %.3f | %lld | %d | %.2f | %.1f | %.0f |\n", spacing, static_cast<long long>(input.plan.rows()),
                some.active_set.changes, none.fit_seconds, 1000 * per_step, usage.ru_maxrss / 1024.0);
    std::fflush(stdout);
  }
  return 0;
}
