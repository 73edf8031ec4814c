// Force-diagram connectivity (Panozzo et al. 2013 Sec. 3, Fig. 2, Eq. 6):
// counts, one dual edge per form edge, and closure of the dual polygon around
// every unsupported vertex (Panozzo Eq. 3) for any dual positions.

#include "core/bestfit/force_diagram.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/support_selection.h"
#include "core/input_error.h"
#include "core/network.h"

namespace voussoir {
namespace {

struct Case {
  FormDiagram diagram;
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
};

std::vector<Case> random_cases() {
  std::vector<Case> cases;
  std::mt19937 random(7);
  for (int k = 0; k < 12; ++k) {
    Case c;
    if (k % 2 == 0) {
      c.diagram = rectangle_grid(0, 0, 1 + k, 2, 2 + k % 5, 3 + k % 4);
    } else {
      PlanDomain domain;
      domain.outer = circle_polygon({0, 0}, 1, 40);
      if (k % 3 == 0) domain.holes.push_back(circle_polygon({0.2, 0.1}, 0.3, 12));
      c.diagram = triangulate_domain(domain, 0.15 + 0.02 * k);
    }
    c.edges = edges_from_faces(c.diagram.faces);
    const int n = static_cast<int>(c.diagram.vertices.rows());
    c.supported.assign(n, false);
    // Random supports on the boundary (so open chains of every length appear)
    // and a random interior pillar.
    std::bernoulli_distribution coin(0.3 + 0.05 * (k % 5));
    for (const auto& loop : c.diagram.boundary_loops)
      for (int v : loop) c.supported[v] = coin(random);
    c.supported[std::uniform_int_distribution<int>(0, n - 1)(random)] = true;
    cases.push_back(c);
  }
  return cases;
}

TEST(ForceDiagram, CountsAndOneDualEdgePerFormEdge) {
  for (const Case& c : random_cases()) {
    const int n = static_cast<int>(c.diagram.vertices.rows());
    const auto topology = force_diagram_topology(n, c.diagram.faces, c.edges, c.supported);
    EXPECT_EQ(topology.num_faces, static_cast<int>(c.diagram.faces.size()));
    // Euler: V - E + F = 2 - #loops for a planar mesh with holes (one outer loop).
    EXPECT_EQ(n - c.edges.rows() + static_cast<int>(c.diagram.faces.size()),
              2 - static_cast<int>(c.diagram.boundary_loops.size()));
    int open_edges = 0;
    std::set<std::pair<int, int>> seen;
    for (Eigen::Index e = 0; e < c.edges.rows(); ++e) {
      const bool in_form = !(c.supported[c.edges(e, 0)] && c.supported[c.edges(e, 1)]);
      EXPECT_EQ(topology.in_form[e], in_form);
      if (!in_form) {
        EXPECT_EQ(topology.dual_edges(e, 0), -1);
        EXPECT_EQ(topology.dual_edges(e, 1), -1);
        continue;
      }
      const int a = topology.dual_edges(e, 0), b = topology.dual_edges(e, 1);
      ASSERT_GE(a, 0);
      ASSERT_GE(b, 0);
      ASSERT_LT(a, topology.num_dual_vertices());
      ASSERT_LT(b, topology.num_dual_vertices());
      EXPECT_NE(a, b);
      if (a >= topology.num_faces || b >= topology.num_faces) {
        ++open_edges;
        EXPECT_GE(topology.chain_of_edge[e], 0);
      }
    }
    int chained = 0;
    for (const auto& chain : topology.chain_edges) chained += static_cast<int>(chain.size());
    EXPECT_EQ(chained, open_edges);
  }
}

TEST(ForceDiagram, DualPolygonClosesAroundEveryUnsupportedVertex) {
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  for (const Case& c : random_cases()) {
    const int n = static_cast<int>(c.diagram.vertices.rows());
    const auto topology = force_diagram_topology(n, c.diagram.faces, c.edges, c.supported);
    Eigen::MatrixX2d dual(topology.num_dual_vertices(), 2);
    for (Eigen::Index i = 0; i < dual.size(); ++i) dual.data()[i] = normal(random);
    Eigen::MatrixX2d closure = Eigen::MatrixX2d::Zero(n, 2);
    for (Eigen::Index e = 0; e < c.edges.rows(); ++e) {
      if (!topology.in_form[e]) continue;
      const Eigen::RowVector2d dual_edge = dual.row(topology.dual_edges(e, 1)) - dual.row(topology.dual_edges(e, 0));
      closure.row(c.edges(e, 0)) += dual_edge;  // leaves its tail
      closure.row(c.edges(e, 1)) -= dual_edge;  // enters its head
    }
    for (int v = 0; v < n; ++v)
      if (!c.supported[v]) EXPECT_LT(closure.row(v).norm(), 1e-12) << "vertex " << v;
  }
}

TEST(ForceDiagram, InitialDiagramOfRegularGridIsReciprocal) {
  // Alternating diagonals: rotated barycentres are parallel to every edge.
  const FormDiagram grid = rectangle_grid(0, 0, 1, 1, 6, 6);
  const Eigen::MatrixX2i edges = edges_from_faces(grid.faces);
  std::vector<bool> supported(grid.vertices.rows(), false);
  for (int v : grid.boundary_loops[0]) supported[v] = true;
  const auto topology = force_diagram_topology(static_cast<int>(grid.vertices.rows()), grid.faces, edges, supported);
  const Eigen::MatrixX2d dual = initial_force_diagram(topology, grid.vertices, grid.faces, edges);
  EXPECT_LT(reciprocal_max_angle_deg(topology, grid.vertices, dual, edges), 1e-9);
  const Eigen::VectorXd densities = reciprocal_force_densities(topology, grid.vertices, dual, edges);
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (topology.in_form[e]) EXPECT_GT(densities(e), 0);
}

TEST(ForceDiagram, UnsupportedEdgeInNoFaceIsAnInputError) {
  const FormDiagram grid = rectangle_grid(0, 0, 1, 1, 2, 2);
  Eigen::MatrixX2i edges = edges_from_faces(grid.faces);
  edges.conservativeResize(edges.rows() + 1, 2);
  edges.row(edges.rows() - 1) << 0, 8;  // a diagonal across the grid, in no face
  std::vector<bool> supported(grid.vertices.rows(), false);
  EXPECT_THROW(force_diagram_topology(9, grid.faces, edges, supported), InputError);
}

// COMPAS leaves the sides between two supports out of its edges
// (_is_edge false): the topology is the one with them listed, less those edges.
TEST(ForceDiagram, SidesBetweenSupportsMayBeLeftOutOfTheEdges) {
  int cases_with_such_sides = 0;
  for (const Case& c : random_cases()) {
    const int n = static_cast<int>(c.diagram.vertices.rows());
    const auto full = force_diagram_topology(n, c.diagram.faces, c.edges, c.supported);
    std::vector<int> kept;
    for (Eigen::Index e = 0; e < c.edges.rows(); ++e)
      if (!(c.supported[c.edges(e, 0)] && c.supported[c.edges(e, 1)])) kept.push_back(static_cast<int>(e));
    if (kept.size() == static_cast<size_t>(c.edges.rows())) continue;
    ++cases_with_such_sides;
    Eigen::MatrixX2i edges(kept.size(), 2);
    for (size_t k = 0; k < kept.size(); ++k) edges.row(k) = c.edges.row(kept[k]);
    const auto fewer = force_diagram_topology(n, c.diagram.faces, edges, c.supported);
    EXPECT_EQ(fewer.num_faces, full.num_faces);
    EXPECT_EQ(fewer.num_chains, full.num_chains);
    for (size_t k = 0; k < kept.size(); ++k) {
      EXPECT_TRUE(fewer.in_form[k]);
      EXPECT_EQ(fewer.dual_edges.row(k), full.dual_edges.row(kept[k])) << kept[k];
    }
  }
  EXPECT_GE(cases_with_such_sides, 6);
  // A missing side with a free end is still refused.
  const FormDiagram grid = rectangle_grid(0, 0, 1, 1, 2, 2);
  const Eigen::MatrixX2i all = edges_from_faces(grid.faces);
  std::vector<bool> supported(grid.vertices.rows(), true);
  supported[4] = false;  // the centre
  Eigen::MatrixX2i edges(all.rows() - 1, 2);
  for (Eigen::Index e = 0, k = 0, dropped = 0; e < all.rows(); ++e)
    if (!dropped && (all(e, 0) == 4 || all(e, 1) == 4)) dropped = 1;
    else edges.row(k++) = all.row(e);
  EXPECT_THROW(force_diagram_topology(9, grid.faces, edges, supported), InputError);
}

}  // namespace
}  // namespace voussoir
