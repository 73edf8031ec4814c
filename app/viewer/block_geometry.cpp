#include "app/viewer/block_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>
#include <utility>

#include "core/stability/block_geometry.h"

namespace voussoir::viewer {

const std::vector<Eigen::Vector3f>& block_palette() {
  // Tableau 10 without its red (red marks supports), plus its light green.
  static const std::vector<Eigen::Vector3f> palette = [] {
    const unsigned hex[] = {0x4e79a7, 0xf28e2b, 0x59a14f, 0xedc948, 0xb07aa1,
                            0x76b7b2, 0xff9da7, 0x9c755f, 0xbab0ac, 0x8cd17d};
    std::vector<Eigen::Vector3f> colors;
    for (unsigned h : hex)
      colors.emplace_back(((h >> 16) & 255) / 255.0f, ((h >> 8) & 255) / 255.0f, (h & 255) / 255.0f);
    return colors;
  }();
  return palette;
}

std::vector<int> color_graph(const std::vector<std::vector<int>>& neighbours, int colors) {
  const int n = static_cast<int>(neighbours.size());
  std::vector<int> order(n), color(n, -1), used(std::max(colors, 1), 0);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return neighbours[a].size() > neighbours[b].size(); });
  for (int node : order) {
    // Conflicts per colour with the neighbours coloured so far.
    std::vector<int> conflicts(used.size(), 0);
    for (int other : neighbours[node])
      if (other >= 0 && other < n && color[other] >= 0) ++conflicts[color[other]];
    int best = 0;
    for (int c = 1; c < static_cast<int>(used.size()); ++c)
      if (std::make_pair(conflicts[c], used[c]) < std::make_pair(conflicts[best], used[best])) best = c;
    color[node] = best;
    ++used[best];
  }
  return color;
}

void solid_volume_centroid(const Eigen::MatrixX3d& points, const Eigen::MatrixX3i& triangles, double& volume,
                           Eigen::Vector3d& centroid) {
  // Signed tetrahedra (reference, a, b, c) about one of the solid's own
  // corners, which keeps the sums well conditioned far from the origin.
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  if (triangles.rows() > 0) reference = points.row(triangles(0, 0)).transpose();
  volume = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int t = 0; t < triangles.rows(); ++t) {
    const Eigen::Vector3d a = points.row(triangles(t, 0)).transpose() - reference;
    const Eigen::Vector3d b = points.row(triangles(t, 1)).transpose() - reference;
    const Eigen::Vector3d c = points.row(triangles(t, 2)).transpose() - reference;
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    moment += v * (a + b + c) / 4.0;
  }
  centroid = volume != 0 ? Eigen::Vector3d(reference + moment / volume) : reference;
}

std::string closed_surface_problem(const std::vector<std::vector<int>>& faces) {
  std::map<std::pair<int, int>, int> directed;  // (from, to) -> uses
  for (const auto& face : faces)
    for (size_t k = 0; k < face.size(); ++k) ++directed[{face[k], face[(k + 1) % face.size()]}];
  if (faces.empty()) return "has no faces";
  for (const auto& [edge, uses] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    const int opposite = back == directed.end() ? 0 : back->second;
    if (uses != 1 || opposite != 1) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "edge %d-%d is used %d time(s) in this direction and %d in the other (a closed, outward "
                    "surface uses each edge once each way)",
                    edge.first, edge.second, uses, opposite);
      return text;
    }
  }
  return "";
}

std::string block_name(int block) {
  char text[32];
  std::snprintf(text, sizeof text, "block_%04d", block + 1);
  return text;
}

namespace {

// Unit normal of a face (zero for a degenerate face).
Eigen::Vector3d face_normal(const Eigen::MatrixX3d& points, const std::vector<int>& face) {
  const Eigen::Vector3d normal = polygon_area_vector(points, face);
  return normal.norm() > 0 ? Eigen::Vector3d(normal.normalized()) : normal;
}

// Triangles for drawing, and the block's outline: its face edges except
// those between two faces within 10 degrees of each other (the diagonals
// that split a non-planar cap or side into triangles), so the drawn edges
// are the block's own.
void triangulate_block(const Eigen::MatrixX3d& points, const BlockAssembly::Block& source, BlockGeometry::Block& block) {
  int num_triangles = 0;
  for (const auto& face : source.faces) num_triangles += std::max<int>(0, static_cast<int>(face.size()) - 2);
  block.triangles.resize(num_triangles, 3);
  int t = 0;
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  std::set<int> corners;
  for (int f = 0; f < static_cast<int>(source.faces.size()); ++f) {
    const auto& face = source.faces[f];
    for (size_t k = 1; k + 1 < face.size(); ++k, ++t) {
      block.triangles.row(t) << face[0], face[k], face[k + 1];
      block.triangle_face.push_back(f);
    }
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
      corners.insert(a);
    }
  }
  const double flat = std::cos(10.0 * 3.14159265358979323846 / 180.0);
  std::set<std::pair<int, int>> edges;
  for (const auto& [edge, faces] : edge_faces)
    if (faces.size() != 2 ||
        face_normal(points, source.faces[faces[0]]).dot(face_normal(points, source.faces[faces[1]])) < flat)
      edges.insert(edge);
  block.edges.resize(static_cast<int>(edges.size()), 2);
  int e = 0;
  for (const auto& [a, b] : edges) block.edges.row(e++) << a, b;
  block.corners.assign(corners.begin(), corners.end());
}

}  // namespace

BlockGeometry build_block_geometry(const BlockAssembly& assembly) {
  BlockGeometry geometry;
  geometry.points = assembly.points;
  const int num_blocks = static_cast<int>(assembly.blocks.size());
  geometry.blocks.resize(num_blocks);
  std::vector<std::set<int>> neighbours(num_blocks);
  for (const auto& interface : assembly.interfaces)
    if (interface.a >= 0 && interface.b >= 0 && interface.a < num_blocks && interface.b < num_blocks &&
        interface.a != interface.b) {
      neighbours[interface.a].insert(interface.b);
      neighbours[interface.b].insert(interface.a);
    }
  double total_volume = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int b = 0; b < num_blocks; ++b) {
    const BlockAssembly::Block& source = assembly.blocks[b];
    BlockGeometry::Block& block = geometry.blocks[b];
    block.faces = source.faces;
    triangulate_block(assembly.points, source, block);
    block.neighbours.assign(neighbours[b].begin(), neighbours[b].end());
    block.support = source.support;
    block.volume = source.volume;
    block.mass = source.mass;
    block.centroid = source.centroid;
    solid_volume_centroid(geometry.points, block.triangles, block.mesh_volume, block.mesh_centroid);
    total_volume += std::abs(block.mesh_volume);
    moment += std::abs(block.mesh_volume) * block.mesh_centroid;
  }
  if (total_volume > 0) {
    geometry.centroid = moment / total_volume;
  } else if (num_blocks > 0) {
    for (const auto& block : geometry.blocks) geometry.centroid += block.mesh_centroid / num_blocks;
  }
  std::vector<std::vector<int>> adjacency(num_blocks);
  for (int b = 0; b < num_blocks; ++b) adjacency[b] = geometry.blocks[b].neighbours;
  geometry.palette_index = color_graph(adjacency, static_cast<int>(block_palette().size()));

  BlockQuantity mass{"mass", Eigen::VectorXd(num_blocks)}, volume{"volume", Eigen::VectorXd(num_blocks)};
  for (int b = 0; b < num_blocks; ++b) {
    mass.values[b] = geometry.blocks[b].mass;
    volume.values[b] = geometry.blocks[b].volume > 0 ? geometry.blocks[b].volume : geometry.blocks[b].mesh_volume;
  }
  geometry.quantities = {std::move(mass), std::move(volume)};
  if (geometry.points.rows() > 0) {
    geometry.lo = geometry.points.colwise().minCoeff().transpose();
    geometry.hi = geometry.points.colwise().maxCoeff().transpose();
  }
  return geometry;
}

Eigen::MatrixX3d exploded_offsets(const BlockGeometry& geometry, double factor) {
  Eigen::MatrixX3d offsets(geometry.num_blocks(), 3);
  for (int b = 0; b < geometry.num_blocks(); ++b)
    offsets.row(b) = factor * (geometry.blocks[b].mesh_centroid - geometry.centroid).transpose();
  return offsets;
}

std::vector<Eigen::Affine3d> block_placements(const BlockGeometry& geometry, double explode,
                                              const std::vector<BlockPose>& poses) {
  const Eigen::MatrixX3d offsets = exploded_offsets(geometry, explode);
  const bool posed = static_cast<int>(poses.size()) == geometry.num_blocks();
  std::vector<Eigen::Affine3d> placements(geometry.blocks.size(), Eigen::Affine3d::Identity());
  for (int b = 0; b < geometry.num_blocks(); ++b) {
    Eigen::Affine3d& placement = placements[b];
    if (posed) {
      const Eigen::Vector3d& rest = geometry.blocks[b].centroid;
      placement = Eigen::Translation3d(rest + poses[b].displacement) * poses[b].rotation.normalized() *
                  Eigen::Translation3d(-rest);
    }
    placement.pretranslate(offsets.row(b).transpose());
  }
  return placements;
}

void add_stand_quantities(const StandAnalysis& stand, BlockGeometry& geometry) {
  const int num_blocks = geometry.num_blocks();
  auto named = [&](const std::string& name) -> BlockQuantity& {
    for (auto& quantity : geometry.quantities)
      if (quantity.name == name) return quantity;
    geometry.quantities.push_back({name, Eigen::VectorXd()});
    return geometry.quantities.back();
  };
  if (stand.stands) {
    BlockQuantity& force = named("interface force");
    force.values = Eigen::VectorXd::Zero(num_blocks);
    for (const auto& interface : stand.interfaces) {
      const double magnitude = interface.resultant.norm();
      for (int b : {interface.a, interface.b})
        if (b >= 0 && b < num_blocks) force.values[b] = std::max(force.values[b], magnitude);
    }
  } else {
    BlockQuantity& failing = named("cannot stand");
    failing.values = Eigen::VectorXd::Zero(num_blocks);
    for (int b : stand.failing_blocks)
      if (b >= 0 && b < num_blocks) failing.values[b] = 1;
  }
}

}  // namespace voussoir::viewer
