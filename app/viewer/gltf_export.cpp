#include "app/viewer/gltf_export.h"

#include <tiny_gltf.h>

#include <cmath>
#include <map>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "app/viewer/block_geometry.h"
#include "app/viewer/view_builder.h"
#include "core/scene_io.h"

namespace voussoir::viewer {
namespace {

// Scene (x, y, z) with z up -> glTF (x, z, -y) with y up.
glm::vec3 to_gltf(glm::vec3 p) { return {p.x, p.z, -p.y}; }

class ModelBuilder {
 public:
  explicit ModelBuilder(tinygltf::Model& model) : model_(model) {
    model_.asset.version = "2.0";
    model_.asset.generator = "Voussoir " VOUSSOIR_VERSION;
    model_.buffers.emplace_back();
  }

  // Appends raw data as a buffer view; returns its index.
  int add_view(const void* data, size_t bytes, int target) {
    auto& buffer = model_.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), begin, begin + bytes);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  int add_vec3(const std::vector<glm::vec3>& values, bool with_bounds) {
    tinygltf::Accessor accessor;
    accessor.bufferView = add_view(values.data(), values.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = values.size();
    accessor.type = TINYGLTF_TYPE_VEC3;
    if (with_bounds) {
      glm::vec3 lo = values[0], hi = values[0];
      for (const auto& v : values) { lo = glm::min(lo, v); hi = glm::max(hi, v); }
      accessor.minValues = {lo.x, lo.y, lo.z};
      accessor.maxValues = {hi.x, hi.y, hi.z};
    }
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int add_vec4(const std::vector<glm::vec4>& values) {
    tinygltf::Accessor accessor;
    accessor.bufferView = add_view(values.data(), values.size() * sizeof(glm::vec4), TINYGLTF_TARGET_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = values.size();
    accessor.type = TINYGLTF_TYPE_VEC4;
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int add_indices(const std::vector<unsigned>& indices) {
    tinygltf::Accessor accessor;
    accessor.bufferView = add_view(indices.data(), indices.size() * sizeof(unsigned), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.count = indices.size();
    accessor.type = TINYGLTF_TYPE_SCALAR;
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int material(bool blend, bool double_sided, double roughness) {
    const int key = (blend ? 1 : 0) + (double_sided ? 2 : 0) + (roughness > 0.95 ? 4 : 0);
    auto it = materials_.find(key);
    if (it != materials_.end()) return it->second;
    tinygltf::Material material;
    material.name = blend ? "translucent" : (roughness > 0.95 ? "lines" : "stone");
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = roughness;
    material.doubleSided = double_sided;
    if (blend) material.alphaMode = "BLEND";
    model_.materials.push_back(material);
    return materials_[key] = static_cast<int>(model_.materials.size()) - 1;
  }

  int add_mesh_node(const std::string& name, tinygltf::Primitive primitive) {
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(primitive));
    model_.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = name;
    node.mesh = static_cast<int>(model_.meshes.size()) - 1;
    model_.nodes.push_back(node);
    return static_cast<int>(model_.nodes.size()) - 1;
  }

  int surface(const SurfaceMesh& mesh) {
    if (mesh.triangles.empty()) return -1;
    std::vector<glm::vec3> positions, normals;
    for (const auto& p : mesh.positions) positions.push_back(to_gltf(p));
    for (const auto& n : mesh.normals) normals.push_back(glm::normalize(to_gltf(n)));
    std::vector<unsigned> indices;
    for (const auto& t : mesh.triangles) indices.insert(indices.end(), {t.x, t.y, t.z});
    bool blend = false;
    for (const auto& c : mesh.vertex_colors) blend = blend || c.a < 0.999f;
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = add_vec3(positions, true);
    primitive.attributes["NORMAL"] = add_vec3(normals, false);
    primitive.attributes["COLOR_0"] = add_vec4(mesh.vertex_colors);
    primitive.indices = add_indices(indices);
    primitive.material = material(blend, true, 0.85);
    return add_mesh_node(mesh.name, primitive);
  }

  // Lines carry per-edge colours: every edge gets its own two vertices.
  int lines(const std::string& name, const std::vector<glm::vec3>& segment_points, const std::vector<glm::vec4>& colors) {
    if (segment_points.empty()) return -1;
    std::vector<glm::vec3> positions;
    for (const auto& p : segment_points) positions.push_back(to_gltf(p));
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_LINE;
    primitive.attributes["POSITION"] = add_vec3(positions, true);
    primitive.attributes["COLOR_0"] = add_vec4(colors);
    primitive.material = material(false, false, 1.0);
    return add_mesh_node(name, primitive);
  }

  int network(const CurveNetwork& network) {
    std::vector<glm::vec3> points;
    std::vector<glm::vec4> colors;
    for (size_t e = 0; e < network.edges.size(); ++e) {
      const glm::vec3 a = network.nodes[network.edges[e].x], b = network.nodes[network.edges[e].y];
      if (!std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z)) continue;
      points.insert(points.end(), {a, b});
      colors.insert(colors.end(), {network.edge_colors[e], network.edge_colors[e]});
    }
    return lines(network.name, points, colors);
  }

  int circles(const CircleSet& set) {
    std::vector<glm::vec3> points;
    std::vector<glm::vec4> colors;
    bool any_ring = false;
    for (size_t i = 0; i < set.centers.size(); ++i) {
      const float r = set.world_radii[i];
      if (!(r > 0)) continue;
      any_ring = true;
      const int segments = 32;
      for (int k = 0; k < segments; ++k) {
        const double a0 = 2 * M_PI * k / segments, a1 = 2 * M_PI * (k + 1) / segments;
        points.push_back(set.centers[i] + glm::vec3(r * std::cos(a0), r * std::sin(a0), 0));
        points.push_back(set.centers[i] + glm::vec3(r * std::cos(a1), r * std::sin(a1), 0));
        colors.insert(colors.end(), {set.colors[i], set.colors[i]});
      }
    }
    if (any_ring) return lines(set.name, points, colors);
    if (set.centers.empty()) return -1;
    std::vector<glm::vec3> positions;
    for (const auto& p : set.centers) positions.push_back(to_gltf(p));
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_POINTS;
    primitive.attributes["POSITION"] = add_vec3(positions, true);
    primitive.attributes["COLOR_0"] = add_vec4(set.colors);
    primitive.material = material(false, false, 1.0);
    return add_mesh_node(set.name, primitive);
  }

  // One material per palette colour, shared by the blocks that use it.
  int block_material(int palette_index) {
    auto it = block_materials_.find(palette_index);
    if (it != block_materials_.end()) return it->second;
    const Eigen::Vector3f c = block_palette()[palette_index % block_palette().size()];
    tinygltf::Material material;
    material.name = "stone_" + std::to_string(palette_index);
    material.pbrMetallicRoughness.baseColorFactor = {c.x(), c.y(), c.z(), 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.9;
    model_.materials.push_back(material);
    return block_materials_[palette_index] = static_cast<int>(model_.materials.size()) - 1;
  }

  // Block b as node block_NNNN: its distinct corners and outward triangles
  // (no normals: viewers shade the flat faces flat), its record as extras.
  int block(const BlockGeometry& blocks, int b) {
    const BlockGeometry::Block& block = blocks.blocks[b];
    std::map<int, unsigned> local;
    std::vector<glm::vec3> positions;
    for (int p : block.corners) {
      local[p] = unsigned(positions.size());
      positions.push_back(to_gltf({float(blocks.points(p, 0)), float(blocks.points(p, 1)), float(blocks.points(p, 2))}));
    }
    std::vector<unsigned> indices;
    for (int t = 0; t < block.triangles.rows(); ++t)
      for (int k = 0; k < 3; ++k) indices.push_back(local[block.triangles(t, k)]);
    if (positions.empty() || indices.empty()) return -1;
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = add_vec3(positions, true);
    primitive.indices = add_indices(indices);
    primitive.material = block_material(blocks.palette_index[b]);
    const int node = add_mesh_node(block_name(b), primitive);
    tinygltf::Value::Array centroid, neighbours;
    for (int k = 0; k < 3; ++k) centroid.emplace_back(block.centroid[k]);
    for (int other : block.neighbours) neighbours.emplace_back(block_name(other));
    tinygltf::Value::Object extras;
    extras["block"] = tinygltf::Value(b + 1);
    extras["centroid"] = tinygltf::Value(centroid);
    extras["volume"] = tinygltf::Value(block.volume);
    extras["mass"] = tinygltf::Value(block.mass);
    extras["support"] = tinygltf::Value(block.support);
    extras["neighbours"] = tinygltf::Value(neighbours);
    model_.nodes[node].extras = tinygltf::Value(extras);
    return node;
  }

  int group(const std::string& name, const std::vector<int>& children, glm::vec3 translation, double scale) {
    tinygltf::Node node;
    node.name = name;
    for (int c : children)
      if (c >= 0) node.children.push_back(c);
    const glm::vec3 t = to_gltf(translation);
    if (glm::length(t) > 0) node.translation = {t.x, t.y, t.z};
    if (scale != 1.0) node.scale = {scale, scale, scale};
    model_.nodes.push_back(node);
    return static_cast<int>(model_.nodes.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
  std::map<int, int> materials_, block_materials_;
};

}  // namespace

tinygltf::Model build_gltf_model(const SceneGeometry& geometry) {
  DisplayOptions options;
  options.surface_colored_by_force_density = geometry.has_force_densities;
  options.show_vertices = false;
  const std::vector<ViewContents> views = build_views(geometry, options);
  tinygltf::Model model;
  ModelBuilder builder(model);
  tinygltf::Scene scene;
  scene.name = "voussoir";

  const glm::vec3 lo = views[kSurfaceView].lo, hi = views[kSurfaceView].hi;
  const float plan_size = std::max({hi.x - lo.x, hi.y - lo.y, 1e-6f});
  float offset = 0;
  for (int v = 0; v < kNumViews; ++v) {
    const ViewContents& view = views[v];
    if (view.empty() || v == kBlocksView) continue;
    std::vector<int> children;
    for (const auto& mesh : view.meshes) children.push_back(builder.surface(mesh));
    for (const auto& network : view.networks) children.push_back(builder.network(network));
    for (const auto& set : view.circles) children.push_back(builder.circles(set));
    double scale = 1.0;
    if (v == kForceView) {
      const float size = std::max({view.hi.x - view.lo.x, view.hi.y - view.lo.y, 1e-12f});
      scale = plan_size / size;
    }
    // Side by side along x with a 20% gap; each view's box starts at `offset`.
    const glm::vec3 translation(offset - float(scale) * view.lo.x, -float(scale) * 0.5f * (view.lo.y + view.hi.y), 0.f);
    scene.nodes.push_back(builder.group(view.title, children, translation, scale));
    offset += float(scale) * (view.hi.x - view.lo.x) + 0.2f * plan_size;
  }
  // The blocks beside the views, in the scene's own units (extras: scene coordinates, z up).
  const BlockGeometry& blocks = geometry.blocks;
  if (!blocks.empty()) {
    std::vector<int> children;
    for (int b = 0; b < blocks.num_blocks(); ++b) children.push_back(builder.block(blocks, b));
    const glm::vec3 translation(offset - float(blocks.lo.x()), -0.5f * float(blocks.lo.y() + blocks.hi.y()), 0.f);
    scene.nodes.push_back(builder.group("Blocks", children, translation, 1.0));
  }
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

std::string gltf_bytes(tinygltf::Model& model, bool binary) {
  tinygltf::TinyGLTF writer;
  std::ostringstream stream;
  if (!writer.WriteGltfSceneToStream(&model, stream, !binary, binary)) throw std::runtime_error("glTF serialisation failed");
  return stream.str();
}

void write_gltf(const SceneGeometry& geometry, const std::string& path) {
  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  tinygltf::Model model = build_gltf_model(geometry);
  write_file_atomically(path, gltf_bytes(model, binary));
}

}  // namespace voussoir::viewer
