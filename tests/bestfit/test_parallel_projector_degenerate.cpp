// The parallel projector with held edges that make P P^T nearly singular
// (parallel_projector.h): an interior vertex whose edges are all held but two
// nearly collinear ones (a kink of angle theta): a small instance of Bumps at
// spacing 0.05 (1854 vertices), where held rows make P P^T nearly singular.
// Projected moves must keep every held force density and Pi must stay
// idempotent (two fixed refinement passes are not enough at these kinks: they
// leave 1e-5 ... 1e-7).

#include "core/bestfit/parallel_projector.h"

#include <gtest/gtest.h>

#include <random>

#include "core/bestfit/force_diagram.h"
#include "core/network.h"

namespace voussoir {
namespace {

struct KinkedGrid {
  Eigen::MatrixX2d plan;
  std::vector<std::vector<int>> faces;
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
  int centre = -1;
};

// n x n squares split along one diagonal; the centre vertex raised by kink x h
// so its horizontal edges meet at an angle of about 2 kink.
KinkedGrid kinked_grid(int n, double kink) {
  KinkedGrid g;
  const double h = 1.0 / n;
  g.plan.resize((n + 1) * (n + 1), 2);
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) g.plan.row(id(i, j)) << i * h, j * h;
  g.centre = id(n / 2, n / 2);
  g.plan(g.centre, 1) += kink * h;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      g.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      g.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  g.edges = edges_from_faces(g.faces);
  g.supported.assign(g.plan.rows(), false);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      if (i == 0 || j == 0 || i == n || j == n) g.supported[id(i, j)] = true;
  return g;
}

TEST(ParallelProjectorDegenerate, HeldEdgesKeepTheirForceAtANearlyStraightVertex) {
  std::mt19937 random(5);
  std::normal_distribution<double> normal;
  for (double kink : {1e-5, 3e-6, 1e-6, 3e-7, 1e-7}) {
    const KinkedGrid g = kinked_grid(8, kink);
    const auto topology = force_diagram_topology(static_cast<int>(g.plan.rows()), g.faces, g.edges, g.supported);
    // Hold every edge at the centre but the two horizontal ones, and a few elsewhere.
    std::vector<bool> held(g.edges.rows(), false);
    for (Eigen::Index e = 0; e < g.edges.rows(); ++e) {
      if (!topology.in_form[e]) continue;
      const int a = g.edges(e, 0), b = g.edges(e, 1);
      if (a == g.centre || b == g.centre) {
        const double dy = std::abs(g.plan(a, 1) - g.plan(b, 1)), dx = std::abs(g.plan(a, 0) - g.plan(b, 0));
        held[e] = dy > 0.5 * dx;  // all but the two nearly horizontal edges
      } else if (e % 11 == 0) {
        held[e] = true;
      }
    }
    const ParallelProjector projector(topology, g.plan, g.edges, held);
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::MatrixX2d field(topology.num_dual_vertices(), 2);
      for (Eigen::Index i = 0; i < field.size(); ++i) field.data()[i] = normal(random);
      const Eigen::MatrixX2d projected = projector.project(field);
      const Eigen::VectorXd change = projector.densities_times(projected);
      double held_change = 0;
      for (Eigen::Index e = 0; e < g.edges.rows(); ++e)
        if (held[e]) held_change = std::max(held_change, std::abs(change(e)));
      EXPECT_LT(held_change, 1e-8 * change.cwiseAbs().maxCoeff()) << "kink " << kink << " trial " << trial;
      EXPECT_LT((projector.project(projected) - projected).norm(), 1e-8 * projected.norm()) << "kink " << kink;
    }
  }
}

}  // namespace
}  // namespace voussoir
