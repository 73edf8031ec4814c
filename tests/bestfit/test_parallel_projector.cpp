// The parallel subspace of Gamma* for a fixed Gamma (parallel_projector.h):
// projected moves keep every pair parallel, the projector is idempotent, and
// B / B^T are adjoint.

#include "core/bestfit/parallel_projector.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/least_squares_reciprocal.h"
#include "core/network.h"

namespace voussoir {
namespace {

// The unit disk triangulated at `spacing`, every `support_every`-th boundary
// vertex supported, and its force diagram's topology.
struct DiskDiagram {
  FormDiagram diagram;
  Eigen::MatrixX2i edges;
  ForceDiagramTopology topology;
};

DiskDiagram disk_diagram(double spacing, size_t support_every) {
  PlanDomain domain;
  domain.outer = circle_polygon({0, 0}, 1, 30);
  DiskDiagram disk{triangulate_domain(domain, spacing), {}, {}};
  disk.edges = edges_from_faces(disk.diagram.faces);
  const int n = static_cast<int>(disk.diagram.vertices.rows());
  std::vector<bool> supported(n, false);
  const std::vector<int>& loop = disk.diagram.boundary_loops[0];
  for (size_t k = 0; k < loop.size(); k += support_every) supported[loop[k]] = true;
  disk.topology = force_diagram_topology(n, disk.diagram.faces, disk.edges, supported);
  return disk;
}

TEST(ParallelProjector, ProjectedMovesStayReciprocal) {
  PlanDomain domain;
  domain.outer = circle_polygon({0, 0}, 1, 36);
  domain.holes.push_back(circle_polygon({0.2, 0.1}, 0.3, 12));
  const FormDiagram d = triangulate_domain(domain, 0.18);
  const Eigen::MatrixX2i edges = edges_from_faces(d.faces);
  const int n = static_cast<int>(d.vertices.rows());
  std::vector<bool> supported(n, false);
  for (int v : d.boundary_loops[0]) supported[v] = true;  // the hole is an open edge loop
  const auto topology = force_diagram_topology(n, d.faces, edges, supported);
  Eigen::MatrixX2d plan = d.vertices;
  Eigen::MatrixX2d dual = initial_force_diagram(topology, plan, d.faces, edges);
  LeastSquaresReciprocalOptions options;
  options.tolerance_deg = 1e-7;
  options.max_iterations = 200000;
  ASSERT_TRUE(LeastSquaresReciprocal(topology, edges, supported, options).run(plan, dual).success);

  std::mt19937 random(2);
  std::normal_distribution<double> normal;
  std::vector<bool> held(edges.rows(), false);
  for (Eigen::Index e = 0; e < edges.rows(); e += 7) held[e] = topology.in_form[e];
  const ParallelProjector projector(topology, plan, edges, held);
  Eigen::MatrixX2d move(dual.rows(), 2);
  for (Eigen::Index i = 0; i < move.size(); ++i) move.data()[i] = normal(random);
  const Eigen::MatrixX2d projected = projector.project(move);
  EXPECT_LT((projector.project(projected) - projected).norm(), 1e-8 * projected.norm());
  const double scale = 1e-2 / projected.cwiseAbs().maxCoeff();
  const Eigen::MatrixX2d moved = dual + scale * projected;
  EXPECT_LT(reciprocal_max_angle_deg(topology, plan, moved, edges), 1e-6);
  // Held edges keep their force density.
  const Eigen::VectorXd before = reciprocal_force_densities(topology, plan, dual, edges);
  const Eigen::VectorXd after = reciprocal_force_densities(topology, plan, moved, edges);
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (held[e]) EXPECT_NEAR(after(e), before(e), 1e-9 * before.cwiseAbs().maxCoeff());
  // B dV* is the change of w, and B^T is its adjoint.
  EXPECT_LT((projector.densities_times(scale * projected) - (after - before)).cwiseAbs().maxCoeff(),
            1e-9 * before.cwiseAbs().maxCoeff());
  Eigen::VectorXd g = Eigen::VectorXd::Random(edges.rows());
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (!topology.in_form[e]) g(e) = 0;
  EXPECT_NEAR(g.dot(projector.densities_times(move)),
              (projector.densities_transpose_times(g).array() * move.array()).sum(), 1e-9 * move.norm() * g.norm());
}

// hold(e) (a rank-one downdate) spans the same subspace as a projector
// factorised with e held, on several random active sets, with u projected
// twice or once (second_projection false); holding an edge twice changes
// nothing; keep_downdates(0) gives the factorised projector back.
TEST(ParallelProjector, RankOneHoldsMatchRefactorisedProjector) {
  const DiskDiagram disk = disk_diagram(0.2, 2);
  const FormDiagram& d = disk.diagram;
  const Eigen::MatrixX2i& edges = disk.edges;
  const ForceDiagramTopology& topology = disk.topology;
  std::vector<int> form_edges;
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (topology.in_form[e]) form_edges.push_back(static_cast<int>(e));
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 6; ++trial) {
    const bool second_projection = trial % 2 == 0;
    std::vector<bool> initially(edges.rows(), false), finally(edges.rows(), false);
    std::vector<int> later;
    for (int e : form_edges) {
      const int pick = static_cast<int>(random() % 12);
      if (pick == 0) initially[e] = finally[e] = true;
      if (pick == 1) later.push_back(e), finally[e] = true;
    }
    ParallelProjector updated(topology, d.vertices, edges, initially);
    // A hold may be implied by the rows already there (then it adds nothing).
    int added = 0;
    for (int e : later) added += updated.hold(e, second_projection);
    EXPECT_EQ(updated.num_updates(), added);
    EXPECT_GT(added, 0);
    ASSERT_FALSE(later.empty());
    EXPECT_FALSE(updated.hold(later.front()));  // already held: the subspace keeps it
    const ParallelProjector rebuilt(topology, d.vertices, edges, finally);
    Eigen::MatrixX2d field(topology.num_dual_vertices(), 2);
    for (Eigen::Index i = 0; i < field.size(); ++i) field.data()[i] = normal(random);
    const Eigen::MatrixX2d a = updated.project(field), b = rebuilt.project(field);
    EXPECT_LT((a - b).norm(), 1e-8 * field.norm()) << "trial " << trial;
    EXPECT_LT((updated.project(a) - a).norm(), 1e-8 * a.norm());
    // Every held edge keeps its force density under a projected move.
    const Eigen::VectorXd change = updated.densities_times(a);
    for (Eigen::Index e = 0; e < edges.rows(); ++e)
      if (finally[e]) EXPECT_NEAR(change(e), 0, 1e-8 * change.cwiseAbs().maxCoeff());
    const ParallelProjector initial(topology, d.vertices, edges, initially);
    updated.keep_downdates(0);
    EXPECT_EQ(updated.num_updates(), 0);
    EXPECT_EQ(updated.project(field), initial.project(field));
  }
}

// project_held_row (the passes hold() takes from 2,000 unsupported vertices
// on) gives the projection of a held edge's row that two full projections
// give, with factorised held rows and downdates present, and a field
// projected with the downdate it makes keeps that edge's force density.
TEST(ParallelProjector, HeldRowPassesMatchTheFullProjection) {
  const DiskDiagram disk = disk_diagram(0.15, 1);
  const FormDiagram& d = disk.diagram;
  const Eigen::MatrixX2i& edges = disk.edges;
  const ForceDiagramTopology& topology = disk.topology;
  std::vector<bool> held(edges.rows(), false);
  std::vector<int> later;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (!topology.in_form[e]) continue;
    if (e % 7 == 0) held[e] = true;
    if (e % 7 == 3) later.push_back(static_cast<int>(e));
  }
  ASSERT_GE(later.size(), 20u);
  ParallelProjector projector(topology, d.vertices, edges, held);
  std::mt19937 random(11);
  std::normal_distribution<double> normal;
  for (size_t k = 0; k < 20; k += 2) {
    const int e = later[k];
    const Eigen::Vector2d form = (d.vertices.row(edges(e, 1)) - d.vertices.row(edges(e, 0))).transpose();
    Eigen::MatrixX2d row = Eigen::MatrixX2d::Zero(topology.num_dual_vertices(), 2);
    row.row(topology.dual_edges(e, 1)) += form.normalized().transpose();
    row.row(topology.dual_edges(e, 0)) -= form.normalized().transpose();
    const Eigen::MatrixX2d passes = projector.project_held_row(row);
    const Eigen::MatrixX2d full = projector.project(projector.project(row));
    EXPECT_LT((passes - full).norm(), 1e-8 * row.norm()) << "edge " << e;
    if (!projector.hold(e, false)) continue;
    held[e] = true;
    Eigen::MatrixX2d field(topology.num_dual_vertices(), 2);
    for (Eigen::Index i = 0; i < field.size(); ++i) field.data()[i] = normal(random);
    const Eigen::VectorXd change = projector.densities_times(projector.project(field));
    for (Eigen::Index f = 0; f < edges.rows(); ++f)
      if (held[f]) EXPECT_NEAR(change(f), 0, 1e-8 * change.cwiseAbs().maxCoeff()) << "edge " << f;
  }
  EXPECT_GE(projector.num_updates(), 5);
}

// The held edges' Lagrange multipliers equal the least-squares fit of
// Pi_0 g by the Pi_0 c_e (one projection per held edge and a dense QR), and
// g - Pi g is exactly the multipliers' combination of the rows.
TEST(ParallelProjector, HeldMultipliersAreTheLeastSquaresFit) {
  const FormDiagram d = rectangle_grid(-1, -1, 1, 1, 7, 7);
  const Eigen::MatrixX2i edges = edges_from_faces(d.faces);
  const int n = static_cast<int>(d.vertices.rows());
  std::vector<bool> supported(n, false);
  for (int v : d.boundary_loops[0]) supported[v] = true;
  const auto topology = force_diagram_topology(n, d.faces, edges, supported);
  std::vector<bool> held(edges.rows(), false);
  int num_held = 0;
  for (Eigen::Index e = 0; e < edges.rows(); e += 9)
    if (topology.in_form[e]) held[e] = true, ++num_held;
  ASSERT_GE(num_held, 5);
  const ParallelProjector with_held(topology, d.vertices, edges, held);
  const ParallelProjector parallel_only(topology, d.vertices, edges);
  std::mt19937 random(5);
  std::normal_distribution<double> normal;
  Eigen::VectorXd density_gradient(edges.rows());
  for (Eigen::Index e = 0; e < edges.rows(); ++e) density_gradient(e) = topology.in_form[e] ? normal(random) : 0.0;
  const Eigen::MatrixX2d g = with_held.densities_transpose_times(density_gradient);
  const Eigen::VectorXd multipliers = with_held.held_multipliers(g);
  // The dense least squares over the held edges.
  const Eigen::Index size = 2 * topology.num_dual_vertices();
  Eigen::MatrixXd columns(size, num_held);
  std::vector<int> held_edges;
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (held[e]) {
      Eigen::VectorXd unit = Eigen::VectorXd::Zero(edges.rows());
      unit(e) = 1;
      const Eigen::MatrixX2d column = parallel_only.project(parallel_only.densities_transpose_times(unit));
      columns.col(static_cast<Eigen::Index>(held_edges.size())) = Eigen::Map<const Eigen::VectorXd>(column.data(), size);
      held_edges.push_back(static_cast<int>(e));
    }
  const Eigen::MatrixX2d projected = parallel_only.project(g);
  const Eigen::VectorXd fit = columns.colPivHouseholderQr().solve(Eigen::Map<const Eigen::VectorXd>(projected.data(), size));
  for (size_t k = 0; k < held_edges.size(); ++k)
    EXPECT_NEAR(multipliers(held_edges[k]), fit(static_cast<Eigen::Index>(k)), 1e-8 * fit.cwiseAbs().maxCoeff())
        << "edge " << held_edges[k];
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (!held[e]) EXPECT_EQ(multipliers(e), 0.0);
}

}  // namespace
}  // namespace voussoir
