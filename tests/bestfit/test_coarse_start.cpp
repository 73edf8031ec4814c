// The coarse-to-fine start (coarse_start.h): the coarse Gamma* read at the
// fine dual vertices reproduces an affine field exactly away from the
// boundary, its projection is reciprocal to the fine Gamma, and a fit started
// from a coarse fit begins closer to the target than the least-squares start.

#include "core/bestfit/coarse_start.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/bestfit/bestfit.h"
#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/height_target.h"
#include "core/bestfit/scene_bestfit.h"
#include "core/bestfit/support_selection.h"
#include "core/network.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

// A square grid of cells x cells on [-1, 1]^2, its whole boundary supported.
struct Grid {
  FormDiagram diagram;
  Eigen::MatrixX2i edges;
  std::vector<int> supports;
  std::vector<bool> supported;
  ForceDiagramTopology topology;
  DiagramOnPlan on_plan() const { return {diagram.vertices, diagram.faces, edges, topology}; }
};

Grid square_grid(int cells) {
  Grid grid;
  grid.diagram = rectangle_grid(-1, -1, 1, 1, cells, cells);
  grid.edges = edges_from_faces(grid.diagram.faces);
  SupportSelection selection;
  selection.whole_boundary = true;
  grid.supports = select_supports(grid.diagram.vertices, grid.diagram.boundary_loops, selection);
  grid.supported.assign(static_cast<size_t>(grid.diagram.vertices.rows()), false);
  for (int v : grid.supports) grid.supported[static_cast<size_t>(v)] = true;
  grid.topology = force_diagram_topology(static_cast<int>(grid.diagram.vertices.rows()), grid.diagram.faces,
                                         grid.edges, grid.supported);
  return grid;
}

// The vertex values are affine least-squares fits of the dual vertices
// around each coarse vertex, so a field affine in the sites is affine at the
// vertices, and its linear read is exact at every fine site.
TEST(CoarseStart, AffineFieldIsReadExactly) {
  const Grid coarse = square_grid(8), fine = square_grid(16);
  Eigen::Matrix2d map;
  map << 0.7, -0.2, 0.4, 1.3;
  const Eigen::RowVector2d shift(0.25, -0.5);
  const Eigen::MatrixX2d coarse_sites = dual_vertex_sites(coarse.on_plan());
  const Eigen::MatrixX2d coarse_field = (coarse_sites * map.transpose()).rowwise() + shift;
  const Eigen::MatrixX2d read = interpolate_coarse_force_diagram(coarse.on_plan(), coarse_field, fine.on_plan());
  const Eigen::MatrixX2d fine_sites = dual_vertex_sites(fine.on_plan());
  ASSERT_EQ(read.rows(), fine.topology.num_dual_vertices());
  int checked = 0;
  for (Eigen::Index d = 0; d < fine_sites.rows(); ++d) {
    const Eigen::RowVector2d expected = fine_sites.row(d) * map.transpose() + shift;
    EXPECT_NEAR((read.row(d) - expected).norm(), 0, 1e-12) << "site " << d;
    ++checked;
  }
  EXPECT_EQ(checked, fine.topology.num_dual_vertices());
}

// The projection puts every fine pair exactly parallel, whatever the coarse
// field (here the coarse grid's own least-squares-free rotated barycentres).
TEST(CoarseStart, ProjectedForceDiagramIsReciprocalToTheFineGamma) {
  const Grid coarse = square_grid(6), fine = square_grid(13);
  const Eigen::MatrixX2d coarse_dual =
      initial_force_diagram(coarse.topology, coarse.diagram.vertices, coarse.diagram.faces, coarse.edges);
  const Eigen::MatrixX2d dual = force_diagram_from_coarse(coarse.on_plan(), coarse_dual, fine.on_plan());
  ASSERT_EQ(dual.rows(), fine.topology.num_dual_vertices());
  EXPECT_LT(reciprocal_max_angle_deg(fine.topology, fine.diagram.vertices, dual, fine.edges), 1e-8);
  const Eigen::VectorXd w = reciprocal_force_densities(fine.topology, fine.diagram.vertices, dual, fine.edges);
  EXPECT_GT(w.maxCoeff(), 0);
}

const char* kBumpsFormula =
    "0.6*(1-x^2)*(1-y^2) + 0.12*(exp(-((x-0.45)^2+(y-0.45)^2)/0.03) + exp(-((x+0.45)^2+(y-0.45)^2)/0.03) + "
    "exp(-((x-0.45)^2+(y+0.45)^2)/0.03) + exp(-((x+0.45)^2+(y+0.45)^2)/0.03))";

BestFitInput grid_input(const Grid& grid, const HeightTarget& target) {
  BestFitInput input;
  input.plan = grid.diagram.vertices;
  input.faces = grid.diagram.faces;
  input.edges = grid.edges;
  input.supports = grid.supports;
  input.target = &target;
  return input;
}

// The coarse fit's Gamma* read on the fine diagram starts the descent nearer
// the target (f after the scale fit) than the least-squares diagrams do, and
// the fit still ends self-supporting.
TEST(CoarseStart, FitFromCoarseStartsCloserAndStands) {
  const auto target = make_formula_target(kBumpsFormula, "test");
  const Grid coarse = square_grid(12), fine = square_grid(24);
  BestFitOptions options;
  options.max_iterations = 200;
  const BestFitResult plain = best_fit(grid_input(fine, *target), options);
  ASSERT_TRUE(plain.success) << plain.message;
  EXPECT_EQ(plain.coarse_start.vertices, 0);

  BestFitInput input = grid_input(fine, *target);
  input.coarse = std::make_shared<BestFitInput>(grid_input(coarse, *target));
  const BestFitResult started = best_fit(input, options);
  ASSERT_TRUE(started.success) << started.message;
  EXPECT_EQ(started.coarse_start.vertices, coarse.diagram.vertices.rows());
  EXPECT_TRUE(started.coarse_start.used);
  EXPECT_GT(started.coarse_start.iterations, 0);
  EXPECT_EQ(started.reciprocal_iterations, 0);
  EXPECT_LT(started.initial_energy, plain.initial_energy);  // 0.284 against 0.393
  EXPECT_LE(started.max_relative_residual, 1e-8);
  EXPECT_LE(started.reciprocal_max_angle_deg, 1e-4);
}

// The scene job builds the coarse diagram only from coarse_start_from_vertices
// unsupported vertices on: below it the report has no coarse_start key.
TEST(CoarseStart, SceneJobStartsFromCoarseOnlyAboveTheThreshold) {
  const std::string text = std::string(R"json({"vertices": [], "bestfit": {"target": {"formula": ")json") +
                           kBumpsFormula + R"json("}, "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.2},
    "supports": {"boundary": "all"}, "max_iterations": 50, "coarse_start_from_vertices": THRESHOLD}})json";
  auto with_threshold = [&](const char* threshold) {
    std::string scene_text = text;
    scene_text.replace(scene_text.find("THRESHOLD"), 9, threshold);
    return parse_scene(scene_text, "bumps.json");
  };
  Scene below = with_threshold("100000");
  ASSERT_TRUE(solve_scene_bestfit(below, "bumps.json").success);
  EXPECT_FALSE(below.report.contains("coarse_start"));

  Scene above = with_threshold("10");
  const BestFitResult result = solve_scene_bestfit(above, "bumps.json");
  ASSERT_TRUE(result.success) << result.message;
  ASSERT_TRUE(above.report.contains("coarse_start"));
  EXPECT_TRUE(above.report["coarse_start"]["used"].get<bool>());
  EXPECT_GT(above.report["coarse_start"]["vertices"].get<int>(), 0);
  EXPECT_LT(above.report["coarse_start"]["vertices"].get<int>(), above.num_vertices());
}

}  // namespace
}  // namespace voussoir

