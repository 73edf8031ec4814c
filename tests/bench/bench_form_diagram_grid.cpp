// Benchmark: the generated form diagram (triangulate_domain, with its default
// smoothing pass, i.e. two constrained Delaunay triangulations) of a
// Teaser-like domain (5.5 x 4 rectangle, two round holes) at a spacing that
// asks for N vertices (the estimate of core/bestfit/scene_bestfit.cpp).
//
//   bench_form_diagram_grid        the table (one child process per row, so peak RSS is per row)
//   bench_form_diagram_grid N      one row
// Row: asked N, vertices, faces, total s, one triangulation of the result's points s, peak RSS MB.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/bestfit/form_diagram_grid.h"
#include "core/power/constrained_delaunay.h"

namespace {

int row(long long asked) {
  voussoir::PlanDomain domain;
  domain.outer = {{-2.75, -2}, {2.75, -2}, {2.75, 2}, {-2.75, 2}};
  domain.holes.push_back(voussoir::circle_polygon({-1.2, 0.4}, 0.55, 48));
  domain.holes.push_back(voussoir::circle_polygon({1.3, -0.5}, 0.4, 40));
  const double spacing = std::sqrt(5.5 * 4 / (asked * std::sqrt(3.0) / 2));
  const auto start = std::chrono::steady_clock::now();
  const voussoir::FormDiagram diagram = voussoir::triangulate_domain(domain, spacing);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const voussoir::ConstrainedDelaunayResult again =
      voussoir::constrained_delaunay(diagram.vertices, diagram.boundary_loops.front(),
                                     {diagram.boundary_loops.begin() + 1, diagram.boundary_loops.end()});
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("| %lld | %lld | %zu | %.2f | %.2f | %.0f |\n", asked, static_cast<long long>(diagram.vertices.rows()),
              diagram.faces.size(), seconds, again.seconds, usage.ru_maxrss / 1024.0);
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2) return row(std::atoll(argv[1]));
  std::printf("| asked N | vertices | faces | total (s) | one triangulation (s) | peak RSS (MB) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (const long long asked : {20000LL, 50000LL, 100000LL, 200000LL, 500000LL, 1000000LL, 2000000LL}) {
    const pid_t child = fork();
    if (child == 0) {
      const std::string n = std::to_string(asked);
      execl("/proc/self/exe", argv[0], n.c_str(), static_cast<char*>(nullptr));
      std::_Exit(127);
    }
    int status = 0;
    waitpid(child, &status, 0);
  }
  return 0;
}
