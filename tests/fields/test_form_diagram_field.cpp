#include "core/fields/form_diagram_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/scene_io.h"
#include "tests/fields/field_test_support.h"

namespace voussoir {
namespace {

TEST(FormDiagramField, BarrelVaultWithOpenSidesFollowsThem) {
  PlanDomain domain;
  domain.outer = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  PlanMeshConstraints constraints;
  constraints.supports.boundary_polylines = {{{-1, -1}, {-1, 1}}, {{1, -1}, {1, 1}}};
  const auto target = make_formula_target("0.5*(1 - x^2)", "test");
  // By default supported edges leave the field free (Panozzo Sec. 4.1).
  EXPECT_EQ(compute_form_diagram_field(domain, *target, constraints).report.supported_edge_triangles, 0);
  FormDiagramFieldOptions options;
  options.heuristics.supported_edge_weight = 1;
  const FormDiagramField r = compute_form_diagram_field(domain, *target, constraints, options);
  std::printf("10k samples: %d vertices, %d triangles, mesh %.3f s, constraints %.3f s, field %.3f s\n",
              r.report.vertices, r.report.triangles, r.report.mesh_seconds, r.report.constraint_seconds,
              r.report.field_seconds);
  EXPECT_GE(r.report.vertices, 10000);
  EXPECT_EQ(r.report.triangles, r.field.angles.size());
  EXPECT_GT(r.report.open_edge_triangles, 0);
  // K = 0 on a cylinder: the soft triangles are the supported edges', along
  // them, which the field at right angles to the open edges meets exactly.
  EXPECT_EQ(r.report.soft, r.report.supported_edge_triangles);
  EXPECT_GT(r.report.supported_edge_triangles, 0);
  EXPECT_EQ(r.report.singularities, 0);
  EXPECT_LT(r.report.energy, 1e-12);
  for (Eigen::Index t = 0; t < r.field.angles.size(); ++t)
    ASSERT_NEAR(testing::angle_difference(0, r.field.angles[t], M_PI / 2), 0, 1e-6);

  const DirectionFieldSamples samples = direction_field_samples(r.mesh, r.field);
  EXPECT_EQ(samples.symmetry, 4);
  ASSERT_EQ(samples.points.rows(), r.mesh.triangles.rows());
  for (Eigen::Index t = 0; t < samples.points.rows(); t += 97) {
    EXPECT_NEAR((samples.points.row(t).transpose() - testing::barycentre(r.mesh, t)).norm(), 0, 1e-15);
    EXPECT_EQ(samples.angles[t], r.field.angles[t]);
  }
}

// A square turned 30 degrees, supported all round, on a flat target: the
// supported edges' soft constraints agree (a cross along one side is along
// the other), so the field is the constant 30 degrees without singularities.
TEST(FormDiagramField, SupportedSquareTurnedByThirtyDegreesGivesTheTurnedConstantField) {
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  PlanDomain domain;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    domain.outer.emplace_back(c * x - s * y, s * x + c * y);
  PlanMeshConstraints constraints;
  constraints.supports.whole_boundary = true;
  const auto target = make_formula_target("0", "test");
  FormDiagramFieldOptions options;
  options.mesh.min_samples = 2000;
  options.heuristics.supported_edge_weight = 1;
  const FormDiagramField r = compute_form_diagram_field(domain, *target, constraints, options);
  EXPECT_EQ(r.report.hard, 0);
  EXPECT_GT(r.report.supported_edge_triangles, 0);
  EXPECT_EQ(r.report.singularities, 0);
  EXPECT_LT(r.report.energy, 1e-12);
  for (Eigen::Index t = 0; t < r.field.angles.size(); ++t)
    ASSERT_NEAR(testing::angle_difference(M_PI / 6, r.field.angles[t], M_PI / 2), 0, 1e-6);
}

TEST(FormDiagramField, SaddleOnAnOpenDiskHasSoftConstraintsAndIndexOne) {
  PlanDomain domain;
  domain.outer = circle_polygon({0, 0}, 1, 96);
  const auto target = make_formula_target("0.3*(x^2 - y^2) + 1", "test");
  FormDiagramFieldOptions options;
  options.mesh.min_samples = 3000;
  const FormDiagramField r = compute_form_diagram_field(domain, *target, {}, options);
  EXPECT_GT(r.report.soft, 0);
  EXPECT_EQ(r.report.soft + r.report.hard, r.report.triangles);  // every free triangle is anticlastic
  EXPECT_EQ(r.report.index_sum_numerator, 4);
  const DirectionFieldSamples samples = direction_field_samples(r.mesh, r.field);
  int total = 0;
  for (const auto& s : samples.singularities) total += s.index_numerator;
  EXPECT_EQ(total, 4);
  // The line field of the same (blocks' pattern orientation).
  options.field.symmetry = 2;
  const FormDiagramField line = compute_form_diagram_field(domain, *target, {}, options);
  EXPECT_EQ(line.report.index_sum_numerator, 2);
  for (Eigen::Index t = 0; t < line.field.angles.size(); ++t) EXPECT_LT(line.field.angles[t], M_PI);
}

TEST(FormDiagramField, SamplesSurviveTheSceneFileRoundTrip) {
  PlanDomain domain;
  domain.outer = circle_polygon({0, 0}, 1, 48);
  const auto target = make_formula_target("1 - x^2 - y^2", "test");
  FormDiagramFieldOptions options;
  options.mesh.min_samples = 400;
  const FormDiagramField r = compute_form_diagram_field(domain, *target, {}, options);
  Scene scene;
  scene.vertices = Eigen::MatrixX3d::Zero(r.mesh.vertices.rows(), 3);
  scene.vertices.leftCols<2>() = r.mesh.vertices;
  for (Eigen::Index t = 0; t < r.mesh.triangles.rows(); ++t)
    scene.faces.push_back({r.mesh.triangles(t, 0), r.mesh.triangles(t, 1), r.mesh.triangles(t, 2)});
  scene.field = direction_field_samples(r.mesh, r.field);
  const Scene back = parse_scene(scene_to_json_text(scene), "round trip");
  ASSERT_TRUE(back.field.has_value());
  EXPECT_EQ(back.field->symmetry, 4);
  EXPECT_EQ(back.field->angles, scene.field->angles);
  EXPECT_EQ(back.field->points, scene.field->points);
  ASSERT_EQ(back.field->singularities.size(), r.field.singularities.size());
  int total = 0;
  for (const auto& s : back.field->singularities) total += s.index_numerator;
  EXPECT_EQ(total, 4);
}

}  // namespace
}  // namespace voussoir
