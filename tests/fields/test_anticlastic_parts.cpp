#include "core/fields/anticlastic_parts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/fields/force_flow_constraints.h"
#include "core/fields/plan_mesh_of_domain.h"
#include "core/input_error.h"
#include "tests/fields/field_test_support.h"

namespace voussoir {
namespace {

using testing::barycentre;
using testing::FunctionTarget;

// An arch in x over a y-profile whose second derivative
// B''(y) = 0.5 (y^2 - 0.09) (1 + 0.8 y) is negative for |y| < 0.3 (a dome)
// and positive beyond: two anticlastic strips, y > 0.3 with k_max / |k_min|
// up to about 1.6 (at the corners) and y < -0.3 with at most about 0.2.
// H_xy = 0, so K has the sign of -B''.
double two_strips(double x, double y) {
  const double b = 0.5 * (y * y * y * y / 12 + 0.8 * y * y * y * y * y / 20 - 0.09 * y * y / 2 - 0.072 * y * y * y / 6);
  return 0.6 - 0.5 * x * x + b;
}

struct Strips {
  PlanMeshResult meshed;
  MeshEdges edges;
  CurvatureDirections curvature;
  double threshold = 0;  // force_flow_constraints' default: 1e-4 (largest |k|)^2
};

Strips strips() {
  PlanDomain domain;
  domain.outer = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  PlanMeshConstraints constraints;
  constraints.supports.whole_boundary = true;  // no open edge: no hard triangle
  PlanMeshOptions options;
  options.min_samples = 1500;
  Strips s;
  s.meshed = plan_mesh_of_domain(domain, constraints, options);
  s.edges = mesh_edges(s.meshed.mesh.triangles, s.meshed.mesh.vertices.rows());
  s.curvature = curvature_directions(s.meshed.mesh, FunctionTarget(two_strips));
  const double largest = std::max(s.curvature.k_max.cwiseAbs().maxCoeff(), s.curvature.k_min.cwiseAbs().maxCoeff());
  s.threshold = 1e-4 * largest * largest;
  return s;
}

double ratio(const CurvatureDirections& c, Eigen::Index t) { return c.k_max[t] / -c.k_min[t]; }

// The parts are the connected components of {K < -threshold} across M's
// edges: membership, one part across every shared edge, counts and the
// largest ratio exactly; here one part per strip.
TEST(AnticlasticParts, AreTheConnectedComponentsWithTheirLargestRatio) {
  const Strips s = strips();
  const AnticlasticParts parts = anticlastic_parts(s.edges, s.curvature, s.threshold);
  const Eigen::Index T = s.meshed.mesh.triangles.rows();
  ASSERT_EQ(static_cast<Eigen::Index>(parts.part_of_triangle.size()), T);
  ASSERT_EQ(parts.parts.size(), 2u);
  std::vector<int> count(2, 0);
  std::vector<double> largest(2, 0);
  for (Eigen::Index t = 0; t < T; ++t) {
    const int p = parts.part_of_triangle[t];
    EXPECT_EQ(p >= 0, s.curvature.gaussian[t] < -s.threshold) << "triangle " << t;
    if (p < 0) continue;
    ++count[p];
    largest[p] = std::max(largest[p], ratio(s.curvature, t));
    // The strip the part is.
    EXPECT_GT(std::abs(barycentre(s.meshed.mesh, t).y()), 0.25);
  }
  for (Eigen::Index e = 0; e < s.edges.vertices.rows(); ++e) {
    const int a = s.edges.faces(e, 0), b = s.edges.faces(e, 1);
    if (a >= 0 && b >= 0 && parts.part_of_triangle[a] >= 0 && parts.part_of_triangle[b] >= 0)
      EXPECT_EQ(parts.part_of_triangle[a], parts.part_of_triangle[b]) << "edge " << e;
  }
  for (int p = 0; p < 2; ++p) {
    EXPECT_EQ(parts.parts[p].triangles, count[p]);
    EXPECT_EQ(parts.parts[p].largest_ratio, largest[p]);
  }
  const double strong = std::max(largest[0], largest[1]), weak = std::min(largest[0], largest[1]);
  EXPECT_GT(strong, 0.5);
  EXPECT_LT(weak, 0.25);
  // Nothing is anticlastic on a dome.
  const CurvatureDirections dome =
      curvature_directions(s.meshed.mesh, FunctionTarget([](double x, double y) { return 1 - x * x - y * y; }));
  EXPECT_TRUE(anticlastic_parts(s.edges, dome, 0).parts.empty());
}

// force_flow_constraints with anticlastic_part_ratio P: the strong strip is
// constrained whole, also where its own ratio is below P (the per-triangle
// anticlastic_ratio would free those), the weak strip not at all; P = 0 is
// the default's constraints exactly.
TEST(AnticlasticParts, ForceFlowConstraintsKeepOrFreeEachPartWhole) {
  const Strips s = strips();
  const AnticlasticParts parts = anticlastic_parts(s.edges, s.curvature, s.threshold);
  const int strong = parts.parts[0].largest_ratio > parts.parts[1].largest_ratio ? 0 : 1;
  const FunctionTarget target(two_strips);
  ForceFlowOptions options;
  options.anticlastic_part_ratio = 0.3;
  const ForceFlowConstraints c = force_flow_constraints(s.meshed.mesh, s.edges, s.meshed.chains, target, options);
  EXPECT_EQ(c.anticlastic_parts, 2);
  EXPECT_EQ(c.anticlastic_parts_left_free, 1);
  std::set<int> expected;
  int below_p = 0;
  for (size_t t = 0; t < parts.part_of_triangle.size(); ++t)
    if (parts.part_of_triangle[t] == strong) {
      expected.insert(static_cast<int>(t));
      if (!(s.curvature.k_max[t] > 0.3 * -s.curvature.k_min[t])) ++below_p;
    }
  EXPECT_GT(below_p, 0);  // the part keeps triangles a per-triangle ratio would free
  EXPECT_EQ(std::set<int>(c.constraints.soft_triangles.begin(), c.constraints.soft_triangles.end()), expected);
  EXPECT_EQ(c.anticlastic_triangles, static_cast<int>(expected.size()));

  options.anticlastic_part_ratio = 0;
  const ForceFlowConstraints every = force_flow_constraints(s.meshed.mesh, s.edges, s.meshed.chains, target, options);
  std::vector<int> anticlastic;  // every triangle with K < -threshold, as Panozzo Sec. 4.2 lists them
  for (size_t t = 0; t < parts.part_of_triangle.size(); ++t)
    if (s.curvature.gaussian[t] < -s.threshold) anticlastic.push_back(static_cast<int>(t));
  EXPECT_EQ(every.constraints.soft_triangles, anticlastic);
  for (size_t k = 0; k < anticlastic.size(); ++k)
    EXPECT_EQ(every.constraints.soft_angles[k], s.curvature.min_direction[anticlastic[k]]);
  EXPECT_EQ(every.anticlastic_triangles, parts.parts[0].triangles + parts.parts[1].triangles);
  EXPECT_EQ(every.anticlastic_parts_left_free, 0);

  // A part smaller than anticlastic_part_min_share of M is not judged: at 1
  // every part is, so nothing is freed.
  ForceFlowOptions unjudged = options;
  unjudged.anticlastic_part_ratio = 0.3;
  unjudged.anticlastic_part_min_share = 1;
  const ForceFlowConstraints kept = force_flow_constraints(s.meshed.mesh, s.edges, s.meshed.chains, target, unjudged);
  EXPECT_EQ(kept.constraints.soft_triangles, anticlastic);
  EXPECT_EQ(kept.anticlastic_parts_left_free, 0);
  // The per-triangle ratio at the same 0.3 frees the strong strip's weak triangles too.
  ForceFlowOptions per_triangle;
  per_triangle.anticlastic_ratio = 0.3;
  EXPECT_EQ(force_flow_constraints(s.meshed.mesh, s.edges, s.meshed.chains, target, per_triangle).anticlastic_triangles,
            static_cast<int>(expected.size()) - below_p);
  options.anticlastic_part_ratio = -0.1;
  EXPECT_THROW(force_flow_constraints(s.meshed.mesh, s.edges, s.meshed.chains, target, options), InputError);
}

}  // namespace
}  // namespace voussoir
