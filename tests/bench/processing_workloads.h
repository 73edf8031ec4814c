#pragma once
// The workloads of bench_processing (Liu et al. 2013 Table 1 and Fig. 5-8):
// the smoothing, remeshing and editing cases at the paper's sizes, and the
// example scenes of examples/processing/ built from them.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/power/mesh_from_weights.h"
#include "core/processing/plan_grid_triangulation.h"
#include "core/processing/power_mesh.h"
#include "core/processing/stress_potential.h"
#include "core/processing/weighted_edge_flips.h"
#include "core/scene.h"
#include "tests/support/editing_scenes.h"
#include "tests/support/random_point.h"

namespace voussoir::bench {

struct SmoothingCase {
  PlanTriangulation mesh;
  Eigen::VectorXd w, loads, heights;
  std::vector<bool> supported;
};

// Fig. 5: supported square boundary, all F_i = 0.03, H = 1 (cells of area 2 F / H = 0.06),
// weights with random variation (spikes), the regular triangulation by flips.
inline SmoothingCase fig5_case(int n, unsigned seed = 5) {
  SmoothingCase c;
  const double cell = std::sqrt(0.06), side = n * cell;
  c.mesh = plan_grid_triangulation(n, -side / 2, -side / 2, side / 2, side / 2, 0.3, seed);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  c.supported = plan_grid_boundary(n);
  c.w.resize(c.mesh.V.rows());
  for (Eigen::Index i = 0; i < c.w.size(); ++i) c.w(i) = c.supported[i] ? 0.0 : 0.25 * 0.06 * unit(random);
  if (!flip_to_locally_regular(c.mesh.V, c.w, c.mesh.F).success) std::fprintf(stderr, "fig5 case: hidden vertex\n");
  c.loads = Eigen::VectorXd::Constant(c.w.size(), 0.03);
  c.heights = Eigen::VectorXd::Zero(c.w.size());
  return c;
}

struct RemeshCase {
  PlanTriangulation mesh;
  Eigen::VectorXd w, loads, heights;
  std::vector<bool> supported;
};

// Fig. 6: a grid-like plan (17 x 17 = 289 vertices, interior jittered by 0.2 cells)
// whose weights sample Phi = x^2 + 5 y^2 + xy (Liu Eq. 10), regular triangulation.
// An n x n grid over [-1, 1]^2 (jittered), weights from Fig. 6's Phi, loads
// 0.01 x one-ring area, supported boundary.
inline RemeshCase fig6_grid_case(int n, double jitter, unsigned seed, GridDiagonals diagonals) {
  RemeshCase c;
  c.mesh = plan_grid_triangulation(n, -1, -1, 1, 1, jitter, seed, diagonals);
  const auto phi = make_quadratic_potential(parse_quadratic_potential("fig6"));
  c.w.resize(c.mesh.V.rows());
  for (Eigen::Index i = 0; i < c.w.size(); ++i) c.w(i) = phi->weight(c.mesh.V.row(i).transpose());
  flip_to_locally_regular(c.mesh.V, c.w, c.mesh.F);
  c.supported = plan_grid_boundary(n);
  c.loads = 0.01 * one_ring_areas(c.mesh.V, c.mesh.F);
  c.heights = Eigen::VectorXd::Zero(c.w.size());
  return c;
}

RemeshCase fig6_case() { return fig6_grid_case(16, 0.2, 1, GridDiagonals::Alternating); }

// Fig. 7: a grid-like plan with two supported square holes (287 vertices); weights from
// Phi = (x^2 + 2 y^2)/2 plus a bump, remeshed with the butterfly-estimated Phi_0.
inline RemeshCase fig7_case() {
  RemeshCase c;
  const int n = 16;
  PlanTriangulation grid = plan_grid_triangulation(n, -1, -1, 1, 1, 0.2, 7, GridDiagonals::Alternating);
  // Remove the triangles of two 2 x 2-cell squares (their centre vertices become isolated -> dropped).
  auto in_hole = [&](const Eigen::Vector2d& p) {
    return (std::abs(p.x() + 0.5) < 0.125 && std::abs(p.y()) < 0.125) || (std::abs(p.x() - 0.5) < 0.125 && std::abs(p.y()) < 0.125);
  };
  std::vector<Eigen::Vector3i> kept;
  for (Eigen::Index f = 0; f < grid.F.rows(); ++f) {
    const Eigen::Vector2d centroid = (grid.V.row(grid.F(f, 0)) + grid.V.row(grid.F(f, 1)) + grid.V.row(grid.F(f, 2))).transpose() / 3;
    if (!in_hole(centroid)) kept.push_back(grid.F.row(f).transpose());
  }
  std::vector<int> used(static_cast<size_t>(grid.V.rows()), 0), index(static_cast<size_t>(grid.V.rows()), -1);
  for (const auto& t : kept)
    for (int k = 0; k < 3; ++k) used[t(k)] = 1;
  int count = 0;
  for (size_t i = 0; i < used.size(); ++i)
    if (used[i]) index[i] = count++;
  c.mesh.V.resize(count, 2);
  for (size_t i = 0; i < used.size(); ++i)
    if (used[i]) c.mesh.V.row(index[i]) = grid.V.row(static_cast<Eigen::Index>(i));
  c.mesh.F.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t f = 0; f < kept.size(); ++f)
    for (int k = 0; k < 3; ++k) c.mesh.F(static_cast<Eigen::Index>(f), k) = index[kept[f](k)];
  c.w.resize(count);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d p = c.mesh.V.row(i).transpose();
    const double phi = 0.5 * (p.x() * p.x() + 2 * p.y() * p.y()) + 0.05 * std::exp(-4 * (p - Eigen::Vector2d(0, 0.5)).squaredNorm());
    c.w(i) = p.squaredNorm() - 2 * phi;
  }
  flip_to_locally_regular(c.mesh.V, c.w, c.mesh.F);
  const TriangleEdgeTopology topology = triangle_edge_topology(c.mesh.F, count);
  c.supported = boundary_vertex_mask(topology, count);
  c.loads = 0.01 * one_ring_areas(c.mesh.V, c.mesh.F);
  c.heights = Eigen::VectorXd::Zero(count);
  return c;
}

inline Scene scene_from(const PlanTriangulation& mesh, const Eigen::VectorXd& w, const std::vector<bool>& supported,
                 const Eigen::VectorXd& loads) {
  Scene scene;
  scene.vertices = Eigen::MatrixX3d::Zero(mesh.V.rows(), 3);
  scene.vertices.leftCols<2>() = mesh.V;
  for (int i = 0; i < static_cast<int>(supported.size()); ++i)
    if (supported[i]) scene.supports.push_back(i);
  scene.weights = w;
  scene.loads = loads;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) scene.faces.push_back({mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)});
  MeshFromWeightsOptions options;
  options.initial_triangles = mesh.F;
  const MeshFromWeightsResult result = mesh_from_weights(scene, options);
  if (!result.success) std::fprintf(stderr, "scene: %s\n", result.message.c_str());
  store_mesh_from_weights(result, scene);
  return scene;
}

// An editing scene: n x n grid on [0, 1]^2, small random weights, supported boundary.
inline Scene editing_scene(int n, unsigned seed) {
  PlanTriangulation mesh = plan_grid_triangulation(n, 0, 0, 1, 1, 0.25, seed);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  const double cell = 1.0 / n;
  Eigen::VectorXd w(mesh.V.rows());
  for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = 0.1 * cell * cell * unit(random);
  flip_to_locally_regular(mesh.V, w, mesh.F);
  return scene_from(mesh, w, plan_grid_boundary(n), Eigen::VectorXd::Constant(mesh.V.rows(), cell * cell));
}

// --------------------------------------------------------------------- Fig. 8

// Hexagonal-ring disk (rings 0..R, ring k has 6k vertices), mapped onto the ellipse
// 2x^2 + 4y^2 + xy = 1 where s = 0, interior jittered, Delaunay by flips (w = 0).
inline PlanTriangulation ellipse_mesh(int rings, double jitter, unsigned seed) {
  std::vector<Eigen::Vector2d> points{Eigen::Vector2d::Zero()};
  std::vector<std::vector<int>> ring_index{{0}};
  for (int k = 1; k <= rings; ++k) {
    std::vector<int> ring;
    for (int m = 0; m < 6 * k; ++m) {
      const double angle = 2 * M_PI * m / (6 * k);
      ring.push_back(static_cast<int>(points.size()));
      points.emplace_back(double(k) / rings * std::cos(angle), double(k) / rings * std::sin(angle));
    }
    ring_index.push_back(ring);
  }
  std::vector<Eigen::Vector3i> triangles;
  auto angle_of = [&](int v) { double a = std::atan2(points[v].y(), points[v].x()); return a < 0 ? a + 2 * M_PI : a; };
  for (int k = 1; k <= rings; ++k) {
    const std::vector<int>& inner = ring_index[k - 1];
    const std::vector<int>& outer = ring_index[k];
    if (k == 1) {
      for (size_t m = 0; m < outer.size(); ++m) triangles.emplace_back(0, outer[m], outer[(m + 1) % outer.size()]);
      continue;
    }
    size_t i = 0, j = 0;
    const size_t ni = inner.size(), nj = outer.size();
    while (i < ni || j < nj) {
      const double next_inner = i < ni ? (i + 1 == ni ? 2 * M_PI : angle_of(inner[i + 1])) : 1e9;
      const double next_outer = j < nj ? (j + 1 == nj ? 2 * M_PI : angle_of(outer[j + 1])) : 1e9;
      if (j < nj && (next_outer <= next_inner || i >= ni)) {
        triangles.emplace_back(inner[i % ni], outer[j], outer[(j + 1) % nj]);
        ++j;
      } else {
        triangles.emplace_back(inner[i], outer[j % nj], inner[(i + 1) % ni]);
        ++i;
      }
    }
  }
  // Ellipse x^T A x = 1, A = [[2, 1/2], [1/2, 4]]: x = A^{-1/2} u.
  Eigen::Matrix2d A;
  A << 2, 0.5, 0.5, 4;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(A);
  const Eigen::Matrix2d inverse_root = eigen.operatorInverseSqrt();
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  PlanTriangulation mesh;
  mesh.V.resize(static_cast<Eigen::Index>(points.size()), 2);
  const double h = 1.0 / rings;
  for (size_t v = 0; v < points.size(); ++v) {
    Eigen::Vector2d u = points[v];
    if (u.norm() < 1 - 1e-9) u += jitter * h * test_support::random_point(unit, random);
    mesh.V.row(static_cast<Eigen::Index>(v)) = (inverse_root * u).transpose();
  }
  mesh.F.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t f = 0; f < triangles.size(); ++f) {
    Eigen::Vector3i t = triangles[f];
    const Eigen::Vector2d a = mesh.V.row(t(0)), b = mesh.V.row(t(1)), c = mesh.V.row(t(2));
    if ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x() < 0) std::swap(t(1), t(2));
    mesh.F.row(static_cast<Eigen::Index>(f)) = t.transpose();
  }
  flip_to_locally_regular(mesh.V, Eigen::VectorXd::Zero(mesh.V.rows()), mesh.F);
  return mesh;
}

// The concave arc segment (tests/support/editing_scenes.h) through mesh_from_weights.
inline Scene solved_segment_arc_scene(int n) {
  test_support::EditingScene arc = test_support::segment_arc_scene(n);
  Scene& scene = arc.scene;
  const PlanTriangulation& plan = arc.plan;
  MeshFromWeightsOptions options;
  options.initial_triangles = plan.F;
  const MeshFromWeightsResult mesh = mesh_from_weights(scene, options);
  if (!mesh.success) std::fprintf(stderr, "segment scene: %s\n", mesh.message.c_str());
  store_mesh_from_weights(mesh, scene);
  return std::move(scene);
}

}  // namespace voussoir::bench
