#include "app/viewer/block_view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "app/viewer/color_map.h"
#include "core/stability/block_geometry.h"

namespace voussoir::viewer {

const char* const kNoBlocksMessage =
    "No blocks in this scene yet.\n"
    "Cut the surface into stone blocks with\n"
    "  voussoir blocks SCENE.json -o BLOCKS.json\n"
    "and open the result to see them here.";

namespace {

const glm::vec4 kBlockEdge{0.18f, 0.18f, 0.20f, 1.0f};
const glm::vec4 kSupportEdge{0.84f, 0.19f, 0.15f, 1.0f};
const glm::vec4 kHighlight{1.0f, 0.12f, 0.55f, 1.0f};
const glm::vec4 kMissing{0.6f, 0.6f, 0.6f, 1.0f};
const glm::vec4 kForce{0.10f, 0.25f, 0.75f, 1.0f};

using Placements = std::vector<Eigen::Affine3d>;

glm::vec3 point_of(const BlockGeometry& blocks, int p, const Placements& placements, int b) {
  const Eigen::Vector3d placed = placements[b] * blocks.points.row(p).transpose();
  return {float(placed.x()), float(placed.y()), float(placed.z())};
}

const BlockQuantity* find_quantity(const BlockGeometry& blocks, const std::string& name) {
  for (const auto& quantity : blocks.quantities)
    if (quantity.name == name && quantity.values.size() == blocks.num_blocks()) return &quantity;
  return nullptr;
}

// Block b's solid: every face gets its own corners (flat shading per face).
void append_block_solid(const BlockGeometry& blocks, int b, const Placements& offsets, glm::vec4 color,
                        std::vector<glm::vec3>& positions, std::vector<glm::uvec3>& triangles,
                        std::vector<glm::vec4>& colors) {
  for (const auto& face : blocks.blocks[b].faces) {
    const unsigned base = unsigned(positions.size());
    for (int p : face) positions.push_back(point_of(blocks, p, offsets, b));
    for (size_t k = 1; k + 1 < face.size(); ++k) triangles.push_back({base, base + unsigned(k), base + unsigned(k + 1)});
  }
  colors.resize(positions.size(), color);
}

// Block b's polygon edges over its own copy of its corners.
void append_block_edges(const BlockGeometry& blocks, int b, const Placements& offsets,
                        std::vector<glm::vec3>& nodes, std::vector<glm::ivec2>& edges) {
  const auto& block = blocks.blocks[b];
  std::map<int, int> node_of;
  for (int p : block.corners) {
    node_of[p] = int(nodes.size());
    nodes.push_back(point_of(blocks, p, offsets, b));
  }
  for (int e = 0; e < block.edges.rows(); ++e) edges.push_back({node_of[block.edges(e, 0)], node_of[block.edges(e, 1)]});
}

// The `stand` result's interface resultants: a segment from each centre of
// pressure along the force on block b, the largest a block's size long.
void add_interface_forces(const SceneGeometry& geometry, const Placements& placements, float pixel_scale,
                          ViewContents& view) {
  const BlockGeometry& blocks = geometry.blocks;
  double largest = 0;
  for (const auto& interface : geometry.stand->interfaces) largest = std::max(largest, interface.resultant.norm());
  if (!(largest > 0)) return;
  const Eigen::Vector3d extent = blocks.hi - blocks.lo;
  const double block_size = std::cbrt(std::max(extent.prod(), 1e-300) / std::max(blocks.num_blocks(), 1));
  const double scale = std::min(block_size, 0.5 * extent.maxCoeff()) / largest;
  std::vector<glm::vec3> nodes;
  std::vector<glm::ivec2> edges;
  std::vector<glm::vec4> colors;
  for (const auto& interface : geometry.stand->interfaces) {
    if (interface.b < 0 || interface.b >= blocks.num_blocks()) continue;
    const Eigen::Vector3d from = placements[interface.b] * interface.point;
    const Eigen::Vector3d to = from + scale * interface.resultant;
    nodes.push_back({float(from.x()), float(from.y()), float(from.z())});
    nodes.push_back({float(to.x()), float(to.y()), float(to.z())});
    edges.push_back({int(nodes.size()) - 2, int(nodes.size()) - 1});
    const Rgb rgb = viridis(interface.resultant.norm() / largest);
    colors.push_back({rgb[0], rgb[1], rgb[2], 1.0f});
  }
  view.register_curve_network("interface forces", std::move(nodes), std::move(edges))
      .set_uniform(kForce, 2.0f * pixel_scale)
      .add_edge_color_quantity(std::move(colors));
}

}  // namespace

glm::vec4 block_color(const SceneGeometry& geometry, const DisplayOptions& options, int block) {
  const BlockGeometry& blocks = geometry.blocks;
  if (options.block_coloring == BlockColoring::Quantity) {
    const BlockQuantity* quantity = find_quantity(blocks, options.block_quantity);
    if (!quantity) return kMissing;
    const Rgb rgb = viridis(range_of(quantity->values).normalise(quantity->values[block]));
    return {rgb[0], rgb[1], rgb[2], 1.0f};
  }
  const auto& palette = block_palette();
  const Eigen::Vector3f c = palette[blocks.palette_index[block] % palette.size()];
  return {c.x(), c.y(), c.z(), 1.0f};
}

void build_blocks_view(const SceneGeometry& geometry, const DisplayOptions& options, ViewContents& view) {
  view.kind = ViewKind::Blocks;
  view.title = "Blocks";
  const BlockGeometry& blocks = geometry.blocks;
  if (blocks.empty()) {
    view.empty_message = kNoBlocksMessage;
    return;
  }
  const Placements offsets = block_placements(blocks, options.block_explode, options.block_poses);
  std::vector<glm::vec3> positions, nodes, support_nodes;
  std::vector<glm::uvec3> triangles;
  std::vector<glm::vec4> colors;
  std::vector<glm::ivec2> edges, support_edges;
  int supports = 0;
  for (int b = 0; b < blocks.num_blocks(); ++b) {
    append_block_solid(blocks, b, offsets, block_color(geometry, options, b), positions, triangles, colors);
    append_block_edges(blocks, b, offsets, nodes, edges);
    if (blocks.blocks[b].support) {
      append_block_edges(blocks, b, offsets, support_nodes, support_edges);
      ++supports;
    }
  }
  view.lo = view.hi = positions.empty() ? glm::vec3(0) : positions[0];
  for (const glm::vec3& p : positions) {
    view.lo = glm::min(view.lo, p);
    view.hi = glm::max(view.hi, p);
  }
  view.register_surface_mesh("blocks", std::move(positions), std::move(triangles))
      .add_vertex_color_quantity(std::move(colors));
  const float px = options.pixel_scale;
  if (options.show_block_edges) {
    CurveNetwork& network = view.register_curve_network("block edges", std::move(nodes), std::move(edges));
    network.set_uniform(kBlockEdge, 1.2f * px);
    double sum = 0;
    for (const auto& e : network.edges) sum += glm::length(network.nodes[e.x] - network.nodes[e.y]);
    view.typical_edge_length = network.edges.empty() ? 0.f : float(sum / network.edges.size());
    network.hide_below_edge_pixels = 9;  // dense assemblies: the faces say enough until zoomed in
  }
  if (!support_edges.empty())
    view.register_curve_network("support blocks", std::move(support_nodes), std::move(support_edges))
        .set_uniform(kSupportEdge, 2.5f * px);
  if (options.show_interface_forces && options.block_poses.empty() && geometry.stand && geometry.stand->stands)
    add_interface_forces(geometry, offsets, px, view);
  if (geometry.stand && geometry.stand->load_block >= 0 && geometry.stand->load_block < blocks.num_blocks()) {
    // The point load: an arrow 15 % of the assembly's extent long, pointing onto the block's centroid.
    const int b = geometry.stand->load_block;
    const Eigen::Vector3d at = offsets[b] * blocks.blocks[b].centroid;
    const Eigen::Vector3d extent = blocks.hi - blocks.lo;
    const double length = 0.15 * extent.maxCoeff();
    const Eigen::Vector3d down = geometry.stand->load.norm() > 0 ? geometry.stand->load.normalized() : Eigen::Vector3d(0, 0, -1);
    const Eigen::Vector3d tail = at - length * down;
    std::vector<glm::vec3> arrow{{float(tail.x()), float(tail.y()), float(tail.z())},
                                 {float(at.x()), float(at.y()), float(at.z())}};
    view.register_curve_network("point load", std::move(arrow), {{0, 1}}).set_uniform(kSupportEdge, 4.0f * px);
  }
  char title[96];
  std::snprintf(title, sizeof title, "Blocks (%d, %d on supports)", blocks.num_blocks(), supports);
  view.title = title;
  if (geometry.stand && options.block_poses.empty()) {
    const auto& failing = geometry.stand->failing_blocks;
    const auto named = std::count_if(failing.begin(), failing.end(), [&](int b) { return b >= 0 && b < blocks.num_blocks(); });
    view.title += geometry.stand->stands ? " - stands" : " - does not stand (" + std::to_string(named) + " blocks fail)";
  }
  if (options.block_coloring == BlockColoring::Quantity) {
    if (const BlockQuantity* quantity = find_quantity(blocks, options.block_quantity)) {
      view.legend_label = quantity->name;
      view.legend = make_color_mapping(quantity->values, ColorScale::Linear);
    }
  }
}

void add_block_hover(const SceneGeometry& geometry, int b, const DisplayOptions& options,
                     std::vector<ViewContents>& overlays) {
  const BlockGeometry& blocks = geometry.blocks;
  if (b < 0 || b >= blocks.num_blocks()) return;
  glm::vec4 fill = kHighlight;
  fill.a = 0.5f;
  const Placements exploded = block_placements(blocks, options.block_explode, options.block_poses);
  const Placements built(blocks.blocks.size(), Eigen::Affine3d::Identity());
  for (int slot : {kBlocksView, kSurfaceView}) {
    const Placements& offsets = slot == kBlocksView ? exploded : built;
    std::vector<glm::vec3> positions, nodes;
    std::vector<glm::uvec3> triangles;
    std::vector<glm::vec4> colors;
    std::vector<glm::ivec2> edges;
    append_block_solid(blocks, b, offsets, fill, positions, triangles, colors);
    append_block_edges(blocks, b, offsets, nodes, edges);
    overlays[slot].register_surface_mesh("hover", std::move(positions), std::move(triangles)).set_uniform_color(fill).shaded = false;
    overlays[slot].register_curve_network("hover edges", std::move(nodes), std::move(edges)).set_uniform(kHighlight, 3.0f);
  }

  // Plan footprint: the upward faces (outward normal z > 0) cover it once.
  const auto& block = blocks.blocks[b];
  std::vector<glm::vec3> plan(blocks.points.rows());
  for (int p = 0; p < blocks.points.rows(); ++p) plan[p] = {float(blocks.points(p, 0)), float(blocks.points(p, 1)), 0.f};
  std::vector<glm::uvec3> cover;
  std::map<std::pair<int, int>, int> upward_sides;  // undirected edge -> upward faces using it
  for (const auto& face : block.faces) {
    const Eigen::Vector3d normal = polygon_area_vector(blocks.points, face);
    if (!(normal.z() > 1e-12 * normal.norm())) continue;
    for (size_t k = 1; k + 1 < face.size(); ++k) cover.push_back({unsigned(face[0]), unsigned(face[k]), unsigned(face[k + 1])});
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], c = face[(k + 1) % face.size()];
      ++upward_sides[{std::min(a, c), std::max(a, c)}];
    }
  }
  std::vector<glm::ivec2> outline;
  for (const auto& [edge, count] : upward_sides)
    if (count == 1) outline.push_back({edge.first, edge.second});
  if (!cover.empty())
    overlays[kFormView].register_surface_mesh("hover", plan, std::move(cover)).set_uniform_color(fill).shaded = false;
  if (!outline.empty())
    overlays[kFormView].register_curve_network("hover footprint", std::move(plan), std::move(outline)).set_uniform(kHighlight, 3.0f);
}

}  // namespace voussoir::viewer
