// The TNA steps in the viewer, GL-free (app/viewer/pipeline_steps.h): the
// horizontal step leaves every edge parallel to its force-diagram edge within
// the tolerance (measured here from the scene's "force_diagram" field) and is
// the CLI's job with the panel's fields; it reports progress and stops on
// Cancel; the vertical step puts the highest unsupported vertex at zmax with
// the heights in equilibrium, with fixed loads or self-weight; the
// equilibrium step's self-weight; --step-parameter's names and refusals.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "app/viewer/pipeline_steps.h"
#include "core/input_error.h"
#include "core/tna/scene_horizontal.h"
#include "core/vertex_loads.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/tna_grids.h"
#include "tests/support/random_point.h"

using namespace voussoir;
using namespace voussoir::viewer;

namespace {

Scene run_tna_step(PipelineStep step, const PipelineParameters& parameters, const Scene& scene) {
  BackgroundJob::State state;
  return pipeline_step_work(step, parameters, "grid.json")(scene, state);
}

// An 8 x 8 quad grid supported on its boundary, the free vertices moved off
// the grid, so horizontal equilibrium has to move it (alpha < 100).
Scene jittered_grid() {
  Scene scene = test_support::ortho_grid_scene(8, 8, false, test_support::GridSupports::Boundary);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const std::vector<bool> supported = scene.supported_mask();
  for (int v = 0; v < scene.num_vertices(); ++v)
    if (!supported[v]) scene.vertices.row(v).head<2>() += test_support::random_point(jitter, random).transpose();
  return scene;
}

// The largest angle (degrees) between a form-diagram edge and its dual in the
// scene's "force_diagram" field; -1 when an edge of Gamma has no dual there.
double largest_pair_angle_deg(const Scene& scene) {
  if (!scene.force_diagram) return -1;
  const Eigen::MatrixX2d& dual_vertices = scene.force_diagram->vertices;
  const Eigen::MatrixX2i& dual_edges = scene.force_diagram->edges;
  if (dual_edges.rows() != scene.num_edges()) return -1;
  double worst = 0;
  for (int e = 0; e < scene.num_edges(); ++e) {
    const int a = dual_edges(e, 0), b = dual_edges(e, 1);
    if (a < 0) continue;  // a supported edge: not in Gamma
    const Eigen::Vector2d form =
        (scene.vertices.row(scene.edges(e, 1)) - scene.vertices.row(scene.edges(e, 0))).head<2>().transpose();
    const Eigen::Vector2d force = (dual_vertices.row(b) - dual_vertices.row(a)).transpose();
    const double cosine = form.dot(force) / (form.norm() * force.norm());
    worst = std::max(worst, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / M_PI);
  }
  return worst;
}

double highest_unsupported(const Scene& scene) {
  const std::vector<bool> supported = scene.supported_mask();
  double highest = -INFINITY;
  for (int v = 0; v < scene.num_vertices(); ++v)
    if (!supported[v]) highest = std::max(highest, scene.vertices(v, 2));
  return highest;
}

double max_relative_residual(const Scene& scene) {
  const std::vector<bool> supported = scene.supported_mask();
  const Eigen::VectorXd residuals = vertical_equilibrium_residuals(scene.edges, scene.force_densities, scene.loads,
                                                                   scene.vertices.col(2), supported);
  return residuals.cwiseAbs().maxCoeff() / scene.loads.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(ViewerTna, StepNamesRoundTrip) {
  const std::vector<std::string> names = pipeline_step_names();
  EXPECT_EQ(names.size(), 12u);
  for (const std::string& name : names) ASSERT_TRUE(pipeline_step_named(name)) << name;
  EXPECT_EQ(pipeline_step_named("horizontal"), PipelineStep::Horizontal);
  EXPECT_EQ(pipeline_step_named("vertical"), PipelineStep::Vertical);
  EXPECT_EQ(pipeline_step_named("fit-weights"), PipelineStep::FitWeights);
  EXPECT_FALSE(pipeline_step_named("vertical_from_zmax"));
}

TEST(ViewerTna, HorizontalStepLeavesEveryPairParallelWithinTheTolerance) {
  const Scene input = jittered_grid();
  PipelineParameters parameters;
  parameters.horizontal_alpha = 50;
  parameters.horizontal_tolerance_deg = 0.01;
  const Scene out = run_tna_step(PipelineStep::Horizontal, parameters, input);
  const double angle = largest_pair_angle_deg(out);
  ASSERT_GE(angle, 0);
  EXPECT_LE(angle, 0.01);
  EXPECT_EQ(out.report["horizontal"]["alpha"].get<double>(), 50);
  EXPECT_LE(out.report["horizontal"]["max_angle_deg"].get<double>(), 0.01);
  EXPECT_GT(out.report["horizontal"]["largest_plan_move"].get<double>(), 1e-3) << "alpha 50 moves the plan";
  for (int v : input.supports) EXPECT_EQ(out.vertices.row(v), input.vertices.row(v)) << v;

  // The CLI's job with the same options writes the same scene.
  Scene cli = input;
  SceneHorizontalOptions options;
  options.horizontal.alpha = 50;
  solve_scene_horizontal(cli, "grid.json", options);
  EXPECT_EQ(cli.vertices, out.vertices);
  EXPECT_EQ(cli.force_densities, out.force_densities);
  ASSERT_TRUE(cli.force_diagram && out.force_diagram);
  EXPECT_EQ(cli.force_diagram->vertices, out.force_diagram->vertices);
  EXPECT_EQ(cli.force_diagram->edges, out.force_diagram->edges);
}

TEST(ViewerTna, HorizontalStepReportsProgressAndStopsOnCancel) {
  const Scene input = jittered_grid();
  PipelineParameters parameters;
  parameters.horizontal_alpha = 50;
  BackgroundJob::State state;
  state.cancelled = true;  // Cancel pressed: the solver stops at its first report
  const BackgroundJob::Work work = pipeline_step_work(PipelineStep::Horizontal, parameters, "grid.json");
  try {
    work(input, state);
    FAIL() << "a cancelled horizontal step returned a scene";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find(cancelled_message()), std::string::npos) << error.what();
  }
  EXPECT_FALSE(state.stage.empty()) << "the solver reported before it stopped";
}

TEST(ViewerTna, VerticalStepHitsZmaxInEquilibrium) {
  PipelineParameters parameters;
  parameters.horizontal_alpha = 50;
  Scene form = run_tna_step(PipelineStep::Horizontal, parameters, jittered_grid());
  form.loads = Eigen::VectorXd::Constant(form.num_vertices(), 0.5);
  parameters.vertical_zmax = 2.5;
  const Scene out = run_tna_step(PipelineStep::Vertical, parameters, form);
  EXPECT_NEAR(highest_unsupported(out), 2.5, 1e-12);
  EXPECT_LE(max_relative_residual(out), 1e-9);
  EXPECT_EQ(out.loads, form.loads) << "fixed loads stay";
  // The written force densities are the horizontal ones times the scale found.
  const double scale = out.report["vertical"]["scale"].get<double>();
  EXPECT_LE((out.force_densities - scale * form.force_densities).cwiseAbs().maxCoeff(),
            1e-12 * out.force_densities.maxCoeff());

  // --scale: the heights for R q, which zmax's scale reproduces.
  parameters.vertical_to_zmax = false;
  parameters.vertical_scale = scale;
  const Scene scaled = run_tna_step(PipelineStep::Vertical, parameters, form);
  EXPECT_NEAR(highest_unsupported(scaled), 2.5, 1e-9);
}

TEST(ViewerTna, VerticalStepWithSelfWeightHitsZmaxWithLoadsOfTheSurface) {
  PipelineParameters parameters;
  Scene form = run_tna_step(PipelineStep::Horizontal, parameters, jittered_grid());
  parameters.vertical_zmax = 2;
  parameters.vertical_self_weight = 0.5;
  const Scene out = run_tna_step(PipelineStep::Vertical, parameters, form);
  EXPECT_NEAR(highest_unsupported(out), 2, 1e-12);
  EXPECT_LE(max_relative_residual(out), 1e-9);
  EXPECT_LE(out.report["self_weight"]["load_residual"].get<double>(), 1e-9);
  // The loads are rho times the dual areas of the surface they hold up.
  const Eigen::VectorXd areas = vertex_dual_areas(out.vertices, out.faces, DualArea::Voronoi, AreaMeasure::Surface);
  const std::vector<bool> supported = out.supported_mask();
  for (int v = 0; v < out.num_vertices(); ++v)
    if (!supported[v]) EXPECT_NEAR(out.loads(v), 0.5 * areas(v), 1e-8 * areas.maxCoeff()) << v;

  parameters.vertical_self_weight = 0;
  EXPECT_THROW(run_tna_step(PipelineStep::Vertical, parameters, form), InputError);
}

TEST(ViewerTna, EquilibriumStepWithSelfWeight) {
  Scene scene = test_support::ortho_grid_scene(6, 6, false, test_support::GridSupports::Boundary);
  PipelineParameters parameters;
  parameters.equilibrium_self_weight = 0.5;
  const Scene out = run_tna_step(PipelineStep::Equilibrium, parameters, scene);
  EXPECT_LE(out.report["self_weight"]["load_residual"].get<double>(), 1e-9);
  EXPECT_LE(max_relative_residual(out), 1e-10);
  const Eigen::VectorXd areas = vertex_dual_areas(out.vertices, out.faces, DualArea::Voronoi, AreaMeasure::Surface);
  EXPECT_NEAR(out.loads(24), 0.5 * areas(24), 1e-8);
  EXPECT_GT(highest_unsupported(out), 0) << "the self-weight lifted the surface";
}

TEST(ViewerTna, StepParametersFromTheCommandLine) {
  PipelineParameters p;
  set_pipeline_parameter(p, "horizontal.alpha=30");
  set_pipeline_parameter(p, "horizontal.tolerance-deg=1e-4");
  set_pipeline_parameter(p, "horizontal.max-iterations=500");
  set_pipeline_parameter(p, "horizontal.relax-openings=0.2");
  set_pipeline_parameter(p, "vertical.self-weight=2");
  set_pipeline_parameter(p, "equilibrium.self-weight=3");
  EXPECT_EQ(p.horizontal_alpha, 30);
  EXPECT_EQ(p.horizontal_tolerance_deg, 1e-4);
  EXPECT_EQ(p.horizontal_max_iterations, 500);
  EXPECT_TRUE(p.relax_openings);
  EXPECT_EQ(p.relax_openings_sag, 0.2);
  EXPECT_EQ(p.vertical_self_weight, 2.0);
  EXPECT_EQ(p.equilibrium_self_weight, 3.0);
  set_pipeline_parameter(p, "vertical.scale=4");
  EXPECT_FALSE(p.vertical_to_zmax);
  EXPECT_EQ(p.vertical_scale, 4);
  set_pipeline_parameter(p, "vertical.zmax=1.5");
  EXPECT_TRUE(p.vertical_to_zmax);
  EXPECT_EQ(p.vertical_zmax, 1.5);
  for (const char* bad : {"vertical.zmax", "vertical.zmax=", "vertical.zmax=2m", "vertical.zmax=nan",
                          "horizontal.max-iterations=2.5", "horizontal.max-iterations=0", "zmax=2"})
    EXPECT_THROW(set_pipeline_parameter(p, bad), std::invalid_argument) << bad;
  EXPECT_EQ(p.vertical_zmax, 1.5) << "a refused value changes nothing";
}
