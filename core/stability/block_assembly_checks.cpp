#include "core/stability/block_assembly_checks.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/input_error.h"
#include "core/stability/block_geometry.h"

namespace voussoir {
namespace {

std::string block_name(int b) { return "blocks.blocks[" + std::to_string(b) + "]"; }

// Face planes (unit normal, offset) of a block: inside where n.x < offset.
std::vector<std::pair<Eigen::Vector3d, double>> face_planes(const BlockAssembly& assembly, int b) {
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
  for (const auto& face : assembly.blocks[b].faces) {
    const Eigen::Vector3d n = polygon_area_vector(assembly.points, face);
    if (n.norm() == 0) continue;
    const Eigen::Vector3d unit = n.normalized();
    planes.push_back({unit, unit.dot(assembly.points.row(face[0]).transpose())});
  }
  return planes;
}

// How deep p lies inside every plane (negative when outside one).
double depth_inside(const std::vector<std::pair<Eigen::Vector3d, double>>& planes, const Eigen::Vector3d& p) {
  double depth = std::numeric_limits<double>::infinity();
  for (const auto& [n, offset] : planes) depth = std::min(depth, offset - n.dot(p));
  return depth;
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
  for (int i = 0; i < count; ++i) {
    const int a = order[i];
    for (int j = i + 1; j < count && boxes[order[j]](0, 0) < boxes[a](0, 1); ++j) {
      const int b = order[j];
      const double tol = tolerance * std::min(sizes[a], sizes[b]);
      if (((boxes[a].col(1) - boxes[b].col(0)).array() <= tol).any() ||
          ((boxes[b].col(1) - boxes[a].col(0)).array() <= tol).any())
        continue;
      for (auto [inner, outer] : {std::pair{a, b}, std::pair{b, a}}) {
        const auto planes = face_planes(assembly, outer);
        double deepest = depth_inside(planes, assembly.blocks[inner].centroid);
        for (const auto& face : assembly.blocks[inner].faces)
          for (int p : face) deepest = std::max(deepest, depth_inside(planes, assembly.points.row(p).transpose()));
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
