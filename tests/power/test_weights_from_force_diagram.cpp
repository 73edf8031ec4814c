// weights_from_force_diagram (core/power/weights_from_force_diagram.h): the
// weights reproduce an exactly reciprocal force diagram on quads, with a
// support curve inside the plan, and a diagram that is no power diagram shows.

#include "core/power/weights_from_force_diagram.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "core/network.h"

namespace voussoir {
namespace {

// A rectangle grid with uneven spacing and separable weights w = a_i + b_j:
// every cell's four corners share one power point, so the power diagram of the
// quads exists exactly and is known in closed form.
struct QuadGrid {
  Eigen::MatrixX2d V;
  std::vector<std::vector<int>> faces;
  Eigen::MatrixX2i edges;
  Eigen::VectorXd weights;
  Eigen::MatrixX2d power_points;  // #F closed-form power vertices
  std::vector<bool> supported;
  int columns = 0, rows = 0;
  int index(int i, int j) const { return j * (columns + 1) + i; }
};

QuadGrid quad_grid(int columns, int rows) {
  QuadGrid grid;
  grid.columns = columns;
  grid.rows = rows;
  std::vector<double> x(columns + 1), y(rows + 1), a(columns + 1), b(rows + 1);
  for (int i = 0; i <= columns; ++i) x[i] = i + 0.3 * std::sin(1.7 * i), a[i] = 0.05 * std::cos(2.3 * i);
  for (int j = 0; j <= rows; ++j) y[j] = 0.8 * j + 0.2 * std::cos(1.1 * j), b[j] = 0.04 * std::sin(0.9 * j);
  const int num_vertices = (columns + 1) * (rows + 1);
  grid.V.resize(num_vertices, 2);
  grid.weights.resize(num_vertices);
  grid.supported.assign(num_vertices, false);
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= columns; ++i) {
      const int v = grid.index(i, j);
      grid.V.row(v) << x[i], y[j];
      grid.weights(v) = a[i] + b[j];
      grid.supported[v] = i == 0 || j == 0 || i == columns || j == rows;
    }
  // The power bisector of two corners on one grid line: 2 c (t1 - t0) = t1^2 - t0^2 - w1 + w0.
  auto bisector = [](double t0, double t1, double w0, double w1) { return (t1 * t1 - t0 * t0 - w1 + w0) / (2 * (t1 - t0)); };
  grid.power_points.resize(columns * rows, 2);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      grid.faces.push_back({grid.index(i, j), grid.index(i + 1, j), grid.index(i + 1, j + 1), grid.index(i, j + 1)});
      grid.power_points.row(static_cast<Eigen::Index>(grid.faces.size() - 1))
          << bisector(x[i], x[i + 1], a[i], a[i + 1]), bisector(y[j], y[j + 1], b[j], b[j + 1]);
    }
  grid.edges = edges_from_faces(grid.faces);
  return grid;
}

// The force diagram: the power diagram rotated by +90 degrees, dual edges on
// every edge with a free end, from its left face to its right face.
void force_diagram_of(const QuadGrid& grid, Eigen::MatrixX2d& force_vertices, Eigen::MatrixX2i& force_edges) {
  force_vertices.resize(grid.power_points.rows(), 2);
  force_vertices.col(0) = -grid.power_points.col(1);
  force_vertices.col(1) = grid.power_points.col(0);
  force_edges = Eigen::MatrixX2i::Constant(grid.edges.rows(), 2, -1);
  for (size_t f = 0; f < grid.faces.size(); ++f)
    for (size_t k = 0; k < 4; ++k) {
      const int a = grid.faces[f][k], b = grid.faces[f][(k + 1) % 4];
      for (Eigen::Index e = 0; e < grid.edges.rows(); ++e) {
        if (grid.supported[grid.edges(e, 0)] && grid.supported[grid.edges(e, 1)]) continue;
        if (grid.edges(e, 0) == a && grid.edges(e, 1) == b) force_edges(e, 0) = static_cast<int>(f);
        if (grid.edges(e, 0) == b && grid.edges(e, 1) == a) force_edges(e, 1) = static_cast<int>(f);
      }
    }
}

double max_weight_error(const QuadGrid& grid, const Eigen::VectorXd& weights) {
  return (weights - grid.weights).cwiseAbs().maxCoeff();
}

TEST(WeightsFromForceDiagram, ReproducesAnExactQuadPowerDiagram) {
  const QuadGrid grid = quad_grid(7, 5);
  Eigen::MatrixX2d force_vertices;
  Eigen::MatrixX2i force_edges;
  force_diagram_of(grid, force_vertices, force_edges);
  WeightsFromForceDiagramOptions options;
  options.fixed_weight = grid.weights(0);
  const WeightsFromForceDiagramResult result =
      weights_from_force_diagram(grid.V, grid.faces, grid.edges, force_vertices, force_edges, options);
  EXPECT_LE(max_weight_error(grid, result.weights), 1e-12);
  EXPECT_LE(result.max_vertex_distance, 1e-12);
  EXPECT_LE(result.max_angle_degrees, 1e-9);
  EXPECT_EQ(result.split_vertices, 0);
  EXPECT_EQ(result.split_faces, 0);
  EXPECT_EQ(result.unconstrained_faces, 0);
  EXPECT_EQ(result.num_components, 1);
  // Each quad's four corners are co-circular in the power sense: the drawn
  // vertex (first three corners) is the closed-form one.
  EXPECT_LE((result.power_vertices - grid.power_points).cwiseAbs().maxCoeff(), 1e-12);
}

// An 8 x 6 grid with a support curve (first..last, 3) and, when jump is not 0,
// the stress potential plus jump (x - x_last) on the cells above the curve:
// linear on every cell and continuous across every unsupported edge, so the
// force diagram (those faces' duals moved by (0, jump)) stays reciprocal.
WeightsFromForceDiagramResult with_support_curve(int first, int last, double jump, QuadGrid& grid) {
  grid = quad_grid(8, 6);
  for (int i = first; i <= last; ++i) grid.supported[grid.index(i, 3)] = true;
  Eigen::MatrixX2d force_vertices;
  Eigen::MatrixX2i force_edges;
  force_diagram_of(grid, force_vertices, force_edges);
  for (int j = 3; j < grid.rows; ++j)
    for (int i = first; i < last; ++i) force_vertices(j * grid.columns + i, 1) += jump;
  WeightsFromForceDiagramOptions options;
  options.fixed_weight = grid.weights(0);
  return weights_from_force_diagram(grid.V, grid.faces, grid.edges, force_vertices, force_edges, options);
}

TEST(WeightsFromForceDiagram, SupportCurveOfATruePowerDiagramSplitsNothing) {
  QuadGrid grid;
  const WeightsFromForceDiagramResult result = with_support_curve(3, 5, 0, grid);
  EXPECT_EQ(result.loose_vertices, 28 + 3);  // the supported boundary and the curve
  // A true power diagram has no jump: the faces on both sides of the curve agree.
  EXPECT_EQ(result.split_vertices, 0);
  EXPECT_EQ(result.split_faces, 0);
  EXPECT_LE(max_weight_error(grid, result.weights), 1e-12);
  EXPECT_LE(result.max_vertex_distance, 1e-12);
  EXPECT_LE(result.max_split_distance, 1e-12);
}

TEST(WeightsFromForceDiagram, JumpAlongACurveFromTheBoundaryStaysOnTheCurve) {
  // A curve from the left side to (5, 3): Phi jumps across it by t (x - x_5),
  // which the curve's supports take: one side's faces there are split.
  QuadGrid grid;
  const WeightsFromForceDiagramResult result = with_support_curve(0, 5, 0.05, grid);
  EXPECT_EQ(result.split_vertices, 4);  // (1..4, 3); at (5, 3) the jump is 0, (0, 3) has no dual edge
  EXPECT_EQ(result.split_faces, 5);     // the cells above (0..4, 3)
  EXPECT_EQ(result.iterations, 1);      // consistent: least squares was exact
  EXPECT_LE(result.max_vertex_distance, 1e-12);
  EXPECT_LE(result.max_angle_degrees, 1e-9);
  EXPECT_GT(result.max_split_distance, 1e-3);
}

TEST(WeightsFromForceDiagram, CurveInsideThePlanWithAMomentGetsALocalSeam) {
  // A curve (2..5, 3) inside the plan with the same jump: reciprocal around
  // every unsupported vertex, but Phi does not close around the curve (it
  // comes back t (x_2 - x_5) off), so no weights reproduce it all. The L1 fit
  // puts that jump on a short seam; the rest stays exact.
  QuadGrid grid;
  const WeightsFromForceDiagramResult result = with_support_curve(2, 5, 0.05, grid);
  EXPECT_GT(result.iterations, 1);
  EXPECT_GT(result.split_faces, 0);
  EXPECT_LE(result.split_faces, 8) << "the seam is short";
  EXPECT_GT(result.max_split_distance, 1e-3);
  EXPECT_LE(result.max_vertex_distance, 1e-9);
  EXPECT_LE(result.max_angle_degrees, 1e-6);
}

TEST(WeightsFromForceDiagram, DiagramThatIsNoPowerDiagramShows) {
  const QuadGrid grid = quad_grid(7, 5);
  Eigen::MatrixX2d force_vertices;
  Eigen::MatrixX2i force_edges;
  force_diagram_of(grid, force_vertices, force_edges);
  force_vertices.row(2 * 7 + 3) += Eigen::RowVector2d(0.01, -0.02);  // one interior face's dual moved
  const WeightsFromForceDiagramResult result =
      weights_from_force_diagram(grid.V, grid.faces, grid.edges, force_vertices, force_edges);
  EXPECT_GT(result.max_vertex_distance, 1e-4);
  EXPECT_GT(result.max_angle_degrees, 0.1);
}

TEST(WeightsFromForceDiagram, RefusesMisalignedForceEdges) {
  const QuadGrid grid = quad_grid(3, 3);
  Eigen::MatrixX2d force_vertices;
  Eigen::MatrixX2i force_edges;
  force_diagram_of(grid, force_vertices, force_edges);
  EXPECT_THROW(weights_from_force_diagram(grid.V, grid.faces, grid.edges, force_vertices, force_edges.topRows(2)),
               InputError);
  force_edges(4, 1) = -1;
  force_edges(4, 0) = 0;
  EXPECT_THROW(weights_from_force_diagram(grid.V, grid.faces, grid.edges, force_vertices, force_edges), InputError);
}

}  // namespace
}  // namespace voussoir
