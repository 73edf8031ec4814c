// The viewer's pipeline steps from best-fit to editing (app/viewer/pipeline_steps.h,
// issue 15 item 7), GL-free: fit-weights on a best-fit result gives weights
// whose surface (from-weights, Liu et al. 2013 Sec. 3.2-3.4) has the fitted
// heights; a scene with force densities and no force diagram shows the
// reciprocal diagram exactly when its plan is in horizontal equilibrium
// (Panozzo et al. 2013 Lemma 1), and says why not otherwise; the
// form-diagram step takes the panel's field weights.

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>

#include "app/viewer/pipeline_steps.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/scene_on_load.h"
#include "app/viewer/view_builder.h"
#include "core/bestfit/force_diagram.h"
#include "core/scene_io.h"
#include "core/tna/scene_horizontal.h"

using namespace voussoir;
using namespace voussoir::viewer;

namespace {

Scene run(PipelineStep step, const Scene& scene, const std::string& source) {
  BackgroundJob::State state;
  return pipeline_step_work(step, PipelineParameters(), source)(scene, state);
}

}  // namespace

TEST(PipelineSteps, FitWeightsOnABestFitResultReproducesItsHeights) {
  const std::string source = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/teaser.json";
  const Scene fitted = run(PipelineStep::BestFit, read_scene(source), source);
  ASSERT_GT(fitted.num_vertices(), 100);
  EXPECT_FALSE(build_scene_geometry(fitted, source).has_weights());  // nothing to drag yet

  const Scene weighted = run(PipelineStep::FitWeights, fitted, source);
  ASSERT_EQ(weighted.weights.size(), fitted.num_vertices());
  EXPECT_TRUE(weighted.vertices == fitted.vertices);  // fit-weights moves nothing
  const SceneGeometry geometry = build_scene_geometry(weighted, source);
  EXPECT_TRUE(geometry.has_weights());
  bool circles = false;
  const std::vector<ViewContents> views = build_views(geometry, DisplayOptions());
  for (const CircleSet& set : views[kFormView].circles)
    circles = circles || (set.name == "power circles" && set.centers.size() == size_t(fitted.num_vertices()));
  EXPECT_TRUE(circles) << "the power circles to drag";

  // The weights' own surface: plan kept, heights those of the fit.
  const Scene rebuilt = run(PipelineStep::FromWeights, weighted, source);
  ASSERT_EQ(rebuilt.num_vertices(), fitted.num_vertices());
  const double height_range = fitted.vertices.col(2).maxCoeff() - fitted.vertices.col(2).minCoeff();
  const double plan_change = (rebuilt.vertices.leftCols<2>() - fitted.vertices.leftCols<2>()).cwiseAbs().maxCoeff();
  const double height_change = (rebuilt.vertices.col(2) - fitted.vertices.col(2)).cwiseAbs().maxCoeff();
  EXPECT_LT(plan_change, 1e-12);
  // Measured: 0.0101 over a height range of 0.98 (1.03 %); the QP fits the
  // equilibrium in the least-squares sense under non-negative Hodge stars.
  EXPECT_LT(height_change / height_range, 0.02) << "max |dz| " << height_change << " of " << height_range;
  std::cout << "fit-weights on the teaser's best-fit: from-weights heights within " << height_change << " of "
            << height_range << " (" << 100 * height_change / height_range << " %)\n";
}

// The form-diagram step passes the panel's field weights, and keeps the
// file's (here the defaults) while they are not edited. On Bumps, whose
// anticlastic parts are strong and kept at the default part ratio (Tristar's
// are left free, so the threshold no longer shows there).
TEST(PipelineSteps, FormDiagramTakesThePanelsFieldWeights) {
  const std::string source = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/bumps.json";
  const Scene scene = read_scene(source);
  BackgroundJob::State state;
  const Scene plain = pipeline_step_work(PipelineStep::FormDiagram, PipelineParameters(), source)(scene, state);
  EXPECT_EQ(plain.report["form_diagram"]["supported_edge_triangles"], 0);
  EXPECT_EQ(plain.report["form_diagram"]["anticlastic_threshold"], 1e-4);
  PipelineParameters parameters;
  parameters.form_supported_edge_weight = 1;
  parameters.form_anticlastic_threshold = 0.03;
  const Scene weighted = pipeline_step_work(PipelineStep::FormDiagram, parameters, source)(scene, state);
  EXPECT_GT(weighted.report["form_diagram"]["supported_edge_triangles"].get<int>(), 0);
  EXPECT_EQ(weighted.report["form_diagram"]["anticlastic_threshold"], 0.03);
  EXPECT_LT(weighted.report["form_diagram"]["soft_constrained_triangles"].get<int>(),
            plain.report["form_diagram"]["soft_constrained_triangles"].get<int>() +
                weighted.report["form_diagram"]["supported_edge_triangles"].get<int>());
}

TEST(PipelineSteps, ForceDensitiesShowTheirReciprocalDiagramOnlyWhenThereIsOne) {
  const std::string source = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/circular_vault.json";
  Scene vault = read_scene(source);
  prepare_scene_for_display(vault, source);
  // q = 1 on the ring triangulation is not in horizontal equilibrium: no
  // reciprocal diagram, and the force view says why.
  const SceneGeometry unbalanced = build_scene_geometry(vault, source);
  EXPECT_FALSE(unbalanced.has_force_diagram());
  EXPECT_NE(unbalanced.force_diagram_absent.find("horizontal equilibrium"), std::string::npos);
  const ViewContents force = build_views(unbalanced, DisplayOptions())[kForceView];
  EXPECT_TRUE(force.empty());
  EXPECT_NE(force.empty_message.find("horizontal equilibrium"), std::string::npos);

  // The same vault after horizontal equilibrium, its force diagram dropped:
  // the diagram integrated from q is reciprocal (every pair parallel).
  solve_scene_horizontal(vault, source);
  vault.force_diagram.reset();
  const SceneGeometry balanced = build_scene_geometry(vault, source);
  ASSERT_EQ(balanced.force_diagram_source, ForceDiagramSource::Reciprocal) << balanced.force_diagram_absent;
  const ForceDiagramTopology topology =
      force_diagram_topology(vault.num_vertices(), vault.faces, vault.edges, vault.supported_mask());
  EXPECT_LT(reciprocal_max_angle_deg(topology, vault.vertices.leftCols<2>(), balanced.force_vertices, vault.edges), 0.01);
  const Eigen::VectorXd q = reciprocal_force_densities(topology, vault.vertices.leftCols<2>(), balanced.force_vertices,
                                                       vault.edges);
  for (int e = 0; e < vault.num_edges(); ++e)
    if (topology.in_form[e]) EXPECT_NEAR(q[e], vault.force_densities[e], 1e-8 * vault.force_densities.maxCoeff());
  const std::vector<ViewContents> views = build_views(balanced, DisplayOptions());
  const auto& networks = views[kForceView].networks;
  const auto dual = std::find_if(networks.begin(), networks.end(), [](const CurveNetwork& n) { return n.name == "force diagram"; });
  ASSERT_NE(dual, networks.end());
  EXPECT_GT(dual->edges.size(), 500u);
}

TEST(PipelineSteps, LegendsFollowTheColourOptions) {
  const std::string source = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/circular_vault.json";
  Scene vault = read_scene(source);
  prepare_scene_for_display(vault, source);
  const SceneGeometry geometry = build_scene_geometry(vault, source);
  // Every q is 1: one value, no gradient, in every view that shows the network.
  const std::vector<ViewContents> views = build_views(geometry, DisplayOptions());
  EXPECT_TRUE(views[kFormView].legend.single_value);
  EXPECT_EQ(views[kFormView].legend.lo, 1);
  EXPECT_NE(views[kFormView].legend_label.find("(scene units)"), std::string::npos);
  // Horizontal force q x plan length: the values are the plan lengths.
  DisplayOptions options;
  options.colors.quantity = ColorQuantity::HorizontalForce;
  options.colors.scale = ColorScale::Quantile;
  const std::vector<ViewContents> forces = build_views(geometry, options);
  const ColorMapping& legend = forces[kSurfaceView].legend;
  EXPECT_FALSE(legend.single_value);
  const Eigen::VectorXd lengths = edge_color_values(geometry, ColorQuantity::HorizontalForce);
  EXPECT_DOUBLE_EQ(legend.lo, lengths.minCoeff());
  EXPECT_DOUBLE_EQ(legend.hi, lengths.maxCoeff());
  EXPECT_NE(forces[kSurfaceView].legend_label.find("quantile"), std::string::npos);
}
