// Benchmark: the force-flow cross field of a form diagram and the
// field-aligned remeshing on it (core/fields, core/remeshing, Panozzo et al.
// 2013 Sec. 4.2): the plan mesh M of a 5.5 x 4 rectangle with two round
// holes (left and right sides supported, the rest open) asking for N
// samples, then the constraints of the heuristics, then the 4-RoSy field,
// then Gamma_+ at the default resolution (about 500 vertices), each stage
// timed (wall clock; the process's CPU seconds and peak RSS beside them,
// since the machine is shared).
//
//   bench_cross_field                                 the table (one child process per row)
//   bench_cross_field N open-edges|all [S [I]]        one row (S: NRosyOptions::supernodal_above,
//                                                     I: NRosyOptions::iterative_above)
// Row: heuristics, asked N, vertices, triangles, mesh s, edges s, constraints s (of which curvature s),
// solver (CG iterations), field s (of which factorisation or preconditioner s), remeshing s, total s,
// CPU s, peak RSS MB, hard, soft, singularities, rounding passes, Panozzo Eq. 8 + 9 energy, Gamma_+ vertices.

#include <sys/resource.h>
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
#include "core/remeshing/field_aligned_quads.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int row(int asked, const std::string& heuristics, int supernodal_above, int iterative_above) {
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
  field_options.iterative_above = iterative_above;
  const DirectionField field = solve_nrosy_field(meshed.mesh, edges, c.constraints, field_options);
  const double field_s = since(t);
  t = Clock::now();
  std::vector<ConstraintChain> chains = meshed.chains;
  chains.insert(chains.end(), c.detected_features.begin(), c.detected_features.end());
  const FieldAlignedQuads quads = field_aligned_quads(meshed.mesh, chains, field.angles);
  const double remesh_s = since(t);
  const double total_s = since(start);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double cpu_s = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  const std::string solver = field.iterative ? "CG (" + std::to_string(field.cg_iterations) + ")" : "Cholesky";
  std::printf("| %s | %d | %lld | %lld | %.3f | %.3f | %.3f (%.3f) | %s | %.3f (%.3f) | %.3f | %.3f | %.1f | %.0f | %d | %d | %zu | "
              "%d | %.9g | %lld |\n",
              heuristics.c_str(), asked, static_cast<long long>(meshed.mesh.vertices.rows()),
              static_cast<long long>(meshed.mesh.triangles.rows()), mesh_s, edges_s, constraints_s, c.curvature.seconds,
              solver.c_str(), field_s, field.factor_seconds, remesh_s, total_s, cpu_s, usage.ru_maxrss / 1024.0, field.hard,
              field.soft, field.singularities.size(), field.rounding_passes, field.energy,
              static_cast<long long>(quads.vertices.rows()));
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const voussoir::NRosyOptions defaults;
  if (argc >= 3)
    return row(std::atoi(argv[1]), argv[2], argc >= 4 ? std::atoi(argv[3]) : defaults.supernodal_above,
               argc >= 5 ? std::atoi(argv[4]) : defaults.iterative_above);
  std::printf("| heuristics | asked N | vertices | triangles | mesh (s) | edges (s) | constraints (curvature) (s) | solver (CG iterations) | "
              "field (factor) (s) | remeshing (s) | total (s) | CPU (s) | peak RSS (MB) | hard | soft | singularities | "
              "rounding passes | energy | Gamma_+ vertices |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  const std::pair<int, const char*> rows[] = {{10000, "open-edges"}, {10000, "all"}, {100000, "open-edges"},
                                              {100000, "all"}, {1000000, "open-edges"}, {1000000, "all"}};
  for (const auto& [asked, heuristics] : rows) {
    const pid_t child = fork();
    if (child == 0) _exit(row(asked, heuristics, defaults.supernodal_above, defaults.iterative_above));
    int status = 0;
    waitpid(child, &status, 0);
  }
  return 0;
}
