// Field-aligned quad-dominant remeshing (Panozzo Sec. 4.2): planar graph,
// CCW faces of positive area, Euler characteristic of the domain, chains
// exactly on the input, and the alignment / regularity goals on smooth
// fields.

#include "core/input_error.h"
#include "core/remeshing/field_aligned_quads.h"
#include "core/remeshing/quad_mesh_quality.h"
#include "tests/remeshing/plan_domains.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace voussoir {
namespace {

using test_support::PlanDomain;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

K::Point_2 point(const FieldAlignedQuads& q, int v) { return {q.vertices(v, 0), q.vertices(v, 1)}; }

// Pairs of edges that meet anywhere but at one shared end (exact, all pairs).
int count_bad_pairs(const FieldAlignedQuads& q) {
  int bad = 0;
  for (Eigen::Index e = 0; e < q.edges.rows(); ++e)
    for (Eigen::Index f = e + 1; f < q.edges.rows(); ++f) {
      const int a = q.edges(e, 0), b = q.edges(e, 1), c = q.edges(f, 0), d = q.edges(f, 1);
      const K::Segment_2 s(point(q, a), point(q, b)), t(point(q, c), point(q, d));
      if (!CGAL::do_overlap(s.bbox(), t.bbox())) continue;
      const int shared = (a == c) + (a == d) + (b == c) + (b == d);
      if (shared == 2) { ++bad; continue; }
      if (shared == 0) { bad += CGAL::do_intersect(s, t); continue; }
      const int o = (a == c || a == d) ? a : b;
      const int p = o == a ? b : a, r = (o == c) ? d : c;
      // Sharing o: bad only if collinear and on the same side of o.
      if (CGAL::orientation(point(q, o), point(q, p), point(q, r)) == CGAL::COLLINEAR &&
          (point(q, p) - point(q, o)) * (point(q, r) - point(q, o)) > 0)
        ++bad;
    }
  return bad;
}

double face_area(const FieldAlignedQuads& q, const std::vector<int>& face) {
  double twice = 0;
  for (size_t k = 0; k < face.size(); ++k) {
    const int a = face[k], b = face[(k + 1) % face.size()];
    twice += q.vertices(a, 0) * q.vertices(b, 1) - q.vertices(b, 0) * q.vertices(a, 1);
  }
  return 0.5 * twice;
}

// The invariants every Gamma_+ must satisfy.
void expect_valid(const FieldAlignedQuads& q, const PlanDomain& domain) {
  ASSERT_EQ(q.status, QuadMeshStatus::Valid) << q.message;
  EXPECT_TRUE(q.vertices.allFinite());
  EXPECT_EQ(count_bad_pairs(q), 0);
  for (const auto& face : q.faces) {
    ASSERT_GE(face.size(), 3u);
    EXPECT_GT(face_area(q, face), 0);
  }
  // Each directed edge in at most one face; interior edges in two faces, boundary edges in one.
  std::map<std::pair<int, int>, int> uses;
  for (const auto& face : q.faces)
    for (size_t k = 0; k < face.size(); ++k) ++uses[{face[k], face[(k + 1) % face.size()]}];
  for (const auto& [e, n] : uses) EXPECT_EQ(n, 1) << e.first << "->" << e.second;
  for (Eigen::Index e = 0; e < q.edges.rows(); ++e) {
    const int sides = uses.count({q.edges(e, 0), q.edges(e, 1)}) + uses.count({q.edges(e, 1), q.edges(e, 0)});
    const bool boundary = q.edge_kinds[e] == EdgeKind::OpenEdge || q.edge_kinds[e] == EdgeKind::SupportedEdge;
    EXPECT_EQ(sides, boundary ? 1 : 2) << "edge " << e;
  }
  EXPECT_EQ(q.vertices.rows() - q.edges.rows() + static_cast<long>(q.faces.size()), 1 - domain.holes);
  EXPECT_EQ(q.holes, domain.holes);
}

struct Run {
  FieldAlignedQuads quads;
  QuadMeshQuality quality;
};

Run remesh(const PlanDomain& domain, const Eigen::VectorXd& angles, const std::vector<Eigen::Vector2d>& singular = {},
           const FieldAlignedQuadsOptions& options = {}) {
  Run run;
  run.quads = field_aligned_quads(domain.mesh, domain.chains, angles, options);
  run.quality = quad_mesh_quality(run.quads, domain.mesh, domain.chains, angles, singular);
  const auto& q = run.quality;
  std::printf("V %d F %d h %.4f | angle mean %.2f p95 %.2f | quads %.3f valence4 %.3f lengths %.3f | chain %.1e | "
              "merges %d kept %d undone %d | %.3f s\n",
              int(run.quads.vertices.rows()), q.faces, run.quads.edge_length, q.angle_mean_degrees,
              q.angle_p95_degrees, q.quad_share, q.valence4_share, q.length_share_in_range, q.chain_distance,
              run.quads.merges, run.quads.path_vertices_kept, run.quads.merges_undone, run.quads.seconds);
  return run;
}

TEST(FieldAlignedQuads, ConstantFieldOnRectangleIsNearlyARegularGrid) {
  const PlanDomain domain = test_support::rectangle(2, 1, ConstraintKind::OpenEdge);
  ASSERT_GT(domain.mesh.vertices.rows(), 8000);
  const Run run = remesh(domain, test_support::field_angles(domain.mesh, [](Eigen::Vector2d) { return 0.0; }));
  expect_valid(run.quads, domain);
  const auto& q = run.quality;
  EXPECT_LE(q.angle_mean_degrees, 5);
  EXPECT_LE(q.angle_p95_degrees, 12);
  EXPECT_GE(q.quad_share, 0.9);
  EXPECT_GE(q.length_share_in_range, 0.9);
  EXPECT_LE(q.chain_distance, 1e-12);
  EXPECT_EQ(q.crossing_edges, 0);
  EXPECT_GT(q.smallest_face_area, 0);
  EXPECT_NEAR(run.quads.vertices.rows(), 500, 150);  // the paper's resolution
}

}  // namespace
}  // namespace voussoir
