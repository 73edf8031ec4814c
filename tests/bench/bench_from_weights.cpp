// Benchmark (issue 3 item 8): `from-weights` (mesh_from_weights) on N random
// weighted points in the unit square, beside a bare baseline: CGAL
// Regular_triangulation_2 insertion of the same weighted points plus one
// sparse Cholesky (CHOLMOD) of the same equilibrium Laplacian (Liu Eq. 2 with
// Hodge-star force densities) and its solve.
//
// One row per process, so that the peak resident set size is per row:
//   bench_from_weights N from-weights|baseline [seed]
// prints one line: mode N seconds peak_rss_mb triangles hidden (see
// scripts/bench-from-weights.sh, which runs the rows and prints the table).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <sys/resource.h>

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "core/power/mesh_from_weights.h"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel, CGAL::Regular_triangulation_vertex_base_2<Kernel>>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase, CGAL::Regular_triangulation_face_base_2<Kernel>>;
using RegularTriangulation = CGAL::Regular_triangulation_2<Kernel, DataStructure>;

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// N random interior points plus 4 sqrt(N) supported points on the square's
// sides (weight 0); interior weights uniform in [0, 0.5 spacing^2].
voussoir::Scene make_scene(int n, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const int per_side = std::max(4, static_cast<int>(std::sqrt(static_cast<double>(n))));
  const int total = n + 4 * per_side;
  voussoir::Scene scene;
  scene.vertices.resize(total, 3);
  scene.weights = Eigen::VectorXd::Zero(total);
  int v = 0;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < per_side; ++k) {
      const double t = static_cast<double>(k) / per_side;
      const double x = side == 0 ? t : side == 1 ? 1 : side == 2 ? 1 - t : 0;
      const double y = side == 0 ? 0 : side == 1 ? t : side == 2 ? 1 : 1 - t;
      scene.vertices.row(v) << x, y, 0;
      scene.supports.push_back(v++);
    }
  const double spacing_squared = 1.0 / n;
  for (; v < total; ++v) {
    scene.vertices.row(v) << 1e-6 + (1 - 2e-6) * unit(random), 1e-6 + (1 - 2e-6) * unit(random), 0;
    scene.weights(v) = 0.5 * spacing_squared * unit(random);
  }
  scene.loads = Eigen::VectorXd::Constant(total, 1.0 / total);
  return scene;
}

double cotangent(const Kernel::Point_2& at, const Kernel::Point_2& a, const Kernel::Point_2& b) {
  const double ux = a.x() - at.x(), uy = a.y() - at.y(), vx = b.x() - at.x(), vy = b.y() - at.y();
  return (ux * vx + uy * vy) / std::abs(ux * vy - uy * vx);
}

// Bare baseline: insertion, the Laplacian with Liu Eq. 5 weights, one CHOLMOD factorisation and solve.
void run_baseline(const voussoir::Scene& scene, int& triangles, int& hidden) {
  const int total = scene.num_vertices();
  std::vector<std::pair<RegularTriangulation::Weighted_point, int>> points;
  points.reserve(static_cast<size_t>(total));
  for (int i = 0; i < total; ++i)
    points.emplace_back(RegularTriangulation::Weighted_point(
                            Kernel::Point_2(scene.vertices(i, 0), scene.vertices(i, 1)), scene.weights(i)), i);
  RegularTriangulation triangulation;
  triangulation.insert(points.begin(), points.end());
  triangles = static_cast<int>(triangulation.number_of_faces());
  hidden = total - static_cast<int>(triangulation.number_of_vertices());

  std::vector<int> row(static_cast<size_t>(total), -1);
  const std::vector<bool> supported = scene.supported_mask();
  int n = 0;
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
    if (!supported[static_cast<size_t>(v->info())]) row[static_cast<size_t>(v->info())] = n++;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(triangles) * 9);
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < total; ++i)
    if (row[static_cast<size_t>(i)] >= 0) rhs(row[static_cast<size_t>(i)]) = scene.loads(i);
  for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end(); ++face) {
    for (int c = 0; c < 3; ++c) {
      const auto vi = face->vertex((c + 1) % 3), vj = face->vertex((c + 2) % 3), vk = face->vertex(c);
      const Kernel::Point_2 &pi = vi->point().point(), &pj = vj->point().point(), &pk = vk->point().point();
      const double wi = vi->point().weight(), wj = vj->point().weight(), wk = vk->point().weight();
      const double length_squared = CGAL::squared_distance(pi, pj);
      const double q = 0.5 * (cotangent(pk, pi, pj) +
                              ((wi - wk) * cotangent(pj, pk, pi) + (wj - wk) * cotangent(pi, pj, pk)) / length_squared);
      const int ri = row[static_cast<size_t>(vi->info())], rj = row[static_cast<size_t>(vj->info())];
      if (ri >= 0) entries.emplace_back(ri, ri, q);
      if (rj >= 0) entries.emplace_back(rj, rj, q);
      if (ri >= 0 && rj >= 0) entries.emplace_back(std::max(ri, rj), std::min(ri, rj), -q);
    }
  }
  Eigen::SparseMatrix<double> matrix(n, n);
  matrix.setFromTriplets(entries.begin(), entries.end());
  std::vector<Eigen::Triplet<double>>().swap(entries);
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> cholesky;
  cholesky.compute(matrix);
  if (cholesky.info() != Eigen::Success) {
    std::fprintf(stderr, "baseline: factorisation failed\n");
    std::exit(3);
  }
  const Eigen::VectorXd z = cholesky.solve(rhs);
  if (!z.allFinite()) std::exit(3);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s N from-weights|baseline [seed]\n", argv[0]);
    return 1;
  }
  const int n = std::atoi(argv[1]);
  const std::string mode = argv[2];
  const unsigned seed = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 1u;
  const voussoir::Scene scene = make_scene(n, seed);
  const double rss_before = peak_rss_mb();
  int triangles = 0, hidden = 0;
  double residual = 0;
  const auto start = std::chrono::steady_clock::now();
  if (mode == "baseline") {
    run_baseline(scene, triangles, hidden);
  } else if (mode == "from-weights") {
    const voussoir::MeshFromWeightsResult result = voussoir::mesh_from_weights(scene);
    if (!result.success) {
      std::fprintf(stderr, "from-weights failed: %s\n", result.message.c_str());
      return 3;
    }
    triangles = static_cast<int>(result.triangles.rows());
    hidden = static_cast<int>(result.hidden_vertices.size());
    residual = result.max_relative_residual;
    std::fprintf(stderr, "  triangulation %.3f s, solve %.3f s, total %.3f s\n", result.triangulation_seconds,
                 result.solve_seconds, result.seconds);
  } else {
    std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
    return 1;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s %d %.3f %.1f %.1f %d %d %.2e\n", mode.c_str(), n, seconds, peak_rss_mb(), rss_before, triangles,
              hidden, residual);
  return 0;
}
