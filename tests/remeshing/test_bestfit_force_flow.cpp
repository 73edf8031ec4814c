// Best-fit on force-flow (quad-dominant) form diagrams (Panozzo Sec. 4-5):
// Gamma_+ is made by the form-diagram job at a small size, then the default
// best-fit runs on it. It must pick the moving-plan descent (Gamma has fewer
// than 2.5 edges per unsupported vertex), and its result must stand: every
// edge of Gamma in compression, vertical and horizontal equilibrium (Panozzo
// Panozzo Eq. 1 and 3) recomputed here from the written surface, force densities and
// loads, and a d_H within a bound (per example, below).

#include <gtest/gtest.h>

#include <cstdio>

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
  // to 0.0058, this one to 0.0077). The Stairs: Table 1's 0.05 and 0.04,
  // met since heuristic 2 leaves their weakly anticlastic ends free (the
  // anticlastic part ratio; full size 0.0144 and 0.0069, these 0.0047 and
  // 0.0068). Saddle (Fig. 6, open edges): the lattice diagram's 0.065 at full
  // size, which the force-flow diagram must beat (Fig. 6's claim; full size
  // 0.031, this one 0.0051 on 2026-12-22). Teaser (holes, two supported
  // curves inside the domain): Table 1's 0.01 (full size 0.0058, this one
  // 0.0094 on 2026-12-22, close to the bound).
  // (Bumps at this size: the remesher finds no valid Gamma_+.)
  double hausdorff_bound;
  // Anticlastic parts left free at the default part ratio (-1: not
  // checked): the Stairs' bounds hold because their two ends are (at P = 0,
  // full size, 0.0680 and 0.0610).
  int parts_left_free = -1;
};

class BestFitOnForceFlow : public testing::TestWithParam<ForceFlowCase> {};

TEST_P(BestFitOnForceFlow, StandsInCompressionCloseToTheTarget) {
  const std::string path = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/" + GetParam().name + ".json";
  Scene scene = read_scene(path);
  SceneFormDiagramOverrides small;
  small.pattern = FormDiagramPattern::ForceFlow;
  small.target_vertices = 160;
  small.samples = 3000;
  const SceneFormDiagramResult diagram = solve_scene_form_diagram(scene, path, small);
  ASSERT_GT(diagram.quality.quad_share, 0.5);
  const BestFitResult result = solve_scene_bestfit(scene, path);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.method_used, DescentMethod::MovingPlan);
  if (GetParam().parts_left_free >= 0) EXPECT_EQ(diagram.field.report.anticlastic_parts_left_free, GetParam().parts_left_free);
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
                                         ForceFlowCase{"teaser", 0.01}, ForceFlowCase{"stairs_straight", 0.05, 2},
                                         ForceFlowCase{"stairs_smooth", 0.04, 2}),
                         [](const testing::TestParamInfo<ForceFlowCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace voussoir
