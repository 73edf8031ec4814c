#include "core/stability/block_assembly_checks.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <numeric>

#include "core/blocks/polygon_triangulation.h"
#include "core/input_error.h"
#include "core/stability/block_geometry.h"

namespace voussoir {
namespace {

std::string block_name(int b) { return "blocks.blocks[" + std::to_string(b) + "]"; }

using Triangle = std::array<Eigen::Vector3d, 3>;

// A block's surface as triangles (ear clipping, core/blocks/polygon_triangulation.h),
// and the points tested against its neighbours: the triangles' corners, each
// once, and their centres (not the centroid, which lies outside a non-convex
// block).
struct BlockSurface {
  std::vector<Triangle> triangles;
  std::vector<Eigen::Vector3d> probes;
};

BlockSurface block_surface(const BlockAssembly& assembly, int b) {
  BlockSurface surface;
  std::vector<int> corners;
  for (const auto& face : assembly.blocks[b].faces)
    for (const auto& t : triangulate_polygon(assembly.points, face)) {
      surface.triangles.push_back({assembly.points.row(t[0]).transpose(), assembly.points.row(t[1]).transpose(),
                                   assembly.points.row(t[2]).transpose()});
      corners.insert(corners.end(), {t[0], t[1], t[2]});
    }
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  for (int p : corners) surface.probes.push_back(assembly.points.row(p).transpose());
  for (const Triangle& t : surface.triangles) surface.probes.push_back((t[0] + t[1] + t[2]) / 3);
  return surface;
}

// Distance from p to triangle abc (closest point by region, Ericson 2005 Sec. 5.1.5).
double point_triangle_distance(const Eigen::Vector3d& p, const Triangle& t) {
  const Eigen::Vector3d &a = t[0], &b = t[1], &c = t[2];
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denominator = 1 / (va + vb + vc);
  return (p - (a + ab * (vb * denominator) + ac * (vc * denominator))).norm();
}

// Does the ray p + s d (s > 0) cross triangle t (Moller-Trumbore)?
bool ray_crosses(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Triangle& t) {
  const Eigen::Vector3d e1 = t[1] - t[0], e2 = t[2] - t[0], h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-300) return false;
  const Eigen::Vector3d s = p - t[0];
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return false;
  return e2.dot(q) / det > 0;
}

// How deep p lies inside a closed block, which need not be convex (a
// shell's blocks are curved): its distance to the surface when a ray from p
// crosses the surface an odd number of times, else -infinity (outside: only
// the depth of inside points is compared with the tolerance).
double depth_inside(const std::vector<Triangle>& triangles, const Eigen::Vector3d& p) {
  // An irrational direction, so that the ray meets no edge or corner exactly.
  const Eigen::Vector3d direction = Eigen::Vector3d(0.5773502691896258, 0.4082482904638630, 0.7071067811865476);
  int crossings = 0;
  for (const Triangle& t : triangles) crossings += ray_crosses(p, direction, t);
  if (crossings % 2 == 0) return -std::numeric_limits<double>::infinity();
  double distance = std::numeric_limits<double>::infinity();
  for (const Triangle& t : triangles) distance = std::min(distance, point_triangle_distance(p, t));
  return distance;
}

void check_overlaps(const BlockAssembly& assembly, const std::string& source, double tolerance) {
  const int count = static_cast<int>(assembly.blocks.size());
  std::vector<Eigen::Matrix<double, 3, 2>> boxes(count);
  std::vector<double> sizes(count);
  for (int b = 0; b < count; ++b) {
    boxes[b] = block_bounds(assembly, b);
    sizes[b] = (boxes[b].col(1) - boxes[b].col(0)).minCoeff();
  }
  // Sweep along x: only blocks whose boxes overlap are compared.
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return boxes[i](0, 0) < boxes[j](0, 0); });
  // Each block's surface, triangulated once on first use.
  std::vector<BlockSurface> surfaces(count);
  std::vector<bool> triangulated(count, false);
  auto surface_of = [&](int b) -> const BlockSurface& {
    if (!triangulated[b]) surfaces[b] = block_surface(assembly, b);
    triangulated[b] = true;
    return surfaces[b];
  };
  for (int i = 0; i < count; ++i) {
    const int a = order[i];
    for (int j = i + 1; j < count && boxes[order[j]](0, 0) < boxes[a](0, 1); ++j) {
      const int b = order[j];
      const double tol = tolerance * std::min(sizes[a], sizes[b]);
      if (((boxes[a].col(1) - boxes[b].col(0)).array() <= tol).any() ||
          ((boxes[b].col(1) - boxes[a].col(0)).array() <= tol).any())
        continue;
      for (auto [inner, outer] : {std::pair{a, b}, std::pair{b, a}}) {
        const std::vector<Triangle>& surface = surface_of(outer).triangles;
        double deepest = -std::numeric_limits<double>::infinity();
        const Eigen::Matrix<double, 3, 2>& box = boxes[outer];
        for (const Eigen::Vector3d& p : surface_of(inner).probes) {
          // Outside the outer block's box by more than tol: more than tol from the block, and outside it.
          if (((p - box.col(0)).array() < -tol).any() || ((p - box.col(1)).array() > tol).any()) continue;
          deepest = std::max(deepest, depth_inside(surface, p));
        }
        if (deepest > tol)
          throw InputError(source, block_name(inner) + " and " + block_name(outer),
                           "overlap: a point of block " + std::to_string(inner) + " lies " + std::to_string(deepest) +
                               " inside block " + std::to_string(outer),
                           "rebuild the blocks so that neighbours only touch on their interfaces");
      }
    }
  }
}

}  // namespace

void check_block_assembly(const BlockAssembly& assembly, const std::string& source, double overlap_tolerance) {
  const int count = static_cast<int>(assembly.blocks.size());
  if (count == 0)
    throw InputError(source, "blocks", "the scene has no blocks", "run `voussoir blocks` first to cut the blocks");
  bool any_support = false;
  for (int b = 0; b < count; ++b) {
    const auto& block = assembly.blocks[b];
    any_support = any_support || block.support;
    if (!block.support && !(block.mass > 0))
      throw InputError(source, block_name(b) + ".mass", "is " + std::to_string(block.mass) + " for a free block",
                       "give every free block its mass (density x volume), > 0");
  }
  if (!any_support)
    throw InputError(source, "blocks.blocks", "no block is a support: nothing holds the assembly",
                     "set \"support\": true on the blocks that rest on the ground");
  std::vector<int> contacts(count, 0);
  for (size_t k = 0; k < assembly.interfaces.size(); ++k) {
    const auto& interface = assembly.interfaces[k];
    const std::string element = "blocks.interfaces[" + std::to_string(k) + "]";
    if (interface.a == interface.b)
      throw InputError(source, element, "joins block " + std::to_string(interface.a) + " to itself",
                       "remove it");
    const Eigen::Vector3d area = polygon_area_vector(assembly.points, interface.polygon);
    if (!(area.norm() > 0))
      throw InputError(source, element + ".polygon", "has no area", "remove the interface or list its corners");
    ++contacts[interface.a];
    ++contacts[interface.b];
  }
  for (int b = 0; b < count; ++b)
    if (!assembly.blocks[b].support && contacts[b] == 0)
      throw InputError(source, block_name(b),
                       "is a free block that touches nothing (no interface lists it): it would fall",
                       "add its interfaces, mark it as a support, or remove it");
  check_overlaps(assembly, source, overlap_tolerance);
}

}  // namespace voussoir
