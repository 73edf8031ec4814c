// Relaxed openings (core/tna/relax_openings.h): every opening sags by the
// target, the supports stay, and the relaxed plan is in equilibrium with the
// force densities found.

#include <gtest/gtest.h>

#include "core/tna/relax_openings.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/tna_grids.h"

namespace voussoir {
namespace {

TEST(RelaxOpenings, EveryOpeningSagsByTheTarget) {
  Scene scene = test_support::ortho_grid_scene(10, 10, false, test_support::GridSupports::Corners);
  // Not symmetric: a fifth support in the middle of the side y = 0.
  scene.supports.push_back(5);
  const std::vector<bool> supported = scene.supported_mask();
  const Eigen::MatrixX2d plan = scene.vertices.leftCols<2>();
  const ForceDiagramTopology topology = force_diagram_topology(scene.num_vertices(), scene.faces, scene.edges, supported);
  RelaxOpeningsOptions options;
  options.sag = 0.15;
  const RelaxOpeningsResult result = relax_openings(plan, scene.edges, supported, topology, options);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.openings, 5);
  for (double sag : result.sags) EXPECT_NEAR(sag, 0.15, 1e-9 * 0.15);
  // Independently: the side y = 0 from (0,0) to (5,0) has its deepest vertex 0.75 inside.
  double deepest = 0;
  for (int i = 1; i < 5; ++i) deepest = std::max(deepest, result.plan(i, 1));
  EXPECT_NEAR(deepest, 0.15 * 5, 1e-8);
  for (int v = 0; v < scene.num_vertices(); ++v)
    if (supported[v]) EXPECT_EQ(result.plan.row(v), plan.row(v));
  // Equilibrium in plan with the relaxation's force densities, per axis.
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::VectorXd residuals =
        vertical_equilibrium_residuals(scene.edges, result.edge_force_densities,
                                       Eigen::VectorXd::Zero(scene.num_vertices()), result.plan.col(axis), supported);
    EXPECT_LE(residuals.cwiseAbs().maxCoeff(), 1e-9);
  }
}

}  // namespace
}  // namespace voussoir
