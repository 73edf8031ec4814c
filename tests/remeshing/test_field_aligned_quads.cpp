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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <functional>
#include <map>
#include <random>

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
  EXPECT_EQ(q.status, QuadMeshStatus::Valid) << q.message;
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

struct Remeshed {
  FieldAlignedQuads quads;
  QuadMeshQuality quality;
};

Remeshed remesh(const PlanDomain& domain, const Eigen::VectorXd& angles, const std::vector<Eigen::Vector2d>& singular = {},
           const FieldAlignedQuadsOptions& options = {}) {
  Remeshed run;
  run.quads = field_aligned_quads(domain.mesh, domain.chains, angles, options);
  run.quality = quad_mesh_quality(run.quads, domain.mesh, domain.chains, angles, singular);
  const auto& q = run.quality;
  std::printf("V %d F %d h %.4f | angle mean %.2f p95 %.2f | quads %.3f valence4 %.3f lengths %.3f | chain %.1e | "
              "merges %d kept %d | %s | %.3f s\n",
              int(run.quads.vertices.rows()), q.faces, run.quads.edge_length, q.angle_mean_degrees,
              q.angle_p95_degrees, q.quad_share, q.valence4_share, q.length_share_in_range, q.chain_distance,
              run.quads.merges, run.quads.path_vertices_kept, run.quads.message.c_str(), run.quads.seconds);
  std::printf("  tracing %.3f s, arrangement %.3f s, streamlines %d, arrangement vertices %d\n",
              run.quads.streamline_seconds, run.quads.arrangement_seconds, run.quads.streamlines,
              run.quads.arrangement_vertices);
  if (const char* dir = std::getenv("VOUSSOIR_REMESHING_DUMP")) {  // faces for looking at, one file per run
    static int count = 0;
    std::FILE* f = std::fopen((std::string(dir) + "/mesh" + std::to_string(count++) + ".txt").c_str(), "w");
    for (Eigen::Index v = 0; v < run.quads.vertices.rows(); ++v)
      std::fprintf(f, "v %.17g %.17g %d\n", run.quads.vertices(v, 0), run.quads.vertices(v, 1),
                   int(run.quads.vertex_flags[v].corner));
    for (const auto& face : run.quads.faces) {
      std::fprintf(f, "f");
      for (int v : face) std::fprintf(f, " %d", v);
      std::fprintf(f, "\n");
    }
    std::fclose(f);
  }
  return run;
}

TEST(FieldAlignedQuads, ConstantFieldOnRectangleIsNearlyARegularGrid) {
  const PlanDomain domain = test_support::rectangle(2, 1, ConstraintKind::OpenEdge);
  ASSERT_GT(domain.mesh.vertices.rows(), 8000);
  const Remeshed run = remesh(domain, test_support::field_angles(domain.mesh, [](Eigen::Vector2d) { return 0.0; }));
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

TEST(FieldAlignedQuads, FieldAt30DegreesOnSupportedRectangle) {
  const PlanDomain domain = test_support::rectangle(2, 1, ConstraintKind::SupportedEdge);
  const Remeshed run = remesh(domain, test_support::field_angles(domain.mesh, [](Eigen::Vector2d) { return M_PI / 6; }));
  expect_valid(run.quads, domain);
  const auto& q = run.quality;
  EXPECT_LE(q.angle_mean_degrees, 5);
  EXPECT_LE(q.angle_p95_degrees, 12);
  EXPECT_GE(q.valence4_share, 0.9);
  EXPECT_EQ(q.crossing_edges, 0);
  // Supported edges need not follow the field: cells cut by the boundary are
  // triangles and pentagons, so the quad share is lower than on open edges.
  EXPECT_GE(q.quad_share, 0.85);
  EXPECT_GE(q.length_share_in_range, 0.9);
  for (const auto& flags : run.quads.vertex_flags) EXPECT_FALSE(flags.open_edge);
}

// The same field with and without snapping crossings onto the supported
// boundary (core/remeshing/boundary_snapping.h): fewer faces that are not
// quads, the boundary exactly the rectangle, the alignment goals kept.
TEST(FieldAlignedQuads, SnappingOntoSupportedEdgesRemovesClippedTriangles) {
  const PlanDomain domain = test_support::rectangle(2, 1, ConstraintKind::SupportedEdge);
  const Eigen::VectorXd angles = test_support::field_angles(domain.mesh, [](Eigen::Vector2d) { return M_PI / 6; });
  // The spacing rules the snap was measured with (docs/form-diagrams.md, Limits).
  FieldAlignedQuadsOptions off;
  off.test_ratio = 0.5;
  off.seed_ratio = 0.8;
  off.match_face_count = false;
  off.collapse_short_edges = false;
  FieldAlignedQuadsOptions on = off;
  on.snap_boundary_crossings = true;
  const Remeshed plain = remesh(domain, angles, {}, off);
  const Remeshed snapped = remesh(domain, angles, {}, on);
  expect_valid(snapped.quads, domain);
  EXPECT_EQ(plain.quads.boundary_snaps, 0);
  EXPECT_GT(snapped.quads.boundary_snaps, 0);
  auto nonquads = [](const FieldAlignedQuads& q) {
    int n = 0;
    for (const auto& face : q.faces) n += face.size() != 4;
    return n;
  };
  EXPECT_LT(nonquads(snapped.quads), nonquads(plain.quads));
  EXPECT_GT(snapped.quality.quad_share, plain.quality.quad_share);
  const auto& q = snapped.quality;
  EXPECT_LE(q.angle_mean_degrees, 5);
  EXPECT_LE(q.angle_p95_degrees, 12);
  EXPECT_EQ(q.crossing_edges, 0);
  // Plan area unchanged: the boundary is the rectangle, every boundary vertex on it.
  double area = 0;
  for (const auto& face : snapped.quads.faces) area += face_area(snapped.quads, face);
  EXPECT_NEAR(area, 2.0, 1e-12);
  for (Eigen::Index v = 0; v < snapped.quads.vertices.rows(); ++v) {
    if (!snapped.quads.vertex_flags[v].supported_edge) continue;
    const double x = snapped.quads.vertices(v, 0), y = snapped.quads.vertices(v, 1);
    EXPECT_LE(std::min({std::abs(x), std::abs(x - 2), std::abs(y), std::abs(y - 1)}), 1e-12) << x << " " << y;
  }
}

TEST(FieldAlignedQuads, ConcentricFieldOnDiskWithOpenBoundary) {
  const PlanDomain domain = test_support::disk(1, 256, ConstraintKind::OpenEdge);
  ASSERT_EQ(domain.chains.size(), 1u);
  ASSERT_TRUE(domain.chains[0].closed);
  const Eigen::VectorXd angles =
      test_support::field_angles(domain.mesh, [](Eigen::Vector2d c) { return std::atan2(c.y(), c.x()) + M_PI / 2; });
  const Remeshed run = remesh(domain, angles, {Eigen::Vector2d(0, 0)});
  expect_valid(run.quads, domain);
  const auto& q = run.quality;
  EXPECT_LE(q.angle_mean_degrees, 5);
  EXPECT_LE(q.angle_p95_degrees, 12);
  EXPECT_LE(q.chain_distance, 1e-12);
  // Not a smooth field: radial lines start and stop (T-junctions, counted
  // as pentagons) and polygons gather at the singular centre. Measured 0.881
  // quads and 0.884 lengths in range at 484 vertices (0.908 and 0.914 at
  // 604 vertices, before the vertex count is corrected to the target).
  EXPECT_GE(q.quad_share, 0.85);
  EXPECT_GE(q.length_share_in_range, 0.85);
  EXPECT_NEAR(run.quads.vertices.rows(), 500, 75);
  EXPECT_EQ(run.quads.passes, 2);
  int on_circle = 0;
  for (const auto& flags : run.quads.vertex_flags) on_circle += flags.open_edge;
  EXPECT_GE(on_circle, 20);  // radial lines end on the open edge
}

// Edges shorter than 0.6 h with an end at an interior vertex of degree 3
// (a line that ends on another: a T-junction).
int short_edges_at_t_junctions(const FieldAlignedQuads& q) {
  std::vector<int> degree(q.vertices.rows(), 0);
  for (Eigen::Index e = 0; e < q.edges.rows(); ++e) ++degree[q.edges(e, 0)], ++degree[q.edges(e, 1)];
  auto t_junction = [&](int v) {
    const VertexFlags& f = q.vertex_flags[v];
    return degree[v] == 3 && !f.open_edge && !f.supported_edge && !f.feature;
  };
  int count = 0;
  for (Eigen::Index e = 0; e < q.edges.rows(); ++e) {
    const int a = q.edges(e, 0), b = q.edges(e, 1);
    if ((q.vertices.row(a) - q.vertices.row(b)).norm() < 0.6 * q.edge_length && (t_junction(a) || t_junction(b)))
      ++count;
  }
  return count;
}

// Radial lines of a concentric field diverge; a line that ends beside a
// neighbour it does not meet now stops where the strip is still
// test_ratio spacings wide, instead of running on across one more ring.
TEST(FieldAlignedQuads, RunOnOnlyToMeetLeavesFewerShortEdgesAtLineEnds) {
  const PlanDomain domain = test_support::disk(1, 256, ConstraintKind::OpenEdge);
  const Eigen::VectorXd angles =
      test_support::field_angles(domain.mesh, [](Eigen::Vector2d c) { return std::atan2(c.y(), c.x()) + M_PI / 2; });
  const Remeshed running_on = remesh(domain, angles, {Eigen::Vector2d(0, 0)});
  FieldAlignedQuadsOptions options;
  options.run_on_only_to_meet = true;
  const Remeshed stopping = remesh(domain, angles, {Eigen::Vector2d(0, 0)}, options);
  expect_valid(stopping.quads, domain);
  const int before = short_edges_at_t_junctions(running_on.quads), after = short_edges_at_t_junctions(stopping.quads);
  std::printf("  short edges at T-junctions: %d running on, %d stopping\n", before, after);
  EXPECT_LT(after, before);
  EXPECT_GE(stopping.quality.length_share_in_range, running_on.quality.length_share_in_range);
  EXPECT_LE(stopping.quality.angle_p95_degrees, 12);
}

// A field of index k/4 about the centre of a square: with separatrices the
// singular point becomes one vertex of degree 4 - k.
void expect_singular_vertex(int index) {
  const PlanDomain domain = test_support::rectangle(2, 2, ConstraintKind::OpenEdge);
  const Eigen::Vector2d centre(1, 1);
  const Eigen::VectorXd angles = test_support::field_angles(domain.mesh, [&](Eigen::Vector2d c) {
    return index * std::atan2(c.y() - centre.y(), c.x() - centre.x()) / 4;
  });
  FieldAlignedQuadsOptions options;
  options.separatrices = true;
  const FieldAlignedQuads q = field_aligned_quads(domain.mesh, domain.chains, angles, options, {{centre, index}});
  expect_valid(q, domain);
  EXPECT_EQ(q.separatrix_points, 1);
  EXPECT_EQ(q.separatrix_lines, 4 - index);
  std::vector<int> degree(q.vertices.rows(), 0);
  for (Eigen::Index e = 0; e < q.edges.rows(); ++e) ++degree[q.edges(e, 0)], ++degree[q.edges(e, 1)];
  Eigen::Index nearest = 0;
  (q.vertices.rowwise() - centre.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
  EXPECT_LE((q.vertices.row(nearest).transpose() - centre).norm(), 0.3 * q.edge_length);
  EXPECT_EQ(degree[nearest], 4 - index);
}

TEST(FieldAlignedQuads, SeparatricesMakeAVertexOfDegreeThreeAtIndexPlusAQuarter) { expect_singular_vertex(1); }

TEST(FieldAlignedQuads, SeparatricesMakeAVertexOfDegreeFiveAtIndexMinusAQuarter) { expect_singular_vertex(-1); }

TEST(FieldAlignedQuads, SquareWithHole) {
  const PlanDomain domain = test_support::square_with_hole(ConstraintKind::OpenEdge);
  ASSERT_EQ(domain.holes, 1);
  const Remeshed run = remesh(domain, test_support::field_angles(domain.mesh, [](Eigen::Vector2d) { return 0.0; }));
  expect_valid(run.quads, domain);
  const auto& q = run.quality;
  EXPECT_LE(q.angle_mean_degrees, 5);
  EXPECT_LE(q.angle_p95_degrees, 12);
  EXPECT_GE(q.quad_share, 0.98);  // the reflex corners of the hole send their lines into the domain
  EXPECT_GE(q.length_share_in_range, 0.9);
  EXPECT_LE(q.chain_distance, 1e-12);
  int corners = 0;
  for (const auto& flags : run.quads.vertex_flags) corners += flags.corner;
  EXPECT_EQ(corners, 8);
}

TEST(FieldAlignedQuads, LShapeKeepsTheReflexCorner) {
  const PlanDomain domain = test_support::l_shape(ConstraintKind::OpenEdge);
  const Remeshed run = remesh(domain, test_support::field_angles(domain.mesh, [](Eigen::Vector2d) { return 0.0; }));
  expect_valid(run.quads, domain);
  bool reflex = false;
  for (Eigen::Index v = 0; v < run.quads.vertices.rows(); ++v)
    reflex = reflex || (run.quads.vertices(v, 0) == 1 && run.quads.vertices(v, 1) == 1 && run.quads.vertex_flags[v].corner);
  EXPECT_TRUE(reflex);
  EXPECT_GE(run.quality.quad_share, 0.9);
  EXPECT_LE(run.quality.chain_distance, 1e-12);
}

TEST(FieldAlignedQuads, FeatureInsideTheDomainIsCoveredByAnEdgeChain) {
  const Eigen::Vector2d a(0.4, 0.3), b(1.6, 0.7);
  const PlanDomain domain = test_support::mesh_domain({{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}, {}, true,
                                                      ConstraintKind::SupportedEdge, 10000, {{a, b}});
  ASSERT_EQ(domain.chains.back().kind, ConstraintKind::Feature);
  ASSERT_GT(domain.chains.back().vertices.size(), 10u);
  const double theta = std::atan2(b.y() - a.y(), b.x() - a.x());
  const Remeshed run = remesh(domain, test_support::field_angles(domain.mesh, [&](Eigen::Vector2d) { return theta; }));
  expect_valid(run.quads, domain);
  const auto& q = run.quads;
  // The feature edges of Gamma_+ cover the feature: their lengths add up to its length, and their ends lie on it.
  double covered = 0;
  for (Eigen::Index e = 0; e < q.edges.rows(); ++e)
    if (q.edge_kinds[e] == EdgeKind::Feature) covered += (q.vertices.row(q.edges(e, 0)) - q.vertices.row(q.edges(e, 1))).norm();
  EXPECT_NEAR(covered, (b - a).norm(), 1e-12);
  EXPECT_LE(run.quality.chain_distance, 1e-12);
  EXPECT_LE(run.quality.angle_mean_degrees, 5);
  EXPECT_LE(run.quality.angle_p95_degrees, 12);
  int feature_vertices = 0;
  for (const auto& flags : q.vertex_flags) feature_vertices += flags.feature;
  EXPECT_GE(feature_vertices, 10);
}

TEST(FieldAlignedQuads, EdgeLengthOptionSetsTheResolution) {
  const PlanDomain domain = test_support::rectangle(2, 1, ConstraintKind::OpenEdge);
  const Eigen::VectorXd angles = test_support::field_angles(domain.mesh, [](Eigen::Vector2d) { return 0.0; });
  FieldAlignedQuadsOptions options;
  options.edge_length = 0.1;
  const Remeshed run = remesh(domain, angles, {}, options);
  expect_valid(run.quads, domain);
  EXPECT_EQ(run.quads.edge_length, 0.1);
  // 21 by 11 lines of a 0.1 grid on a 2 by 1 rectangle.
  EXPECT_NEAR(run.quads.vertices.rows(), 21 * 11, 25);
}

// Fields that are not aligned with the boundary, with singularities of
// index +-1/4 inside, and with per-triangle noise: the result must still be
// a valid Gamma_+ on every domain.
TEST(FieldAlignedQuads, ValidOnRoughFieldsAndEveryDomain) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(-0.25, 0.25);
  const std::vector<std::pair<const char*, std::function<double(Eigen::Vector2d)>>> fields = {
      {"waves", [](Eigen::Vector2d c) { return 0.6 * std::sin(2 * c.x()) * std::cos(3 * c.y()); }},
      {"four singularities",
       [](Eigen::Vector2d c) {
         const double s[4][3] = {{0.5, 0.5, 1}, {1.5, 0.5, -1}, {0.6, 1.6, -1}, {1.4, 0.8, 1}};
         double theta = 0.3;
         for (const auto& p : s) theta += 0.25 * p[2] * std::atan2(c.y() - p[1], c.x() - p[0]);
         return theta;
       }},
      {"noisy constant", [&](Eigen::Vector2d) { return 0.2 + noise(random); }},
  };
  const std::vector<std::pair<const char*, PlanDomain>> domains = {
      {"rectangle", test_support::rectangle(2, 1, ConstraintKind::SupportedEdge)},
      {"L-shape", test_support::l_shape(ConstraintKind::SupportedEdge)},
      {"square with hole", test_support::square_with_hole(ConstraintKind::SupportedEdge)},
      {"disk", test_support::disk(1, 256, ConstraintKind::SupportedEdge)},
  };
  for (const auto& [domain_name, domain] : domains)
    for (const auto& [field_name, field] : fields) {
      SCOPED_TRACE(std::string(domain_name) + ", " + field_name);
      const Remeshed run = remesh(domain, test_support::field_angles(domain.mesh, field));
      expect_valid(run.quads, domain);
      EXPECT_EQ(run.quality.crossing_edges, 0);
      EXPECT_GT(run.quality.smallest_face_area, 0);
    }
}

// Random smooth fields (not aligned with the boundary) at random
// resolutions: always a valid Gamma_+, within 20 % of the asked vertex count.
TEST(FieldAlignedQuads, ValidOnRandomFieldsAndResolutions) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<PlanDomain> domains = {test_support::rectangle(2, 1, ConstraintKind::SupportedEdge),
                                           test_support::l_shape(ConstraintKind::OpenEdge),
                                           test_support::square_with_hole(ConstraintKind::SupportedEdge),
                                           test_support::disk(1, 256, ConstraintKind::OpenEdge)};
  for (int run = 0; run < 16; ++run) {
    const PlanDomain& domain = domains[run % 4];
    double a[6];
    for (double& x : a) x = u(random);
    const double k = 1 + 2 * std::abs(u(random));
    const auto field = [&](Eigen::Vector2d c) {
      return a[0] + a[1] * std::sin(k * c.x() + a[2]) + a[3] * std::cos(k * c.y() + a[4]) + a[5] * c.x() * c.y();
    };
    FieldAlignedQuadsOptions options;
    options.target_vertices = 150 + static_cast<int>(random() % 1000);
    SCOPED_TRACE("run " + std::to_string(run) + ", " + std::to_string(options.target_vertices) + " vertices asked");
    const FieldAlignedQuads q =
        field_aligned_quads(domain.mesh, domain.chains, test_support::field_angles(domain.mesh, field), options);
    expect_valid(q, domain);
    EXPECT_NEAR(q.vertices.rows(), options.target_vertices, 0.2 * options.target_vertices);
  }
}

TEST(FieldAlignedQuads, BadInputIsNamed) {
  const PlanDomain domain = test_support::rectangle(2, 1, ConstraintKind::OpenEdge);
  const Eigen::VectorXd angles = test_support::field_angles(domain.mesh, [](Eigen::Vector2d) { return 0.0; });
  EXPECT_THROW(field_aligned_quads(domain.mesh, domain.chains, angles.head(3)), InputError);
  std::vector<ConstraintChain> partial(domain.chains.begin(), domain.chains.end() - 1);
  try {
    field_aligned_quads(domain.mesh, partial, angles);
    FAIL() << "a boundary stretch on no chain was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.element()).find("boundary edge"), std::string::npos);
  }
  Eigen::VectorXd nan_angles = angles;
  nan_angles[7] = std::nan("");
  EXPECT_THROW(field_aligned_quads(domain.mesh, domain.chains, nan_angles), InputError);
  std::vector<ConstraintChain> feature_on_boundary = domain.chains;
  feature_on_boundary[0].kind = ConstraintKind::Feature;
  EXPECT_THROW(field_aligned_quads(domain.mesh, feature_on_boundary, angles), InputError);
  // The sampler and the chains' polylines run on two threads: with both inputs
  // bad, the error is still the sampler's, as when they ran in turn.
  try {
    field_aligned_quads(domain.mesh, partial, nan_angles);
    FAIL() << "a non-finite angle was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.element()), "angles[7]");
  }
}

}  // namespace
}  // namespace voussoir
