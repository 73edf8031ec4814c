// Benchmark: the force-flow cross field of a form diagram (core/fields,
// Panozzo et al. 2013 Sec. 4.2): the plan mesh M of a 5.5 x 4 rectangle with
// two round holes (left and right sides supported, the rest open) asking for
// N samples, then the constraints of the heuristics, then the 4-RoSy field,
// each stage timed.
//
//   bench_cross_field                  the table (one child process per row)
//   bench_cross_field N open-edges|all [S] one row (S: NRosyOptions::supernodal_above)
// Row: heuristics, asked N, vertices, triangles, mesh s, edges s, constraints s (of which curvature s),
// field s (of which factorisation s), total s, hard, soft, singularities, rounding passes.

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/fields/force_flow_constraints.h"
#include "core/fields/mesh_edges.h"
#include "core/fields/nrosy_field.h"
#include "core/fields/plan_mesh_of_domain.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int row(int asked, const std::string& heuristics, int supernodal_above) {
  using namespace voussoir;
  PlanDomain domain;
  domain.outer = {{-2.75, -2}, {2.75, -2}, {2.75, 2}, {-2.75, 2}};
  domain.holes.push_back(circle_polygon({-1.2, 0.4}, 0.55, 48));
  domain.holes.push_back(circle_polygon({1.3, -0.5}, 0.4, 40));
  PlanMeshConstraints constraints;
  constraints.supports.boundary_polylines = {{{-2.75, -2}, {-2.75, 2}}, {{2.75, -2}, {2.75, 2}}};
  const auto target = make_formula_target("0.8 - 0.05*x^2 + 0.04*y^2", "bench");
  PlanMeshOptions mesh_options;
  mesh_options.min_samples = asked;

  const auto start = Clock::now();
  const PlanMeshResult meshed = plan_mesh_of_domain(domain, constraints, mesh_options);
  const double mesh_s = since(start);
  auto t = Clock::now();
  const MeshEdges edges = mesh_edges(meshed.mesh.triangles, meshed.mesh.vertices.rows());
  const double edges_s = since(t);
  t = Clock::now();
  ForceFlowOptions flow;
  flow.heuristics = parse_field_heuristics(heuristics, "bench");
  const ForceFlowConstraints c = force_flow_constraints(meshed.mesh, edges, meshed.chains, *target, flow);
  const double constraints_s = since(t);
  t = Clock::now();
  NRosyOptions field_options;
  field_options.supernodal_above = supernodal_above;
  const DirectionField field = solve_nrosy_field(meshed.mesh, edges, c.constraints, field_options);
  const double field_s = since(t);
  const double total_s = since(start);
  std::printf("| %s | %d | %lld | %lld | %.3f | %.3f | %.3f (%.3f) | %.3f (%.3f) | %.3f | %d | %d | %zu | %d |\n",
              heuristics.c_str(), asked, static_cast<long long>(meshed.mesh.vertices.rows()),
              static_cast<long long>(meshed.mesh.triangles.rows()), mesh_s, edges_s, constraints_s, c.curvature.seconds,
              field_s, field.factor_seconds, total_s, field.hard, field.soft, field.singularities.size(), field.rounding_passes);
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3) return row(std::atoi(argv[1]), argv[2], argc >= 4 ? std::atoi(argv[3]) : voussoir::NRosyOptions().supernodal_above);
  std::printf("| heuristics | asked N | vertices | triangles | mesh (s) | edges (s) | constraints (curvature) (s) | field (factor) (s) | total (s) | hard | soft | singularities | rounding passes |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  const std::pair<int, const char*> rows[] = {{10000, "open-edges"}, {10000, "all"}, {100000, "open-edges"},
                                              {100000, "all"}, {1000000, "open-edges"}, {1000000, "all"}};
  for (const auto& [asked, heuristics] : rows) {
    const pid_t child = fork();
    if (child == 0) _exit(row(asked, heuristics, voussoir::NRosyOptions().supernodal_above));
    int status = 0;
    waitpid(child, &status, 0);
  }
  return 0;
}
