// Q remeshed at block size H (core/blocks/block_fields.h): its faces near
// A / H^2 and its mean plan edge near H, as a square grid of edge H has,
// whatever streamline spacing the remesher needs for that (on the dome of
// square_vault about 1.2 H, on the barrel vault about H).

#include "core/blocks/block_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/blocks/quad_surface_mesh.h"
#include "core/power/power_diagram.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

struct QuadFigures {
  double area = 0;       // plan area of Q
  double mean_edge = 0;  // mean plan edge length
  int faces = 0;
};

QuadFigures figures(const PlanPolygonMesh& mesh) {
  QuadFigures out;
  out.faces = static_cast<int>(mesh.faces.size());
  out.area = polygons_area(mesh.points, mesh.faces);
  const QuadMeshConnectivity c = quad_mesh_connectivity(mesh.faces, static_cast<int>(mesh.points.rows()));
  for (int e = 0; e < c.num_edges(); ++e)
    out.mean_edge += (mesh.points.row(c.edges(e, 0)) - mesh.points.row(c.edges(e, 1))).norm() / c.num_edges();
  return out;
}

double scene_plan_area(const Scene& scene) {
  return polygons_area(scene.vertices.leftCols<2>(), scene.faces);
}

class BlockQuadsAtSize : public testing::TestWithParam<const char*> {};

TEST_P(BlockQuadsAtSize, FacesAndEdgesMatchASquareGridOfTheBlockSize) {
  const std::string path = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/" + GetParam() + ".json";
  const Scene scene = read_scene(path);
  const BlockFields fields = block_fields(scene, path);
  const double area = scene_plan_area(scene);
  for (double relative : {0.08, 0.05}) {
    const double h = relative * std::sqrt(area);
    const BlockQuads quads = field_aligned_block_quads(fields, h, path);
    const QuadFigures q = figures(quads.mesh);
    const double goal = area / (h * h);
    std::printf("%s at H = %.4f: %d faces (A / H^2 = %.1f, ratio %.3f), mean edge / H %.3f, spacing / H %.3f, "
                "%d passes\n",
                GetParam(), h, q.faces, goal, q.faces / goal, q.mean_edge / h, quads.spacing / h, quads.passes);
    EXPECT_NEAR(q.area, area, 1e-9 * area);  // Q tiles the plan
    // Within 5 % unless every pass was used; then the closest of them.
    EXPECT_LE(std::abs(q.faces / goal - 1), quads.passes < 4 ? 0.05 : 0.10);
    EXPECT_NEAR(q.mean_edge / h, 1.0, 0.10);
  }
  // Block size 0: the remesher's own size, one or two passes, no calibration.
  const BlockQuads natural = field_aligned_block_quads(fields, 0, path);
  EXPECT_LE(natural.passes, 2);
  EXPECT_NEAR(figures(natural.mesh).area, area, 1e-9 * area);
}

INSTANTIATE_TEST_SUITE_P(Examples, BlockQuadsAtSize, testing::Values("square_vault", "blocks/barrel_vault"),
                         [](const testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           return name.substr(name.find('/') + 1);
                         });

}  // namespace
}  // namespace voussoir
