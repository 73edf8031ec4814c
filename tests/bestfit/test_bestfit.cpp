// Best-fit (Panozzo et al. 2013 Sec. 5): recovery of self-supporting targets,
// plainly reported failure of targets that cannot stand.

#include "core/bestfit/bestfit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/support_selection.h"
#include "core/input_error.h"
#include "core/network.h"
#include "core/vertex_loads.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

struct Problem {
  BestFitInput input;
  FormDiagram diagram;
  std::unique_ptr<HeightTarget> target;
};

// A self-supporting target made with the equilibrium solver on a grid:
// uniform force density q, plan Voronoi loads, boundary supported at z = 0.
Problem self_supporting_grid(int cells, double q) {
  Problem problem;
  problem.diagram = rectangle_grid(-1, -1, 1, 1, cells, cells);
  const FormDiagram& d = problem.diagram;
  SupportSelection selection;
  selection.whole_boundary = true;
  problem.input.plan = d.vertices;
  problem.input.faces = d.faces;
  problem.input.edges = edges_from_faces(d.faces);
  problem.input.supports = select_supports(d.vertices, d.boundary_loops, selection);
  const int n = static_cast<int>(d.vertices.rows());
  std::vector<bool> supported(n, false);
  for (int v : problem.input.supports) supported[v] = true;
  Eigen::MatrixX3d flat = Eigen::MatrixX3d::Zero(n, 3);
  flat.leftCols<2>() = d.vertices;
  const Eigen::VectorXd loads = area_loads(flat, d.faces, 1.0, DualArea::Voronoi, AreaMeasure::Plan);
  const auto solved = solve_vertical_equilibrium(problem.input.edges, supported,
                                                 Eigen::VectorXd::Constant(problem.input.edges.rows(), q), loads,
                                                 Eigen::VectorXd::Zero(n));
  EXPECT_TRUE(solved.success);
  Eigen::MatrixX3d target_vertices = flat;
  target_vertices.col(2) = solved.heights;
  Eigen::MatrixX3i triangles(static_cast<Eigen::Index>(d.faces.size()), 3);
  for (size_t f = 0; f < d.faces.size(); ++f) triangles.row(f) << d.faces[f][0], d.faces[f][1], d.faces[f][2];
  problem.target = make_mesh_target(target_vertices, triangles, "equilibrium target");
  problem.input.target = problem.target.get();
  problem.input.target_surface.vertices = target_vertices;
  problem.input.target_surface.triangles = triangles;
  return problem;
}

TEST(BestFit, RecoversSelfSupportingTargetOnFixedPlan) {
  Problem problem = self_supporting_grid(10, 2.0);
  BestFitOptions options;
  options.area_measure = AreaMeasure::Plan;
  options.reciprocal.beta = 0;  // Gamma stays: the target's plan
  const BestFitResult result = best_fit(problem.input, options);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_LE(result.hausdorff_normalized, 1e-4);
  EXPECT_LE(result.max_relative_residual, 1e-8);
  EXPECT_LE(result.reciprocal_max_angle_deg, 0.01);
  EXPECT_LE(result.reciprocal_max_angle_deg, 1e-4);
}

TEST(BestFit, RecoversSelfSupportingTargetWithPaperBeta) {
  Problem problem = self_supporting_grid(10, 2.0);
  BestFitOptions options;
  options.area_measure = AreaMeasure::Plan;
  const BestFitResult result = best_fit(problem.input, options);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_LE(result.hausdorff_normalized, 1e-4);
}

TEST(BestFit, PaperGradientDescentAlsoDescends) {
  Problem problem = self_supporting_grid(8, 2.0);
  BestFitOptions options;
  options.area_measure = AreaMeasure::Plan;
  options.method = DescentMethod::GradientDescent;
  options.max_iterations = 200;
  const BestFitResult result = best_fit(problem.input, options);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_LT(result.final_energy, result.initial_energy);
}

TEST(BestFit, NoSupportIsAnInputError) {
  Problem problem = self_supporting_grid(4, 1.0);
  problem.input.supports.clear();
  EXPECT_THROW(best_fit(problem.input), InputError);
}

// Square grid supported on three sides; the fourth (y = 1) is an open edge
// between two supported corners, straight in plan.
Problem three_sided_square(const std::string& formula) {
  Problem problem = self_supporting_grid(8, 1.0);
  const FormDiagram& d = problem.diagram;
  std::vector<int> supports;
  for (int v : problem.input.supports)
    if (d.vertices(v, 1) < 1 - 1e-9 || std::abs(std::abs(d.vertices(v, 0)) - 1) < 1e-9) supports.push_back(v);
  problem.input.supports = supports;
  problem.target = make_formula_target(formula, "test");
  problem.input.target = problem.target.get();
  problem.input.target_surface = {};
  return problem;
}

TEST(BestFit, LevelStraightOpenEdgeBetweenSupportsFailsByDefault) {
  // The target keeps the open edge level at the corners' height: nothing in
  // compression can span it without rising, so the default is a failure.
  Problem problem = three_sided_square("0.5*(1-x^2)*(1-y^2)");
  const FormDiagram& d = problem.diagram;
  const BestFitResult strict = best_fit(problem.input);
  EXPECT_FALSE(strict.success);
  EXPECT_NE(strict.message.find("target cannot stand"), std::string::npos) << strict.message;
  EXPECT_NE(strict.message.find("straight under load"), std::string::npos) << strict.message;
  EXPECT_EQ(strict.straight_open_edge_vertices, 7);  // the 7 unsupported vertices of the edge
  EXPECT_GT(strict.straight_open_edge_deviation, 0);
  // Accepted only on request, and then labelled approximate, with the figures.
  BestFitOptions options;
  options.allow_approximate = true;
  const BestFitResult approximate = best_fit(problem.input, options);
  ASSERT_TRUE(approximate.success) << approximate.message;
  EXPECT_EQ(approximate.status.rfind("approximate: target cannot stand", 0), 0u) << approximate.status;
  EXPECT_TRUE(approximate.approximate);
  EXPECT_GT(approximate.hausdorff_normalized, 0.02);
  ASSERT_GE(approximate.worst_vertex, 0);
  EXPECT_GE(d.vertices(approximate.worst_vertex, 1), 0.25);  // the half by the open edge
  EXPECT_LE(approximate.max_relative_residual, 1e-8);
  // An explicit Hausdorff limit still fails on its own.
  options.max_hausdorff_normalized = 0.01;
  const BestFitResult limited = best_fit(problem.input, options);
  EXPECT_FALSE(limited.success);
  EXPECT_NE(limited.message.find("cannot stand"), std::string::npos) << limited.message;
}

TEST(BestFit, StraightInclinedOpenEdgeAlsoFails) {
  // Straight in 3D but not level (a linear ramp along the edge): still no
  // finite thrust carries it.
  Problem problem = three_sided_square("0.5*(1-x^2)*(1-y^2) + 0.2*(x+1)*y");
  // The corners at y = 1 are supported at their target heights, so the edge is the chord.
  const BestFitResult strict = best_fit(problem.input);
  EXPECT_FALSE(strict.success);
  EXPECT_NE(strict.message.find("straight under load"), std::string::npos) << strict.message;
}

TEST(BestFit, ArchedOpenEdgeStandsByDefault) {
  // Same supports; the target rises along the open edge like an arch (a
  // parabola, the funicular of a uniform load): it can stand, so the default
  // succeeds with a plain status and a close fit.
  Problem problem = three_sided_square("0.5*(1-x^2)*(1-y^2) + 0.25*(1-x^2)*y");
  const BestFitResult result = best_fit(problem.input);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_FALSE(result.approximate);
  EXPECT_EQ(result.status, "self-supporting fit");
  EXPECT_EQ(result.straight_open_edge_vertices, 0);
  EXPECT_LE(result.max_relative_residual, 1e-8);
  EXPECT_LE(result.reciprocal_max_angle_deg, 0.01);
}

TEST(BestFit, GaussNewtonRecoversSelfSupportingTarget) {
  Problem problem = self_supporting_grid(8, 0.7);
  BestFitOptions options;
  options.area_measure = AreaMeasure::Plan;
  options.method = DescentMethod::GaussNewton;
  const BestFitResult result = best_fit(problem.input, options);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_LE(result.hausdorff_normalized, 1e-4);
}

TEST(BestFit, CeresLineSearchRecoversSelfSupportingTarget) {
  for (const double q : {0.7, 2.0}) {
    Problem problem = self_supporting_grid(8, q);
    BestFitOptions options;
    options.area_measure = AreaMeasure::Plan;
    options.method = DescentMethod::CeresLineSearch;
    int descent_reports = 0;
    options.progress = [&](double fraction, const std::string& stage) {
      EXPECT_GE(fraction, 0.0);
      EXPECT_LE(fraction, 1.0);
      if (stage == "descent") ++descent_reports;
      return true;
    };
    const BestFitResult result = best_fit(problem.input, options);
    ASSERT_TRUE(result.success) << result.message;
    EXPECT_LE(result.hausdorff_normalized, 1e-4) << "q = " << q;
    EXPECT_LE(result.max_relative_residual, 1e-8);
    EXPECT_LE(result.reciprocal_max_angle_deg, 1e-6);
    // Every edge pair parallel: e*_e = w_e e_e with w_e >= 0 (compression).
    const ForceDiagramTopology& topology = result.topology;
    const double longest = result.force_diagram.cwiseAbs().maxCoeff();
    for (Eigen::Index e = 0; e < problem.input.edges.rows(); ++e) {
      EXPECT_GE(result.force_densities(e), 0.0) << "edge " << e;
      if (!topology.in_form[e]) continue;
      const Eigen::RowVector2d form = result.vertices.row(problem.input.edges(e, 1)).leftCols<2>() -
                                      result.vertices.row(problem.input.edges(e, 0)).leftCols<2>();
      const Eigen::RowVector2d force = result.force_diagram.row(topology.dual_edges(e, 1)) -
                                       result.force_diagram.row(topology.dual_edges(e, 0));
      EXPECT_LE(std::abs(form.x() * force.y() - form.y() * force.x()), 1e-9 * form.norm() * longest) << "edge " << e;
      EXPECT_GE(force.dot(form), -1e-12 * form.norm() * longest) << "edge " << e;
    }
    // The Ceres path reports its iterations (one progress call each at least).
    EXPECT_GT(result.iterations, 0);
    EXPECT_GE(result.ceres.evaluations, result.iterations);
    EXPECT_GE(descent_reports, result.iterations);
    EXPECT_LT(result.final_energy, result.initial_energy);
  }
}

TEST(BestFit, CeresLineSearchHonoursCancellation) {
  Problem problem = self_supporting_grid(8, 2.0);
  BestFitOptions options;
  options.area_measure = AreaMeasure::Plan;
  options.method = DescentMethod::CeresLineSearch;
  int descent_reports = 0;
  options.progress = [&](double, const std::string& stage) {
    if (stage != "descent") return true;
    return ++descent_reports < 3;  // stop at the third iteration of the descent
  };
  const BestFitResult result = best_fit(problem.input, options);
  EXPECT_FALSE(result.success);
  EXPECT_TRUE(result.cancelled);
  EXPECT_EQ(result.message.rfind(cancelled_message(), 0), 0u) << result.message;
  EXPECT_EQ(descent_reports, 3);
}

TEST(BestFit, SurfaceLoadsFollowTheResult) {
  // With Voronoi areas on the surface, Panozzo Eq. 1 holds with the loads of the
  // final surface (the load fixed point), not those of the target.
  Problem problem = self_supporting_grid(8, 1.5);
  const BestFitResult result = best_fit(problem.input);
  ASSERT_TRUE(result.success) << result.message;
  const Eigen::VectorXd areas = vertex_dual_areas(result.vertices, problem.input.faces, DualArea::Voronoi, AreaMeasure::Surface);
  EXPECT_LT((result.loads - areas).cwiseAbs().maxCoeff(), 1e-12 * areas.maxCoeff());
  EXPECT_LT(result.max_relative_residual, 1e-8);
  EXPECT_LT(result.hausdorff_normalized, 0.01);
}

}  // namespace
}  // namespace voussoir
