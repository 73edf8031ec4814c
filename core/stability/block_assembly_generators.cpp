#include "core/stability/block_assembly_generators.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "core/stability/block_geometry.h"

namespace voussoir {
namespace {

int add_point(BlockAssembly& assembly, const Eigen::Vector3d& p) {
  const Eigen::Index row = assembly.points.rows();
  assembly.points.conservativeResize(row + 1, 3);
  assembly.points.row(row) = p.transpose();
  return static_cast<int>(row);
}

// A hexahedron from two quads: corners[0..3] one end, corners[4..7] the other
// (corner i + 4 opposite corner i). Faces are reversed when they come out
// inward; volume, mass and centroid are the polyhedron's.
int add_hexahedron(BlockAssembly& assembly, const std::array<int, 8>& c, bool support, double density) {
  BlockAssembly::Block block;
  block.faces = {{c[0], c[3], c[2], c[1]}, {c[4], c[5], c[6], c[7]}, {c[0], c[1], c[5], c[4]},
                 {c[1], c[2], c[6], c[5]}, {c[2], c[3], c[7], c[6]}, {c[3], c[0], c[4], c[7]}};
  polyhedron_volume_centroid(assembly.points, block.faces, block.volume, block.centroid);
  if (block.volume < 0) {
    for (auto& face : block.faces) std::reverse(face.begin(), face.end());
    block.volume = -block.volume;
  }
  block.support = support;
  block.mass = density * block.volume;
  assembly.blocks.push_back(std::move(block));
  return static_cast<int>(assembly.blocks.size()) - 1;
}

// A box of sizes `size` about `center`, turned by `rotation`.
int add_box(BlockAssembly& assembly, const Eigen::Vector3d& center, const Eigen::Vector3d& size,
            const Eigen::Matrix3d& rotation, bool support, double density) {
  std::array<int, 8> corners;
  const Eigen::Vector3d h = size / 2;
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  for (int k = 0; k < 8; ++k)
    corners[k] = add_point(assembly, center + rotation * Eigen::Vector3d(sx[k % 4] * h.x(), sy[k % 4] * h.y(),
                                                                         k < 4 ? -h.z() : h.z()));
  return add_hexahedron(assembly, corners, support, density);
}

// Stores the interface with a < b and its polygon counter-clockwise seen
// from b (normal from a into b).
void add_interface(BlockAssembly& assembly, int a, int b, std::vector<int> polygon) {
  if (a > b) std::swap(a, b);
  const Eigen::Vector3d towards_b = assembly.blocks[b].centroid - assembly.blocks[a].centroid;
  if (polygon_area_vector(assembly.points, polygon).dot(towards_b) < 0) std::reverse(polygon.begin(), polygon.end());
  assembly.interfaces.push_back({a, b, std::move(polygon)});
}

// Exact volume and centroid of the annular sector [theta0, theta1] x
// [r_in, r_out] in the x-z plane, extruded over [y0, y1].
void set_annular_sector(BlockAssembly::Block& block, double theta0, double theta1, double r_in, double r_out,
                        double y0, double y1, double density) {
  const double half = (theta1 - theta0) / 2, mid = (theta0 + theta1) / 2;
  const double area = half * (r_out * r_out - r_in * r_in);
  const double rho = 2.0 * std::sin(half) / (3.0 * half) * (std::pow(r_out, 3) - std::pow(r_in, 3)) /
                     (r_out * r_out - r_in * r_in);
  block.volume = area * (y1 - y0);
  block.mass = density * block.volume;
  block.centroid = Eigen::Vector3d(rho * std::cos(mid), (y0 + y1) / 2, rho * std::sin(mid));
}

Eigen::Vector3d polar(double r, double theta, double y) { return {r * std::cos(theta), y, r * std::sin(theta)}; }

}  // namespace

BlockAssembly box_on_support(double sx, double sy, double sz, double density) {
  BlockAssembly assembly;
  assembly.density = density;
  assembly.thickness = sz;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const int support = add_box(assembly, {0, 0, -sz / 2}, {2 * sx, 2 * sy, sz}, I, true, density);
  const int box = add_box(assembly, {0, 0, sz / 2}, {sx, sy, sz}, I, false, density);
  add_interface(assembly, support, box, assembly.blocks[box].faces[0]);
  return assembly;
}

BlockAssembly stack_on_slope(double slope, int count, double sx, double sy, double sz, double density) {
  BlockAssembly assembly;
  assembly.density = density;
  assembly.thickness = sz;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(slope, Eigen::Vector3d::UnitY()).toRotationMatrix();
  add_box(assembly, R * Eigen::Vector3d(0, 0, -sz), {3 * sx, 2 * sy, 2 * sz}, R, true, density);
  // Levels of four shared corners; block k sits between levels k and k + 1.
  std::vector<std::array<int, 4>> levels(count + 1);
  const double cx[4] = {-1, 1, 1, -1}, cy[4] = {-1, -1, 1, 1};
  for (int level = 0; level <= count; ++level)
    for (int k = 0; k < 4; ++k)
      levels[level][k] = add_point(assembly, R * Eigen::Vector3d(cx[k] * sx / 2, cy[k] * sy / 2, level * sz));
  for (int k = 0; k < count; ++k) {
    std::array<int, 8> corners;
    for (int c = 0; c < 4; ++c) corners[c] = levels[k][c], corners[c + 4] = levels[k + 1][c];
    const int block = add_hexahedron(assembly, corners, false, density);
    add_interface(assembly, block - 1, block, {levels[k].begin(), levels[k].end()});
  }
  return assembly;
}

BlockAssembly overhanging_stack(int count, double shift, double length, double height, double depth,
                                double density) {
  BlockAssembly assembly;
  assembly.density = density;
  assembly.thickness = height;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  add_box(assembly, {0, 0, -height / 2}, {3 * length, 2 * depth, height}, I, true, density);
  for (int k = 1; k <= count; ++k) {
    const int block =
        add_box(assembly, {(k - 1) * shift, 0, (k - 0.5) * height}, {length, depth, height}, I, false, density);
    if (k == 1) {
      add_interface(assembly, 0, block, assembly.blocks[block].faces[0]);
      continue;
    }
    // The overlap of block k's bottom with block k - 1's top.
    const double x0 = (k - 1) * shift - length / 2, x1 = (k - 2) * shift + length / 2, z = (k - 1) * height;
    if (x1 <= x0) continue;
    std::vector<int> polygon;
    for (const auto& xy : {std::pair{x0, -depth / 2}, {x1, -depth / 2}, {x1, depth / 2}, {x0, depth / 2}})
      polygon.push_back(add_point(assembly, {xy.first, xy.second, z}));
    add_interface(assembly, block - 1, block, polygon);
  }
  return assembly;
}

BlockAssembly flat_lintel(int count, double span, double thickness, double depth, double density) {
  BlockAssembly assembly;
  assembly.density = density;
  assembly.thickness = thickness;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const double length = span / count;
  const Eigen::Vector3d end(thickness, depth, thickness);
  const int left = add_box(assembly, {-(span + thickness) / 2, 0, 0}, end, I, true, density);
  const int right = add_box(assembly, {(span + thickness) / 2, 0, 0}, end, I, true, density);
  int previous = left;
  for (int k = 0; k < count; ++k) {
    const int block = add_box(assembly, {-span / 2 + (k + 0.5) * length, 0, 0}, {length, depth, thickness}, I,
                              false, density);
    // faces[5] is the box's -x side, faces[3] its +x side (add_hexahedron).
    add_interface(assembly, previous, block, assembly.blocks[block].faces[5]);
    previous = block;
  }
  add_interface(assembly, previous, right, assembly.blocks[previous].faces[3]);
  return assembly;
}

BlockAssembly semicircular_arch(int voussoirs, double thickness_over_radius, double radius, double depth,
                                double density) {
  return staggered_barrel_vault(1, voussoirs, thickness_over_radius, radius, depth, density);
}

BlockAssembly staggered_barrel_vault(int rings, int voussoirs, double thickness_over_radius, double radius,
                                     double ring_depth, double density) {
  BlockAssembly assembly;
  assembly.density = density;
  const double t = thickness_over_radius * radius, r_in = radius - t / 2, r_out = radius + t / 2;
  assembly.thickness = t;
  assembly.pattern = rings > 1 ? "staggered" : "quads";
  const double y_end = rings * ring_depth;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const int right = add_box(assembly, {radius, y_end / 2, -t / 2}, {t, y_end, t}, I, true, density);
  const int left = add_box(assembly, {-radius, y_end / 2, -t / 2}, {t, y_end, t}, I, true, density);
  // Joint angles are multiples of pi / (2 n); points are shared by key
  // (plane, angle step, outer?).
  const int steps = 2 * voussoirs;
  std::map<std::tuple<int, int, int>, int> shared;
  auto point = [&](int plane, int m, int outer) {
    auto [it, fresh] = shared.try_emplace({plane, m, outer}, -1);
    if (fresh) it->second = add_point(assembly, polar(outer ? r_out : r_in, M_PI * m / steps, plane * ring_depth));
    return it->second;
  };
  auto joint = [&](int plane, int m) {
    return std::vector<int>{point(plane, m, 0), point(plane, m, 1), point(plane + 1, m, 1), point(plane + 1, m, 0)};
  };
  std::vector<std::vector<std::pair<int, int>>> spans(rings);  // (first step, block) per ring
  for (int r = 0; r < rings; ++r) {
    std::vector<int> joints;
    if (r % 2 == 0)
      for (int k = 0; k <= voussoirs; ++k) joints.push_back(2 * k);
    else {
      joints.push_back(0);
      for (int k = 0; k < voussoirs; ++k) joints.push_back(2 * k + 1);
      joints.push_back(steps);
    }
    for (size_t k = 0; k + 1 < joints.size(); ++k) {
      const std::vector<int> j0 = joint(r, joints[k]), j1 = joint(r, joints[k + 1]);
      const int block =
          add_hexahedron(assembly, {j0[0], j0[1], j0[2], j0[3], j1[0], j1[1], j1[2], j1[3]}, false, density);
      set_annular_sector(assembly.blocks[block], M_PI * joints[k] / steps, M_PI * joints[k + 1] / steps, r_in,
                         r_out, r * ring_depth, (r + 1) * ring_depth, density);
      spans[r].push_back({joints[k], block});
      if (k == 0) add_interface(assembly, right, block, j0);
      if (k > 0) add_interface(assembly, block - 1, block, j0);
      if (k + 2 == joints.size()) add_interface(assembly, left, block, j1);
    }
    spans[r].push_back({steps, -1});
  }
  // Ring r meets ring r + 1 on the plane y = (r + 1) ring_depth.
  for (int r = 0; r + 1 < rings; ++r)
    for (size_t i = 0; i + 1 < spans[r].size(); ++i)
      for (size_t j = 0; j + 1 < spans[r + 1].size(); ++j) {
        const int m0 = std::max(spans[r][i].first, spans[r + 1][j].first);
        const int m1 = std::min(spans[r][i + 1].first, spans[r + 1][j + 1].first);
        if (m1 <= m0) continue;
        add_interface(assembly, spans[r][i].second, spans[r + 1][j].second,
                      {point(r + 1, m0, 0), point(r + 1, m0, 1), point(r + 1, m1, 1), point(r + 1, m1, 0)});
      }
  return assembly;
}

}  // namespace voussoir
