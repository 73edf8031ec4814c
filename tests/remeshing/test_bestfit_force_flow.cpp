// Best-fit on force-flow (quad-dominant) form diagrams (Panozzo Sec. 4-5):
// Gamma_+ is made by the form-diagram job at a small size, then the default
// best-fit runs on it. It must pick the moving-plan descent (Gamma has fewer
// than 2.5 edges per unsupported vertex), and its result must stand: every
// edge of Gamma in compression, vertical and horizontal equilibrium (Panozzo
// Panozzo Eq. 1 and 3) recomputed here from the written surface, force densities and
// loads, and a d_H within a bound (per example, below).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/bestfit/bestfit.h"
#include "core/bestfit/bestfit_spec.h"
#include "core/bestfit/scene_bestfit.h"
#include "core/remeshing/scene_form_diagram.h"
#include "core/scene_io.h"
#include "core/vertex_loads.h"

namespace voussoir {
namespace {

struct ForceFlowCase {
  const char* name;
  // d_H bound. Tristar: Panozzo Table 1's 0.02 (the full-size Gamma_+ fits
  // to 0.0147, this one to 0.0066). Saddle (Fig. 6, open edges): the lattice diagram's 0.065 at full
  // size, which the force-flow diagram must beat (Fig. 6's claim; full size
  // 0.031, this one 0.028). Teaser (holes, two supported curves inside the
  // domain): Table 1's 0.01 (full size 0.0058, this one 0.0072).
  // (Bumps at this size: the remesher finds no valid Gamma_+.)
  double hausdorff_bound;
  // 0: the small Gamma_+ above. Otherwise the Gamma_+ scripts/table1.sh fits:
  // this edge length h (where its secant steps end, |E_U| within 7 % of
  // Table 1's) at the default 10,000 samples of M.
  double edge_length = 0;
  double anticlastic_ratio = 0;  // heuristic 2's (core/fields/force_flow_constraints.h)
};

class BestFitOnForceFlow : public testing::TestWithParam<ForceFlowCase> {};

TEST_P(BestFitOnForceFlow, StandsInCompressionCloseToTheTarget) {
  const std::string path = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/" + GetParam().name + ".json";
  Scene scene = read_scene(path);
  SceneFormDiagramOverrides options;
  options.pattern = FormDiagramPattern::ForceFlow;
  options.anticlastic_ratio = GetParam().anticlastic_ratio;
  if (GetParam().edge_length > 0) {
    options.edge_length = GetParam().edge_length;
  } else {
    options.target_vertices = 160;
    options.samples = 3000;
  }
  const SceneFormDiagramResult diagram = solve_scene_form_diagram(scene, path, options);
  ASSERT_GT(diagram.quality.quad_share, 0.5);
  const BestFitResult result = solve_scene_bestfit(scene, path);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.method_used, DescentMethod::MovingPlan);
  EXPECT_LE(result.hausdorff_normalized, GetParam().hausdorff_bound);
  EXPECT_LE(result.reciprocal_max_angle_deg, 0.01);

  // Equilibrium of the written scene, recomputed: loads from the surface's
  // own dual areas, sum_j w_ij (p_i - p_j) = (0, 0, F_i) at unsupported i.
  const int n = scene.num_vertices();
  std::vector<bool> supported(static_cast<size_t>(n), false);
  for (int v : scene.supports) supported[v] = true;
  const double density = bestfit_block(scene, path).value("load_density", 1.0);
  const Eigen::VectorXd loads =
      area_loads(scene.vertices, scene.faces, density, DualArea::Voronoi, AreaMeasure::Surface);
  EXPECT_LE((loads - scene.loads).cwiseAbs().maxCoeff(), 1e-12 * loads.maxCoeff());
  Eigen::MatrixX3d residual = Eigen::MatrixX3d::Zero(n, 3);
  double largest_force = 0;
  int compressed = 0, in_form = 0;
  for (Eigen::Index e = 0; e < scene.num_edges(); ++e) {
    const int a = scene.edges(e, 0), b = scene.edges(e, 1);
    if (supported[a] && supported[b]) continue;
    ++in_form;
    const double w = scene.force_densities(e);
    compressed += w > 0;
    const Eigen::RowVector3d force = w * (scene.vertices.row(a) - scene.vertices.row(b));
    largest_force = std::max(largest_force, force.norm());
    residual.row(a) += force;
    residual.row(b) -= force;
  }
  EXPECT_EQ(compressed, in_form) << "every edge of Gamma carries compression (w > 0)";
  for (int v = 0; v < n; ++v) {
    if (supported[v]) continue;
    residual(v, 2) -= loads(v);
    EXPECT_LE(residual.row(v).norm(), 1e-9 * std::max(largest_force, loads(v))) << "vertex " << v;
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, BestFitOnForceFlow,
                         testing::Values(ForceFlowCase{"tristar", 0.02}, ForceFlowCase{"saddle_open_edges", 0.065},
                                         ForceFlowCase{"teaser", 0.01}),
                         [](const testing::TestParamInfo<ForceFlowCase>& info) { return std::string(info.param.name); });

// Issue 12 item 8: both Stairs on a Table 1 Gamma_+ (the h table1.sh's
// secant steps end on with this setting) with heuristic 2 left off their
// weakly anticlastic ends (anticlastic_ratio 1/3, not the default): d_H at or
// below the paper's (Stairs (t) 0.05, Stairs (b) 0.04; measured 0.0431 and
// 0.0341). At the default the cross turns at the ends, away from the side
// supports, and the fits reach 0.0679 and 0.0606. The figure is sensitive to
// the diagram (Stairs (t) 0.038-0.061 for h within 1e-5 of this one: the
// descent can stop early; docs/form-diagrams.md, The Stairs).
INSTANTIATE_TEST_SUITE_P(Table1WeakAnticlasticFree, BestFitOnForceFlow,
                         testing::Values(ForceFlowCase{"stairs_straight", 0.05, 0.10510843275819674, 1.0 / 3},
                                         ForceFlowCase{"stairs_smooth", 0.04, 0.07649099357978764, 1.0 / 3}),
                         [](const testing::TestParamInfo<ForceFlowCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace voussoir
