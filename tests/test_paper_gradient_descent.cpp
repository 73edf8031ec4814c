// The paper's own best-fit descent (Panozzo et al. 2013 Sec. 5.2,
// Panozzo Eq. 20 and 22; core/bestfit/paper_gradient_descent.h): the steps lower f,
// w stays >= 0, progress is reported once per step, and a cancel stops
// before the first step.

#include "core/bestfit/paper_gradient_descent.h"

#include <gtest/gtest.h>

#include "core/bestfit/active_set_descent.h"
#include "core/bestfit/fit_objective.h"
#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/height_target.h"
#include "core/bestfit/least_squares_reciprocal.h"
#include "core/bestfit/support_selection.h"
#include "core/network.h"
#include "core/vertex_loads.h"

namespace voussoir {
namespace {

// A dome target over a supported 8 x 8 grid, uniform w = 1 to start.
struct DomeProblem {
  FormDiagram diagram = rectangle_grid(-1, -1, 1, 1, 8, 8);
  Eigen::MatrixX2i edges = edges_from_faces(diagram.faces);
  std::vector<bool> supported;
  std::unique_ptr<HeightTarget> target = make_formula_target("0.5*(1-x^2)*(1-y^2)", "dome");
  ForceDiagramTopology topology;
  Eigen::MatrixX2d plan = diagram.vertices, dual;
  Eigen::VectorXd densities, heights;

  DomeProblem() {
    SupportSelection selection;
    selection.whole_boundary = true;
    supported.assign(static_cast<size_t>(plan.rows()), false);
    for (int v : select_supports(plan, diagram.boundary_loops, selection)) supported[v] = true;
    topology = force_diagram_topology(static_cast<int>(plan.rows()), diagram.faces, edges, supported);
    dual = initial_force_diagram(topology, plan, diagram.faces, edges);
    densities = Eigen::VectorXd::Ones(edges.rows());
    floor_force_densities(densities, topology);
  }
  Eigen::VectorXd loads(const Eigen::MatrixX2d& p, const Eigen::VectorXd& z) const {
    Eigen::MatrixX3d surface(p.rows(), 3);
    surface << p, z;
    return area_loads(surface, diagram.faces, 1.0, DualArea::Voronoi, AreaMeasure::Plan);
  }
  // f and heights of densities at the plan p (loads at heights z).
  double energy(FitObjective& objective, const Eigen::MatrixX2d& p, const Eigen::VectorXd& w,
                const Eigen::VectorXd& z) const {
    const Eigen::VectorXd targets = target->heights(p);
    EXPECT_TRUE(objective.set_force_densities(w, loads(p, z), targets));
    return objective.energy(targets);
  }
};

TEST(PaperGradientDescent, LowersTheEnergyAndReturnsAnEquilibrium) {
  DomeProblem s;
  FitObjective objective(static_cast<int>(s.plan.rows()), s.edges, s.supported);
  const double start_energy = s.energy(objective, s.plan, s.densities, s.target->heights(s.plan));
  s.heights = objective.heights();
  const LeastSquaresReciprocal diagrams(s.topology, s.edges, s.supported);
  PaperGradientDescentOptions options;
  options.max_iterations = 30;
  int reports = 0;
  options.progress = [&reports](double fraction, const std::string& stage) {
    EXPECT_EQ(stage, "descent");
    EXPECT_GE(fraction, 0);
    EXPECT_LT(fraction, 1);
    return ++reports > 0;
  };
  const Eigen::VectorXd start_heights = s.heights;
  const PaperGradientDescentResult result = paper_gradient_descent(
      s.topology, diagrams, *s.target,
      [&s](const Eigen::MatrixX2d& p, const Eigen::VectorXd& z) { return s.loads(p, z); }, objective, start_energy,
      s.plan, s.dual, s.densities, s.heights, options);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_GT(result.iterations, 0);
  EXPECT_EQ(reports, result.iterations + (result.stop_reason == StopReason::StepLimit ? 0 : 1));
  EXPECT_GE(s.densities.minCoeff(), 0.0);
  // f of the result, at its plan with the loads of its own surface.
  FitObjective check(static_cast<int>(s.plan.rows()), s.edges, s.supported);
  EXPECT_LT(s.energy(check, s.plan, s.densities, s.heights), 0.5 * start_energy);
  EXPECT_GT((s.heights - start_heights).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(PaperGradientDescent, CancelStopsBeforeTheFirstStep) {
  DomeProblem s;
  FitObjective objective(static_cast<int>(s.plan.rows()), s.edges, s.supported);
  const double start_energy = s.energy(objective, s.plan, s.densities, s.target->heights(s.plan));
  s.heights = objective.heights();
  const Eigen::VectorXd start_densities = s.densities;
  const LeastSquaresReciprocal diagrams(s.topology, s.edges, s.supported);
  PaperGradientDescentOptions options;
  options.progress = [](double, const std::string&) { return false; };
  const PaperGradientDescentResult result = paper_gradient_descent(
      s.topology, diagrams, *s.target,
      [&s](const Eigen::MatrixX2d& p, const Eigen::VectorXd& z) { return s.loads(p, z); }, objective, start_energy,
      s.plan, s.dual, s.densities, s.heights, options);
  EXPECT_FALSE(result.success);
  EXPECT_TRUE(result.cancelled);
  EXPECT_EQ(result.stop_reason, StopReason::Cancelled);
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(s.densities, start_densities);
}

}  // namespace
}  // namespace voussoir
