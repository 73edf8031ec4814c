// Form diagrams over a plan domain: CCW triangles covering the domain, Euler
// counts matching its holes.

#include "core/bestfit/form_diagram_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "core/network.h"

namespace voussoir {
namespace {

double signed_area(const FormDiagram& d, const std::vector<int>& f) {
  const Eigen::RowVector2d a = d.vertices.row(f[0]), b = d.vertices.row(f[1]), c = d.vertices.row(f[2]);
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

TEST(FormDiagramGrid, RectangleGridCounts) {
  for (int nx : {1, 3, 8})
    for (int ny : {1, 2, 5}) {
      const FormDiagram grid = rectangle_grid(-1, 2, 3, 5, nx, ny);
      EXPECT_EQ(grid.vertices.rows(), (nx + 1) * (ny + 1));
      EXPECT_EQ(grid.faces.size(), static_cast<size_t>(2 * nx * ny));
      double area = 0;
      for (const auto& f : grid.faces) {
        EXPECT_GT(signed_area(grid, f), 0);
        area += signed_area(grid, f);
      }
      EXPECT_NEAR(area, 12.0, 1e-12);
      ASSERT_EQ(grid.boundary_loops.size(), 1u);
      EXPECT_EQ(grid.boundary_loops[0].size(), static_cast<size_t>(2 * (nx + ny)));
    }
}

TEST(FormDiagramGrid, TriangulatedDomainWithHoles) {
  PlanDomain domain;
  domain.outer = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  domain.holes.push_back(circle_polygon({1, 1.5}, 0.5, 16));
  domain.holes.push_back({{2.5, 1}, {3.2, 1}, {3.2, 2}, {2.5, 2}});
  for (double spacing : {0.4, 0.2, 0.1}) {
    const FormDiagram d = triangulate_domain(domain, spacing);
    double area = 0;
    for (const auto& f : d.faces) {
      EXPECT_GT(signed_area(d, f), 0);
      area += signed_area(d, f);
    }
    const double hole_area = 16 * 0.25 * std::sin(2 * M_PI / 16) / 2 + 0.7;
    EXPECT_NEAR(area, 12 - hole_area, 1e-9);
    EXPECT_EQ(d.boundary_loops.size(), 3u);
    const Eigen::MatrixX2i edges = edges_from_faces(d.faces);
    EXPECT_EQ(d.vertices.rows() - edges.rows() + static_cast<Eigen::Index>(d.faces.size()), 2 - 3);
    // Edge lengths near the spacing.
    for (Eigen::Index e = 0; e < edges.rows(); ++e) {
      const double length = (d.vertices.row(edges(e, 0)) - d.vertices.row(edges(e, 1))).norm();
      EXPECT_LT(length, 2.0 * spacing);
    }
  }
}

// split_boundary_sides = false: the boundary loops are exactly the polygons'
// corners (no sample inside a side, however long), in their order; the
// lattice still fills the domain at the spacing.
TEST(FormDiagramGrid, CornersOnlyBoundaryKeepsThePolygonsCorners) {
  PlanDomain domain;
  domain.outer = {{0, 0}, {1, -0.05}, {2, 0}, {2.1, 1}, {2, 2}, {0, 2}};  // sides up to 2 long
  domain.holes.push_back(circle_polygon({1, 1}, 0.4, 7));
  DomainRefinement corners_only;
  corners_only.split_boundary_sides = false;
  const double spacing = 0.2;
  const FormDiagram d = triangulate_domain(domain, spacing, corners_only);
  ASSERT_EQ(d.boundary_loops.size(), 2u);
  for (size_t l = 0; l < 2; ++l) {
    const std::vector<Eigen::Vector2d>& polygon = l == 0 ? domain.outer : domain.holes[0];
    ASSERT_EQ(d.boundary_loops[l].size(), polygon.size());
    for (int v : d.boundary_loops[l]) {
      double nearest = 1e300;
      for (const Eigen::Vector2d& corner : polygon) nearest = std::min(nearest, (d.vertices.row(v).transpose() - corner).norm());
      EXPECT_EQ(nearest, 0.0);
    }
  }
  double area = 0;
  for (const auto& f : d.faces) {
    EXPECT_GT(signed_area(d, f), 0);
    area += signed_area(d, f);
  }
  const double hole_area = 7 * 0.16 * std::sin(2 * M_PI / 7) / 2;
  EXPECT_NEAR(area, 2 * 2 + 0.5 * 0.05 * 2 + 0.5 * 0.1 * 2 - hole_area, 1e-9);
  // The default splits the same sides: more boundary samples.
  EXPECT_GT(triangulate_domain(domain, spacing).boundary_loops[0].size(), domain.outer.size());
}

// Point refinement: every point becomes a vertex, the result still covers the
// domain with CCW triangles (Euler count of a disk), and with rings the edges
// at a point are near finest_ratio x spacing, longer away from it.
TEST(FormDiagramGrid, PointRefinementPutsVerticesAtPointsAndGrades) {
  PlanDomain domain;
  domain.outer = {{-1.6, -1}, {1.6, -1}, {1.6, 1}, {-1.6, 1}};
  const double spacing = 0.14;
  for (double ratio : {1.0, 0.5, 0.3})
    for (double radius : {2.0, 3.0}) {
      DomainRefinement refinement;
      refinement.points = {{-0.8, 0}, {0.8, 0.013}, {0.37, -0.61}};
      refinement.finest_ratio = ratio;
      refinement.radius = radius;
      const FormDiagram d = triangulate_domain(domain, spacing, refinement);
      double area = 0;
      for (const auto& f : d.faces) {
        EXPECT_GT(signed_area(d, f), 0);
        area += signed_area(d, f);
      }
      EXPECT_NEAR(area, 3.2 * 2, 1e-9);
      const Eigen::MatrixX2i edges = edges_from_faces(d.faces);
      EXPECT_EQ(d.vertices.rows() - edges.rows() + static_cast<Eigen::Index>(d.faces.size()), 1);
      ASSERT_EQ(d.boundary_loops.size(), 1u);
      for (const Eigen::Vector2d& point : refinement.points) {
        Eigen::Index nearest = 0;
        const double distance = (d.vertices.rowwise() - point.transpose()).rowwise().norm().minCoeff(&nearest);
        EXPECT_LT(distance, 1e-12) << "ratio " << ratio;
        double at_point = 0;
        int count = 0;
        for (Eigen::Index e = 0; e < edges.rows(); ++e)
          if (edges(e, 0) == nearest || edges(e, 1) == nearest) {
            at_point += (d.vertices.row(edges(e, 0)) - d.vertices.row(edges(e, 1))).norm();
            ++count;
          }
        ASSERT_GE(count, 3);
        at_point /= count;
        EXPECT_GT(at_point, 0.6 * std::min(ratio, 1.0) * spacing);
        EXPECT_LT(at_point, 1.6 * std::min(ratio, 1.0) * spacing) << "ratio " << ratio << " radius " << radius;
      }
      for (Eigen::Index e = 0; e < edges.rows(); ++e)
        EXPECT_LT((d.vertices.row(edges(e, 0)) - d.vertices.row(edges(e, 1))).norm(), 2.0 * spacing);
    }
}

// Smoothing moves lattice vertices only: the boundary samples stay where they
// were, the triangles still cover the domain CCW, and the count is unchanged.
TEST(FormDiagramGrid, SmoothingKeepsBoundaryAndCoverage) {
  PlanDomain domain;
  domain.outer = circle_polygon({0, 0}, 1.3, 40);
  domain.holes.push_back({{0.2, -0.2}, {0.6, -0.2}, {0.6, 0.3}, {0.2, 0.3}});
  for (int passes : {0, 1, 3}) {
    DomainRefinement refinement;
    refinement.smoothing_passes = passes;
    refinement.points = {{-0.5, 0.1}};
    const FormDiagram d = triangulate_domain(domain, 0.17, refinement);
    double area = 0;
    for (const auto& f : d.faces) {
      EXPECT_GT(signed_area(d, f), 0);
      area += signed_area(d, f);
    }
    EXPECT_NEAR(area, 40 * 1.69 * std::sin(2 * M_PI / 40) / 2 - 0.4 * 0.5, 1e-9);
    ASSERT_EQ(d.boundary_loops.size(), 2u);
    const Eigen::MatrixX2i edges = edges_from_faces(d.faces);
    EXPECT_EQ(d.vertices.rows() - edges.rows() + static_cast<Eigen::Index>(d.faces.size()), 0);
    // Boundary vertices lie on the domain's boundary; the rest inside it.
    std::vector<bool> on_boundary(d.vertices.rows(), false);
    for (const auto& loop : d.boundary_loops)
      for (int v : loop) on_boundary[v] = true;
    for (Eigen::Index v = 0; v < d.vertices.rows(); ++v) {
      const Eigen::Vector2d p = d.vertices.row(v).transpose();
      if (on_boundary[v])
        EXPECT_LT(domain.boundary_distance(p), 1e-12);
      else
        EXPECT_TRUE(domain.contains(p) && domain.boundary_distance(p) > 0.25 * 0.17) << "passes " << passes;
    }
    EXPECT_LT((d.vertices.rowwise() - Eigen::RowVector2d(-0.5, 0.1)).rowwise().norm().minCoeff(), 1e-12);
  }
}

// Degenerate boundaries must triangulate (Issue 17: a regular 20-gon written to
// 11 decimals failed with "edges[12] is used twice in the same direction").
// Every case: CCW triangles, each directed edge used once, one boundary loop per
// polygon, area equal to the polygon's.
struct DegenerateDomainCase {
  std::string name;
  PlanDomain domain;
  double spacing;
};

std::vector<Eigen::Vector2d> rounded(std::vector<Eigen::Vector2d> polygon, int decimals) {
  for (auto& p : polygon)
    for (int c = 0; c < 2; ++c) {
      char text[64];
      std::snprintf(text, sizeof text, "%.*f", decimals, p(c));
      p(c) = std::strtod(text, nullptr);
    }
  return polygon;
}

double polygon_area(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    area += polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
  return std::abs(area) / 2;
}

std::vector<DegenerateDomainCase> degenerate_domain_cases() {
  std::vector<DegenerateDomainCase> cases;
  for (double spacing : {0.5, 0.75, 1.0}) {
    cases.push_back({"20gon_11_decimals_" + std::to_string(spacing),
                     {rounded(circle_polygon({5, 5}, 5, 20), 11), {}}, spacing});
    cases.push_back({"20gon_exact_" + std::to_string(spacing), {circle_polygon({5, 5}, 5, 20), {}}, spacing});
  }
  cases.push_back({"circle_256_6_decimals", {rounded(circle_polygon({0, 0}, 3, 256), 6), {}}, 0.2});
  cases.push_back({"annulus_cocircular", {circle_polygon({0, 0}, 2, 64), {circle_polygon({0, 0}, 1, 32)}}, 0.25});
  // Edges on lattice rows and columns: the lattice starts half a row above the
  // bottom, so a domain of whole rows has rows of points exactly on its sides.
  const double row = 0.5 * std::sqrt(3.0) / 2;
  cases.push_back({"lattice_aligned_rectangle", {{{0, 0}, {4, 0}, {4, 8 * row}, {0, 8 * row}}, {}}, 0.5});
  cases.push_back({"lattice_aligned_l_shape",
                   {{{0, 0}, {4, 0}, {4, 4 * row}, {2, 4 * row}, {2, 8 * row}, {0, 8 * row}}, {}}, 0.5});
  cases.push_back({"square_with_collinear_samples", {{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}, {}}, 0.1});
  cases.push_back({"thin_concave_comb",
                   {{{0, 0}, {3, 0}, {3, 2}, {2.2, 2}, {2.2, 0.6}, {1.8, 0.6}, {1.8, 2}, {0, 2}}, {}}, 0.13});
  return cases;
}

class DegenerateDomain : public testing::TestWithParam<DegenerateDomainCase> {};

TEST_P(DegenerateDomain, TriangulatesValidly) {
  const DegenerateDomainCase& c = GetParam();
  FormDiagram d;
  ASSERT_NO_THROW(d = triangulate_domain(c.domain, c.spacing));
  std::map<std::pair<int, int>, int> directed;
  double area = 0;
  for (const auto& f : d.faces) {
    EXPECT_GT(signed_area(d, f), 0);
    area += signed_area(d, f);
    for (size_t k = 0; k < 3; ++k) ++directed[{f[k], f[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) EXPECT_EQ(count, 1) << edge.first << " -> " << edge.second;
  double expected = polygon_area(c.domain.outer);
  for (const auto& hole : c.domain.holes) expected -= polygon_area(hole);
  EXPECT_NEAR(area, expected, 1e-9 * expected);
  EXPECT_EQ(d.boundary_loops.size(), 1 + c.domain.holes.size());
  const Eigen::MatrixX2i edges = edges_from_faces(d.faces);
  EXPECT_EQ(d.vertices.rows() - edges.rows() + static_cast<Eigen::Index>(d.faces.size()),
            1 - static_cast<Eigen::Index>(c.domain.holes.size()));
}

INSTANTIATE_TEST_SUITE_P(Cases, DegenerateDomain, testing::ValuesIn(degenerate_domain_cases()),
                         [](const testing::TestParamInfo<DegenerateDomainCase>& info) {
                           std::string name = info.param.name;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace voussoir
