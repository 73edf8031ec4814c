// Benchmark: vertical equilibrium on a square grid beside one bare CHOLMOD
// factorisation of the same matrix (docs/performance.md).
//   bench_equilibrium voussoir|bare VERTICES [REPEATS]
// Prints one line: mode vertices seconds peak_rss_mb residual. The seconds
// are the minimum over REPEATS runs; run each mode in its own process so
// peak RSS belongs to that mode (scripts/bench-equilibrium.sh does).

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/resource.h>
#include <vector>

#include "core/vertical_equilibrium.h"

namespace {

struct Grid {
  int side = 0;
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
  Eigen::VectorXd force_densities, loads, heights;
};

// side x side vertices, triangulated squares (3 edges per vertex), boundary
// supported, unit loads, force densities varying smoothly in [0.5, 1.5].
Grid make_grid(int side) {
  Grid grid;
  grid.side = side;
  const int n = side * side;
  std::vector<Eigen::Vector2i> edges;
  edges.reserve(static_cast<size_t>(3 * n));
  grid.supported.assign(n, false);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const int v = y * side + x;
      if (x + 1 < side) edges.emplace_back(v, v + 1);
      if (y + 1 < side) edges.emplace_back(v, v + side);
      if (x + 1 < side && y + 1 < side) edges.emplace_back(v, v + side + 1);
      grid.supported[v] = x == 0 || y == 0 || x + 1 == side || y + 1 == side;
    }
  grid.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  grid.force_densities.resize(grid.edges.rows());
  for (size_t e = 0; e < edges.size(); ++e) {
    grid.edges.row(static_cast<Eigen::Index>(e)) = edges[e].transpose();
    grid.force_densities(static_cast<Eigen::Index>(e)) = 1.0 + 0.5 * std::sin(0.001 * static_cast<double>(e));
  }
  grid.loads = Eigen::VectorXd::Constant(n, 1.0 / n);
  grid.heights = Eigen::VectorXd::Zero(n);
  return grid;
}

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// The same lower-triangular L_UU the solver assembles, built independently.
SparseMatrix assemble(const Grid& grid) {
  const int n = static_cast<int>(grid.supported.size());
  std::vector<int> row(n, -1);
  int count = 0;
  for (int v = 0; v < n; ++v)
    if (!grid.supported[v]) row[v] = count++;
  std::vector<Eigen::Triplet<double, int>> entries;
  entries.reserve(static_cast<size_t>(grid.edges.rows()) * 3);
  for (Eigen::Index e = 0; e < grid.edges.rows(); ++e) {
    const int a = row[grid.edges(e, 0)], b = row[grid.edges(e, 1)];
    const double q = grid.force_densities(e);
    if (a >= 0) entries.emplace_back(a, a, q);
    if (b >= 0) entries.emplace_back(b, b, q);
    if (a >= 0 && b >= 0) entries.emplace_back(std::max(a, b), std::min(a, b), -q);
  }
  SparseMatrix matrix(count, count);
  matrix.setFromTriplets(entries.begin(), entries.end());
  return matrix;
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s voussoir|bare VERTICES [REPEATS]\n", argv[0]);
    return 1;
  }
  const std::string mode = argv[1];
  const int side = static_cast<int>(std::lround(std::sqrt(std::atof(argv[2]))));
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  const Grid grid = make_grid(side);
  double best = 1e300, residual = 0;
  for (int r = 0; r < repeats; ++r) {
    if (mode == "bare") {
      const SparseMatrix matrix = assemble(grid);  // outside the timing: the bare cost is the factorisation
      const auto start = std::chrono::steady_clock::now();
      Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> cholesky;
      cholesky.analyzePattern(matrix);
      cholesky.factorize(matrix);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      if (cholesky.info() != Eigen::Success) return 2;
    } else {
      const auto start = std::chrono::steady_clock::now();
      const voussoir::VerticalEquilibriumResult result = voussoir::solve_vertical_equilibrium(
          grid.edges, grid.supported, grid.force_densities, grid.loads, grid.heights);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      if (!result.success) return 2;
      residual = result.max_relative_residual;
    }
  }
  std::printf("%s %d %.6f %.1f %.2e\n", mode.c_str(), side * side, best, peak_rss_mb(), residual);
  return 0;
}
