#include "core/bestfit/form_diagram_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "core/input_error.h"
#include "core/plan_loops.h"
#include "core/power/constrained_delaunay.h"

namespace voussoir {
namespace {

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double s = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
  return (p - a - s * d).norm();
}

double polygon_distance(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  double best = 1e300;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    best = std::min(best, segment_distance(p, polygon[j], polygon[i]));
  return best;
}

}  // namespace

bool PlanDomain::contains(const Eigen::Vector2d& point) const {
  if (!polygon_contains(outer, point)) return false;
  for (const auto& hole : holes)
    if (polygon_contains(hole, point)) return false;
  return true;
}

double PlanDomain::boundary_distance(const Eigen::Vector2d& point) const {
  double best = polygon_distance(outer, point);
  for (const auto& hole : holes) best = std::min(best, polygon_distance(hole, point));
  return best;
}

std::vector<Eigen::Vector2d> circle_polygon(const Eigen::Vector2d& center, double radius, int sides) {
  std::vector<Eigen::Vector2d> polygon;
  for (int k = 0; k < sides; ++k) {
    const double angle = 2 * M_PI * k / sides;
    polygon.push_back(center + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return polygon;
}

std::vector<std::vector<int>> boundary_loops(const Eigen::MatrixX2d& vertices,
                                             const std::vector<std::vector<int>>& faces) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& face : faces)
    for (size_t k = 0; k < face.size(); ++k) directed[{face[k], face[(k + 1) % face.size()]}]++;
  std::map<int, int> next;
  for (const auto& [edge, count] : directed)
    if (!directed.count({edge.second, edge.first})) next[edge.first] = edge.second;
  std::vector<std::vector<int>> loops;
  while (!next.empty()) {
    std::vector<int> loop;
    int v = next.begin()->first;
    while (next.count(v)) {
      loop.push_back(v);
      const int w = next[v];
      next.erase(v);
      v = w;
    }
    loops.push_back(loop);
  }
  auto length = [&](const std::vector<int>& loop) {
    double total = 0;
    for (size_t k = 0; k < loop.size(); ++k)
      total += (vertices.row(loop[k]) - vertices.row(loop[(k + 1) % loop.size()])).norm();
    return total;
  };
  std::stable_sort(loops.begin(), loops.end(),
                   [&](const std::vector<int>& a, const std::vector<int>& b) { return length(a) > length(b); });
  return loops;
}

FormDiagram rectangle_grid(double x0, double y0, double x1, double y1, int nx, int ny) {
  if (nx < 1 || ny < 1 || !(x1 > x0) || !(y1 > y0))
    throw InputError("rectangle grid", "", "needs x1 > x0, y1 > y0 and at least one cell each way",
                     "give a non-empty rectangle and nx, ny >= 1");
  FormDiagram diagram;
  diagram.vertices.resize((nx + 1) * (ny + 1), 2);
  auto index = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      diagram.vertices.row(index(i, j)) << x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      if ((i + j) % 2 == 0) {
        diagram.faces.push_back({a, b, c});
        diagram.faces.push_back({a, c, d});
      } else {
        diagram.faces.push_back({a, b, d});
        diagram.faces.push_back({b, c, d});
      }
    }
  diagram.boundary_loops = boundary_loops(diagram.vertices, diagram.faces);
  return diagram;
}

namespace {

// The plan samples of a domain: boundary samples (loop after loop, the
// constraints of the triangulation), then the refinement points with their
// rings, then the lattice.
struct DomainSamples {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::vector<int>> boundary_sample_loops;  // outer first, then the holes
  size_t first_lattice = 0;
};

void add_boundary_samples(const std::vector<Eigen::Vector2d>& loop, double spacing, bool split_sides,
                          DomainSamples& samples) {
  std::vector<Eigen::Vector2d>& points = samples.points;
  const size_t first = points.size();
  for (size_t i = 0; i < loop.size(); ++i) {
    const Eigen::Vector2d a = loop[i], b = loop[(i + 1) % loop.size()];
    const int pieces = split_sides ? std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing - 1e-9))) : 1;
    for (int k = 0; k < pieces; ++k) points.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
  }
  samples.boundary_sample_loops.emplace_back();
  for (size_t k = first; k < points.size(); ++k) samples.boundary_sample_loops.back().push_back(static_cast<int>(k));
}

// A tiny deterministic jitter breaks the cocircular quadruples of the lattice
// and of the rings.
Eigen::Vector2d jittered(double x, double y, double spacing) {
  return Eigen::Vector2d(x + 1e-7 * spacing * std::sin(12.9898 * x + 78.233 * y),
                         y + 1e-7 * spacing * std::cos(39.3468 * x + 11.135 * y));
}

// Graded rings around the refinement points; the lattice keeps clear of each
// point's last ring by clearance[k] around centres[k].
void add_refinement_rings(const PlanDomain& domain, double spacing, const DomainRefinement& refinement,
                          DomainSamples& samples, std::vector<Eigen::Vector2d>& centres,
                          std::vector<double>& clearance) {
  std::vector<Eigen::Vector2d>& points = samples.points;
  const size_t first_refined = points.size();
  const bool graded = refinement.finest_ratio > 0 && refinement.finest_ratio < 1 && refinement.radius > 0;
  const double finest = graded ? refinement.finest_ratio * spacing : spacing;
  const double outer = graded ? refinement.radius * spacing : 0;
  auto free_of_refined = [&](const Eigen::Vector2d& p, double distance) {
    for (size_t k = first_refined; k < points.size(); ++k)
      if ((points[k] - p).norm() < distance) return false;
    return true;
  };
  for (const Eigen::Vector2d& centre : refinement.points) {
    if (!domain.contains(centre) || !free_of_refined(centre, 0.5 * finest)) continue;
    points.push_back(centre);
    double radius = finest, last = 0;
    for (int ring = 0; graded && radius < outer + 1e-9 * spacing; ++ring) {
      const double local = finest + (spacing - finest) * radius / outer;
      const int count = std::max(6, static_cast<int>(std::lround(2 * M_PI * radius / local)));
      for (int j = 0; j < count; ++j) {
        const double angle = 2 * M_PI * (j + 0.5 * (ring % 2)) / count;
        const Eigen::Vector2d p =
            jittered(centre.x() + radius * std::cos(angle), centre.y() + radius * std::sin(angle), spacing);
        if (domain.contains(p) && domain.boundary_distance(p) > 0.6 * local && free_of_refined(p, 0.5 * local))
          points.push_back(p);
      }
      last = radius;
      radius += finest + (spacing - finest) * (radius + 0.5 * local) / outer;
    }
    centres.push_back(centre);
    clearance.push_back(last + 0.7 * spacing);
  }
}

// A triangular lattice of rows `spacing` apart, clear of the boundary and of
// the refined disks.
void add_lattice(const PlanDomain& domain, double spacing, const std::vector<Eigen::Vector2d>& centres,
                 const std::vector<double>& clearance, DomainSamples& samples) {
  samples.first_lattice = samples.points.size();
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& p : domain.outer) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double row_height = spacing * std::sqrt(3.0) / 2;
  int row = 0;
  for (double y = lo.y() + row_height / 2; y < hi.y(); y += row_height, ++row)
    for (double x = lo.x() + (row % 2 ? spacing / 2 : 0); x < hi.x(); x += spacing) {
      const Eigen::Vector2d p = jittered(x, y, spacing);
      bool refined = false;
      for (size_t k = 0; k < centres.size() && !refined; ++k) refined = (p - centres[k]).norm() < clearance[k];
      if (!refined && domain.contains(p) && domain.boundary_distance(p) > 0.6 * spacing) samples.points.push_back(p);
    }
}

// Exact predicates (CGAL), so cocircular boundary samples and lattice rows
// triangulate whatever their rounding; the boundary samples are constraints,
// so every triangle lies inside the domain, also at concave corners.
std::vector<std::array<int, 3>> triangulate_samples(const DomainSamples& samples) {
  const std::vector<Eigen::Vector2d>& points = samples.points;
  Eigen::MatrixX2d plan(static_cast<Eigen::Index>(points.size()), 2);
  for (size_t v = 0; v < points.size(); ++v) plan.row(static_cast<Eigen::Index>(v)) = points[v].transpose();
  const std::vector<std::vector<int>> hole_sample_loops(samples.boundary_sample_loops.begin() + 1,
                                                        samples.boundary_sample_loops.end());
  const ConstrainedDelaunayResult triangulation =
      constrained_delaunay(plan, samples.boundary_sample_loops.front(), hole_sample_loops);
  if (!triangulation.success)
    throw InputError("bestfit.domain", "", "cannot be triangulated: " + triangulation.message,
                     "give simple outer and hole polygons that do not touch each other");
  std::vector<std::array<int, 3>> inside;
  inside.reserve(static_cast<size_t>(triangulation.triangles.rows()));
  for (Eigen::Index t = 0; t < triangulation.triangles.rows(); ++t)
    inside.push_back({triangulation.triangles(t, 0), triangulation.triangles(t, 1), triangulation.triangles(t, 2)});
  return inside;
}

// One Laplacian smoothing pass of the lattice vertices (boundary samples,
// refinement points and their rings stay): evens out the slivers where the
// lattice meets the boundary samples.
void smooth_lattice(const PlanDomain& domain, double spacing, const std::vector<std::array<int, 3>>& triangles,
                    DomainSamples& samples) {
  std::vector<Eigen::Vector2d>& points = samples.points;
  std::vector<Eigen::Vector2d> sum(points.size(), Eigen::Vector2d::Zero());
  std::vector<int> neighbours(points.size(), 0);
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      sum[t[k]] += points[t[(k + 1) % 3]] + points[t[(k + 2) % 3]];
      neighbours[t[k]] += 2;  // each neighbour is seen from its two triangles
    }
  for (size_t v = samples.first_lattice; v < points.size(); ++v) {
    if (neighbours[v] == 0) continue;
    const Eigen::Vector2d moved = sum[v] / neighbours[v];
    if (domain.contains(moved) && domain.boundary_distance(moved) > 0.3 * spacing) points[v] = moved;
  }
}

// The diagram of the used samples, numbered in the order the triangles use them.
FormDiagram compact_diagram(const std::vector<Eigen::Vector2d>& points, const std::vector<std::array<int, 3>>& kept) {
  FormDiagram diagram;
  std::vector<int> new_index(points.size(), -1);
  int count = 0;
  for (const auto& t : kept)
    for (int v : t)
      if (new_index[v] < 0) new_index[v] = count++;
  if (kept.empty())
    throw InputError("bestfit.domain", "", "the triangulation is empty", "use a smaller spacing or a larger domain");
  diagram.vertices.resize(count, 2);
  for (size_t v = 0; v < points.size(); ++v)
    if (new_index[v] >= 0) diagram.vertices.row(new_index[v]) = points[v].transpose();
  for (const auto& t : kept) diagram.faces.push_back({new_index[t[0]], new_index[t[1]], new_index[t[2]]});
  diagram.boundary_loops = boundary_loops(diagram.vertices, diagram.faces);
  return diagram;
}

}  // namespace

FormDiagram triangulate_domain(const PlanDomain& domain, double spacing, const DomainRefinement& refinement) {
  if (domain.outer.size() < 3 || !(spacing > 0))
    throw InputError("bestfit.domain", "", "needs a polygon of at least 3 corners and a spacing > 0",
                     "give \"outer\": [[x, y], ...] and \"spacing\" > 0");
  DomainSamples samples;
  add_boundary_samples(domain.outer, spacing, refinement.split_boundary_sides, samples);
  for (const auto& hole : domain.holes) add_boundary_samples(hole, spacing, refinement.split_boundary_sides, samples);
  std::vector<Eigen::Vector2d> centres;
  std::vector<double> clearance;
  add_refinement_rings(domain, spacing, refinement, samples, centres, clearance);
  add_lattice(domain, spacing, centres, clearance, samples);
  std::vector<std::array<int, 3>> kept = triangulate_samples(samples);
  for (int pass = 0; pass < refinement.smoothing_passes; ++pass) {
    smooth_lattice(domain, spacing, kept, samples);
    kept = triangulate_samples(samples);
  }
  return compact_diagram(samples.points, kept);
}

}  // namespace voussoir
