// The active-set descent's search path (projected_path.h): along it every
// free edge keeps w >= 0, an edge held at a bend keeps w = 0 from there, every
// point is reciprocal to the plan, the change of w is B times the move, and a
// path without bends ends where compressive_step_bound says.

#include "core/bestfit/projected_path.h"

#include <gtest/gtest.h>

#include <random>

#include "core/bestfit/force_diagram.h"
#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/parallel_projector.h"
#include "core/network.h"

namespace voussoir {
namespace {

// A plan in horizontal equilibrium with w = 1 (each free vertex at the mean
// of its neighbours) and its reciprocal diagram, whose force densities are 1.
struct UnitDensityPair {
  Eigen::MatrixX2d plan, dual;
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
  ForceDiagramTopology topology;

  UnitDensityPair() {
    PlanDomain domain;
    domain.outer = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const FormDiagram d = triangulate_domain(domain, 0.25);
    plan = d.vertices;
    edges = edges_from_faces(d.faces);
    const int n = static_cast<int>(plan.rows());
    supported.assign(static_cast<size_t>(n), false);
    for (int v : d.boundary_loops[0]) supported[static_cast<size_t>(v)] = true;
    std::vector<std::vector<int>> neighbours(static_cast<size_t>(n));
    for (Eigen::Index e = 0; e < edges.rows(); ++e) {
      neighbours[static_cast<size_t>(edges(e, 0))].push_back(edges(e, 1));
      neighbours[static_cast<size_t>(edges(e, 1))].push_back(edges(e, 0));
    }
    for (int sweep = 0; sweep < 5000; ++sweep)
      for (int v = 0; v < n; ++v) {
        if (supported[static_cast<size_t>(v)]) continue;
        Eigen::RowVector2d mean = Eigen::RowVector2d::Zero();
        for (int u : neighbours[static_cast<size_t>(v)]) mean += plan.row(u);
        plan.row(v) = mean / static_cast<double>(neighbours[static_cast<size_t>(v)].size());
      }
    topology = force_diagram_topology(n, d.faces, edges, supported);
    // Gamma* by walking e*_e = w_e e_e (w = 1) over a spanning tree of the dual graph.
    const int num_dual = topology.num_dual_vertices();
    dual = Eigen::MatrixX2d::Zero(num_dual, 2);
    std::vector<bool> placed(static_cast<size_t>(num_dual), false);
    placed[0] = true;
    for (bool grew = true; grew;) {
      grew = false;
      for (Eigen::Index e = 0; e < edges.rows(); ++e) {
        if (!topology.in_form[e]) continue;
        const int t = topology.dual_edges(e, 0), h = topology.dual_edges(e, 1);
        const Eigen::RowVector2d along = plan.row(edges(e, 1)) - plan.row(edges(e, 0));
        if (placed[static_cast<size_t>(t)] && !placed[static_cast<size_t>(h)])
          dual.row(h) = dual.row(t) + along, placed[static_cast<size_t>(h)] = grew = true;
        else if (placed[static_cast<size_t>(h)] && !placed[static_cast<size_t>(t)])
          dual.row(t) = dual.row(h) - along, placed[static_cast<size_t>(t)] = grew = true;
      }
    }
  }
};

TEST(ProjectedPath, BendsKeepFreeEdgesCompressiveHeldEdgesAtZeroAndEveryPointReciprocal) {
  const UnitDensityPair pair;
  const std::vector<bool> held(static_cast<size_t>(pair.edges.rows()), false);
  const Eigen::VectorXd densities = reciprocal_force_densities(pair.topology, pair.plan, pair.dual, pair.edges);
  ASSERT_LT(reciprocal_max_angle_deg(pair.topology, pair.plan, pair.dual, pair.edges), 1e-9);
  for (Eigen::Index e = 0; e < densities.size(); ++e)
    if (pair.topology.in_form[e]) {
      ASSERT_NEAR(densities(e), 1.0, 1e-9);
    }

  ParallelProjector projector(pair.topology, pair.plan, pair.edges, held);
  std::mt19937 random(5);
  std::normal_distribution<double> normal;
  Eigen::MatrixX2d field(pair.dual.rows(), 2);
  for (Eigen::Index i = 0; i < field.size(); ++i) field.data()[i] = normal(random);
  const Eigen::MatrixX2d direction = projector.project(field);
  const Eigen::MatrixX2d gradient = -direction;
  const double slope = (gradient.array() * direction.array()).sum();
  // Long enough that a straight step would drive many edges into tension.
  const StepBound first = compressive_step_bound(pair.topology, held, densities, projector.densities_times(direction));
  ASSERT_GE(first.blocking, 0);
  const double length = 4 * first.largest_step;
  const int max_bends = 6;

  const ProjectedPath straight =
      projected_path(projector, pair.topology, held, densities, direction, gradient, slope, length, 0, 32);
  EXPECT_EQ(straight.end, first.largest_step);
  EXPECT_EQ(straight.blocking, first.blocking);
  EXPECT_EQ(projector.num_updates(), 0);

  const ProjectedPath path =
      projected_path(projector, pair.topology, held, densities, direction, gradient, slope, length, max_bends, 32);
  ASSERT_GE(path.bend_edges.size(), 2u) << "the test does not exercise bends";
  EXPECT_LE(static_cast<int>(path.bend_edges.size()), max_bends);
  EXPECT_EQ(projector.num_updates(), static_cast<int>(path.bend_edges.size()));
  EXPECT_GT(path.end, first.largest_step);
  const double scale = densities.cwiseAbs().maxCoeff();
  for (int sample = 1; sample <= 40; ++sample) {
    const double t = path.end * sample / 40;
    SCOPED_TRACE(testing::Message() << "t = " << t);
    const Eigen::MatrixX2d move = path.displacement(t);
    const Eigen::VectorXd w = densities + path.density_change(t);
    // w = B V* is linear: the change of w is B times the move.
    EXPECT_LT((projector.densities_times(move) - path.density_change(t)).cwiseAbs().maxCoeff(), 1e-12 * scale);
    EXPECT_LT(reciprocal_max_angle_deg(pair.topology, pair.plan, pair.dual + move, pair.edges), 1e-6);
    const int bends = path.segments_before(t) - 1;
    std::vector<bool> bent(held.size(), false);
    for (int k = 0; k < bends; ++k) bent[static_cast<size_t>(path.bend_edges[static_cast<size_t>(k)])] = true;
    for (Eigen::Index e = 0; e < w.size(); ++e) {
      if (!pair.topology.in_form[e]) continue;
      if (bent[static_cast<size_t>(e)])
        EXPECT_NEAR(w(e), 0.0, 1e-9 * scale) << "edge " << e << " held at a bend";
      else
        EXPECT_GE(w(e), -1e-12 * scale) << "edge " << e;
    }
    // f's first-order change along the path: the gradient is -direction here.
    EXPECT_NEAR(path.mean_slope(t) * t, (gradient.array() * move.array()).sum(), 1e-9 * std::abs(slope) * t);
  }
  projector.keep_downdates(path.first_downdate);
  EXPECT_EQ(projector.num_updates(), 0);
}

}  // namespace
}  // namespace voussoir
