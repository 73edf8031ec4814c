// Benchmark: the generated form diagram (triangulate_domain, with its default
// smoothing pass, i.e. two Bowyer-Watson triangulations) of a Teaser-like
// domain (5.5 x 4 rectangle, two round holes) at a spacing that asks for N
// vertices (the estimate of core/bestfit/scene_bestfit.cpp), with the walk
// cavity search (default) or the original full scan.
//
//   bench_form_diagram_grid                 the table (one child process per row, so peak RSS is per row)
//   bench_form_diagram_grid N walk|full-scan|check   one row (check: both searches at every insertion;
//                                                    the full-scan column is then the mismatches, must be 0)
// Row: mode, asked N, vertices, faces, total s, Delaunay s, in-circle tests per insertion, insertions handed to
// the full scan, peak RSS MB.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <string>

#include "core/bestfit/form_diagram_grid.h"

namespace {

int row(long long asked, const std::string& mode) {
  const bool full_scan = mode == "full-scan";
  voussoir::PlanDomain domain;
  domain.outer = {{-2.75, -2}, {2.75, -2}, {2.75, 2}, {-2.75, 2}};
  domain.holes.push_back(voussoir::circle_polygon({-1.2, 0.4}, 0.55, 48));
  domain.holes.push_back(voussoir::circle_polygon({1.3, -0.5}, 0.4, 40));
  const double spacing = std::sqrt(5.5 * 4 / (asked * std::sqrt(3.0) / 2));
  voussoir::BowyerWatsonOptions options;
  options.full_scan = full_scan;
  options.check_against_full_scan = mode == "check";
  voussoir::BowyerWatsonResult counters;
  const auto start = std::chrono::steady_clock::now();
  const voussoir::FormDiagram diagram = voussoir::triangulate_domain(domain, spacing, {}, options, &counters);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("| %s | %lld | %lld | %zu | %.2f | %.2f | %.1f | %lld | %.0f |\n", full_scan ? "full scan (old)" : mode == "check" ? "walk, checked at every insertion" : "walk (new)",
              asked, static_cast<long long>(diagram.vertices.rows()), diagram.faces.size(), seconds, counters.seconds,
              static_cast<double>(counters.incircle_tests) / std::max(counters.insertions, 1LL),
              mode == "check" ? counters.cavity_mismatches : counters.full_scan_insertions, usage.ru_maxrss / 1024.0);
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3) return row(std::atoll(argv[1]), argv[2]);
  std::printf("| search | asked N | vertices | faces | total (s) | Delaunay (s) | in-circle tests / insertion | full-scan insertions | peak RSS (MB) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  const std::pair<long long, const char*> rows[] = {{20000, "full-scan"}, {20000, "walk"},   {50000, "walk"},
                                                    {100000, "walk"},     {200000, "walk"},  {500000, "walk"},
                                                    {1000000, "walk"},    {2000000, "walk"},    {20000, "check"},
                                                    {50000, "check"}};
  for (const auto& [asked, mode] : rows) {
    const pid_t child = fork();
    if (child == 0) {
      const std::string n = std::to_string(asked);
      execl("/proc/self/exe", argv[0], n.c_str(), mode, static_cast<char*>(nullptr));
      std::_Exit(127);
    }
    int status = 0;
    waitpid(child, &status, 0);
  }
  return 0;
}
