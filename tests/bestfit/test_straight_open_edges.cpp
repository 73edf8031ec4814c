// straight_loaded_open_edges (issue 5 item 8): a plan-straight open chain must
// rise strictly above the chord at every unsupported vertex, at any scale.

#include "core/bestfit/straight_open_edges.h"

#include <gtest/gtest.h>

#include <random>

#include "core/bestfit/force_diagram.h"
#include "core/bestfit/form_diagram_grid.h"
#include "core/network.h"

namespace voussoir {
namespace {

struct Strip {
  FormDiagram diagram;
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
  ForceDiagramTopology topology;
};

// Grid on [0, L] x [0, 1], supported except on the top side (y = 1) between the corners.
Strip three_sided(int cells, double length) {
  Strip s;
  s.diagram = rectangle_grid(0, 0, length, 1, cells, cells);
  s.edges = edges_from_faces(s.diagram.faces);
  const Eigen::Index n = s.diagram.vertices.rows();
  s.supported.assign(static_cast<size_t>(n), false);
  for (Eigen::Index v = 0; v < n; ++v) {
    const double x = s.diagram.vertices(v, 0), y = s.diagram.vertices(v, 1);
    s.supported[v] = y < 1e-12 || x < 1e-12 || x > length - 1e-12;
  }
  s.topology = force_diagram_topology(static_cast<int>(n), s.diagram.faces, s.edges, s.supported);
  return s;
}

TEST(StraightOpenEdges, StraightLevelSaggingAndArchedChains) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const double scale = std::pow(10.0, 4 * uniform(random));  // 1e-4 .. 1e4
    const int cells = 3 + trial % 6;
    Strip s = three_sided(cells, 2.0);
    s.diagram.vertices *= scale;
    const Eigen::Index n = s.diagram.vertices.rows();
    const double slope = uniform(random), rise = 0.1 + std::abs(uniform(random));
    Eigen::VectorXd straight(n), sagging(n), arched(n);
    for (Eigen::Index v = 0; v < n; ++v) {
      const double x = s.diagram.vertices(v, 0) / scale, y = s.diagram.vertices(v, 1) / scale;
      const double base = (1 - y) * y * 0.7 + slope * x;  // straight (linear) along y = 1
      straight(v) = scale * base;
      sagging(v) = scale * (base - rise * y * x * (2 - x));
      arched(v) = scale * (base + rise * y * x * (2 - x));
    }
    const auto a = straight_loaded_open_edges(s.topology, s.diagram.vertices, straight, s.edges, s.supported);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(static_cast<int>(a[0].vertices.size()), cells - 1);
    EXPECT_LE(a[0].largest_sag, 1e-9 * scale);
    const auto b = straight_loaded_open_edges(s.topology, s.diagram.vertices, sagging, s.edges, s.supported);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_GT(b[0].largest_sag, 0);
    EXPECT_TRUE(straight_loaded_open_edges(s.topology, s.diagram.vertices, arched, s.edges, s.supported).empty());
  }
}

TEST(StraightOpenEdges, CurvedPlanEdgeIsNotFlagged) {
  // Bend the open side in plan (y = 1 - 0.2 x (2 - x)): interior edges can then
  // carry part of the thrust, so even a level edge is not ruled out here.
  Strip s = three_sided(6, 2.0);
  Eigen::MatrixX2d plan = s.diagram.vertices;
  for (Eigen::Index v = 0; v < plan.rows(); ++v) plan(v, 1) *= 1 - 0.2 * plan(v, 0) * (2 - plan(v, 0));
  const Eigen::VectorXd level = Eigen::VectorXd::Zero(plan.rows());
  EXPECT_TRUE(straight_loaded_open_edges(s.topology, plan, level, s.edges, s.supported).empty());
}

}  // namespace
}  // namespace voussoir
