#include "app/viewer/gltf_export.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "app/viewer/block_geometry.h"
#include "app/viewer/tube_mesh.h"
#include "app/viewer/view_builder.h"
#include "core/scene_io.h"

namespace voussoir::viewer {
namespace {

// Scene (x, y, z) with z up -> glTF (x, z, -y) with y up.
glm::vec3 to_gltf(glm::vec3 p) { return {p.x, p.z, -p.y}; }

// Per-vertex attributes of a primitive beyond POSITION, NORMAL, COLOR_0.
using ScalarAttributes = std::map<std::string, std::vector<float>>;

// What the edges of a network carry: per drawn edge, the scene edge and its
// force density, horizontal force (q x plan length) and, for the thrust
// network, axial force (q x length). Empty when the network draws no scene edges.
ScalarAttributes edge_attributes(const SceneGeometry& geometry, const CurveNetwork& network,
                                 const std::vector<size_t>& drawn) {
  ScalarAttributes attributes;
  if (network.source_edges.size() != network.edges.size()) return attributes;
  for (size_t k : drawn) {
    const int e = network.source_edges[k];
    attributes["_EDGE"].push_back(float(e));
    if (!geometry.has_force_densities) continue;
    const Eigen::Vector3d a = geometry.vertices.row(geometry.edges(e, 0)), b = geometry.vertices.row(geometry.edges(e, 1));
    const double q = geometry.force_densities[e];
    attributes["_FORCE_DENSITY"].push_back(float(q));
    attributes["_HORIZONTAL_FORCE"].push_back(float(q * (b - a).head<2>().norm()));
    if (network.name == "thrust network") attributes["_AXIAL_FORCE"].push_back(float(q * (b - a).norm()));
  }
  return attributes;
}

// Per-segment (or per-point) values repeated for every vertex made from it.
ScalarAttributes per_vertex(const ScalarAttributes& per_item, const std::vector<int>& source) {
  ScalarAttributes out;
  for (const auto& [name, values] : per_item) {
    std::vector<float>& column = out[name];
    column.reserve(source.size());
    for (int item : source) column.push_back(values[item]);
  }
  return out;
}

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

  int add_accessor(const void* data, size_t count, size_t component_bytes, int type, int component_type, int target) {
    tinygltf::Accessor accessor;
    accessor.bufferView = add_view(data, count * component_bytes, target);
    accessor.componentType = component_type;
    accessor.count = count;
    accessor.type = type;
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int add_vec3(const std::vector<glm::vec3>& values, bool with_bounds) {
    const int index = add_accessor(values.data(), values.size(), sizeof(glm::vec3), TINYGLTF_TYPE_VEC3,
                                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
    if (with_bounds) {
      glm::vec3 lo = values[0], hi = values[0];
      for (const auto& v : values) { lo = glm::min(lo, v); hi = glm::max(hi, v); }
      model_.accessors[index].minValues = {lo.x, lo.y, lo.z};
      model_.accessors[index].maxValues = {hi.x, hi.y, hi.z};
    }
    return index;
  }

  int add_vec4(const std::vector<glm::vec4>& values) {
    return add_accessor(values.data(), values.size(), sizeof(glm::vec4), TINYGLTF_TYPE_VEC4,
                        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
  }

  int add_indices(const std::vector<unsigned>& indices) {
    return add_accessor(indices.data(), indices.size(), sizeof(unsigned), TINYGLTF_TYPE_SCALAR,
                        TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  }

  void add_scalars(tinygltf::Primitive& primitive, const ScalarAttributes& attributes) {
    for (const auto& [name, values] : attributes)
      primitive.attributes[name] = add_accessor(values.data(), values.size(), sizeof(float), TINYGLTF_TYPE_SCALAR,
                                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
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

  // A node of its own mesh; the name is made unique (" 2", " 3", ...).
  int add_mesh_node(std::string name, tinygltf::Primitive primitive) {
    for (int k = 2; !names_.insert(name).second; ++k) name = name.substr(0, name.rfind(" #")) + " #" + std::to_string(k);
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

  // TRIANGLES with NORMAL and COLOR_0 (positions, normals in glTF axes).
  int triangles(const std::string& name, std::vector<glm::vec3> positions, std::vector<glm::vec3> normals,
                const std::vector<glm::vec4>& colors, const std::vector<unsigned>& indices,
                const ScalarAttributes& attributes, bool blend) {
    if (positions.empty() || indices.empty()) return -1;
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = add_vec3(positions, true);
    primitive.attributes["NORMAL"] = add_vec3(normals, false);
    primitive.attributes["COLOR_0"] = add_vec4(colors);
    add_scalars(primitive, attributes);
    primitive.indices = add_indices(indices);
    primitive.material = material(blend, true, 0.85);
    return add_mesh_node(name, primitive);
  }

  int surface(const SurfaceMesh& mesh, const ScalarAttributes& attributes) {
    std::vector<glm::vec3> positions, normals;
    for (const auto& p : mesh.positions) positions.push_back(to_gltf(p));
    for (const auto& n : mesh.normals) normals.push_back(glm::normalize(to_gltf(n)));
    std::vector<unsigned> indices;
    for (const auto& t : mesh.triangles) indices.insert(indices.end(), {t.x, t.y, t.z});
    bool blend = false;
    for (const auto& c : mesh.vertex_colors) blend = blend || c.a < 0.999f;
    return triangles(mesh.name, positions, normals, mesh.vertex_colors, indices, attributes, blend);
  }

  // Segments as LINES (every segment its own two vertices, so colours and
  // attributes are per segment) or as tubes of the given radii.
  int segments(const std::string& name, const std::vector<glm::vec3>& points, const std::vector<glm::vec4>& colors,
               const std::vector<float>& radii, const ScalarAttributes& per_segment, bool tubes) {
    if (points.empty()) return -1;
    std::vector<int> source;
    std::vector<glm::vec3> positions, normals;
    std::vector<unsigned> indices;
    if (tubes) {
      const TubeMesh tube = tube_mesh(points, radii);
      for (const auto& p : tube.positions) positions.push_back(to_gltf(p));
      for (const auto& n : tube.normals) normals.push_back(to_gltf(n));
      source = tube.source;
      indices = tube.indices;
    } else {
      for (size_t k = 0; k < points.size(); ++k) {
        positions.push_back(to_gltf(points[k]));
        source.push_back(int(k / 2));
      }
    }
    std::vector<glm::vec4> vertex_colors;
    for (int k : source) vertex_colors.push_back(colors[k]);
    if (tubes) return triangles(name, positions, normals, vertex_colors, indices, per_vertex(per_segment, source), false);
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_LINE;
    primitive.attributes["POSITION"] = add_vec3(positions, true);
    primitive.attributes["COLOR_0"] = add_vec4(vertex_colors);
    add_scalars(primitive, per_vertex(per_segment, source));
    primitive.material = material(false, false, 1.0);
    return add_mesh_node(name, primitive);
  }

  // `radius`: the tube radius of a one-pixel line in this view.
  int network(const SceneGeometry& geometry, const CurveNetwork& network, float radius, bool tubes) {
    std::vector<glm::vec3> points;
    std::vector<glm::vec4> colors;
    std::vector<float> radii;
    std::vector<size_t> drawn;
    for (size_t e = 0; e < network.edges.size(); ++e) {
      const glm::vec3 a = network.nodes[network.edges[e].x], b = network.nodes[network.edges[e].y];
      if (!std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z)) continue;
      points.insert(points.end(), {a, b});
      colors.push_back(network.edge_colors[e]);
      radii.push_back(radius * network.edge_widths[e]);
      drawn.push_back(e);
    }
    return segments(network.name, points, colors, radii, edge_attributes(geometry, network, drawn), tubes);
  }

  // Circles of world radius as LINES loops or flat rings; screen-space
  // markers (no world radius) as POINTS or small octahedra.
  int circles(const CircleSet& set, float radius, bool tubes) {
    if (set.centers.empty()) return -1;
    bool rings = false;
    for (float r : set.world_radii) rings = rings || r > 0;
    if (tubes) {
      const TubeMesh mesh = rings ? ring_mesh(set.centers, set.world_radii, radius * set.ring_width)
                                  : marker_mesh(set.centers, std::vector<float>(set.centers.size(), radius * set.pixel_radius));
      std::vector<glm::vec3> positions, normals;
      std::vector<glm::vec4> colors;
      for (size_t k = 0; k < mesh.positions.size(); ++k) {
        positions.push_back(to_gltf(mesh.positions[k]));
        normals.push_back(to_gltf(mesh.normals[k]));
        colors.push_back(set.colors[mesh.source[k]]);
      }
      return triangles(set.name, positions, normals, colors, mesh.indices, {}, false);
    }
    if (rings) {
      std::vector<glm::vec3> points;
      std::vector<glm::vec4> colors;
      const int sides = 32;
      for (size_t i = 0; i < set.centers.size(); ++i) {
        const float r = set.world_radii[i];
        if (!(r > 0)) continue;
        for (int k = 0; k < sides; ++k) {
          const double a0 = 2 * M_PI * k / sides, a1 = 2 * M_PI * (k + 1) / sides;
          points.push_back(set.centers[i] + glm::vec3(r * std::cos(a0), r * std::sin(a0), 0));
          points.push_back(set.centers[i] + glm::vec3(r * std::cos(a1), r * std::sin(a1), 0));
          colors.push_back(set.colors[i]);
        }
      }
      return segments(set.name, points, colors, {}, {}, false);
    }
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

  // A node holding `children` (those >= 0), with a translation (scene
  // coordinates) when it is not zero, and extras when given.
  int group(const std::string& name, const std::vector<int>& children, glm::vec3 translation = glm::vec3(0),
            tinygltf::Value extras = tinygltf::Value()) {
    names_.insert(name);
    tinygltf::Node node;
    node.name = name;
    for (int c : children)
      if (c >= 0) node.children.push_back(c);
    const glm::vec3 t = to_gltf(translation);
    if (glm::length(t) > 0) node.translation = {t.x, t.y, t.z};
    node.extras = std::move(extras);
    model_.nodes.push_back(node);
    return static_cast<int>(model_.nodes.size()) - 1;
  }

  // Every structure of a view as one child node each. `radius`: the tube
  // radius of a one-pixel line there.
  std::vector<int> view_children(const SceneGeometry& geometry, const ViewContents& view, float radius, bool tubes) {
    std::vector<int> children;
    for (const auto& mesh : view.meshes) {
      ScalarAttributes attributes;
      if (mesh.name == "surface" && geometry.loads.size() == Eigen::Index(mesh.positions.size()))
        attributes["_LOAD"] = std::vector<float>(geometry.loads.data(), geometry.loads.data() + geometry.loads.size());
      children.push_back(surface(mesh, attributes));
    }
    for (const auto& network : view.networks) children.push_back(this->network(geometry, network, radius, tubes));
    for (const auto& set : view.circles) children.push_back(circles(set, radius, tubes));
    return children;
  }

 private:
  tinygltf::Model& model_;
  std::map<int, int> materials_, block_materials_;
  std::set<std::string> names_;
};

// Tube radius of a one-pixel line in a view: a fiftieth of its mean edge
// length over the viewer's 3-pixel typical width, or of its size without edges.
float one_pixel_radius(const ViewContents& view) {
  const float size = std::max({view.hi.x - view.lo.x, view.hi.y - view.lo.y, view.hi.z - view.lo.z, 1e-12f});
  const float length = view.typical_edge_length > 0 ? view.typical_edge_length : 0.05f * size;
  return 0.05f * length / 3.0f;
}

tinygltf::Value placement_extras(glm::vec3 translation) {
  tinygltf::Value::Array t{tinygltf::Value(double(translation.x)), tinygltf::Value(double(translation.y)),
                           tinygltf::Value(0.0)};
  tinygltf::Value::Object extras;
  extras["purpose"] = tinygltf::Value(std::string(
      "places the diagram beside the surface; its child keeps the diagram's own coordinates"));
  extras["translation_scene_xyz"] = tinygltf::Value(t);
  return tinygltf::Value(extras);
}

tinygltf::Value scene_extras() {
  tinygltf::Value::Object extras;
  extras["coordinates"] = tinygltf::Value(std::string("scene units; glTF (x, y, z) = scene (x, z, -y) (scene z up)"));
  extras["attributes"] = tinygltf::Value(std::string(
      "_LOAD: vertical load per surface vertex (positive downward); per network vertex, of its edge: _EDGE (scene "
      "edge index), _FORCE_DENSITY q, _HORIZONTAL_FORCE q x plan length, _AXIAL_FORCE q x length (thrust network)"));
  return tinygltf::Value(extras);
}

}  // namespace

tinygltf::Model build_gltf_model(const SceneGeometry& geometry, const GltfOptions& options) {
  DisplayOptions display;
  display.surface_colored_by_force_density = options.surface_colored_by_force_density;
  display.colors = options.colors;
  display.show_vertices = false;
  display.guides = GuideOptions{false, false, false, false, false, false};  // the model only, no guides
  const std::vector<ViewContents> views = build_views(geometry, display);
  tinygltf::Model model;
  ModelBuilder builder(model);
  tinygltf::Scene scene;
  scene.name = "voussoir";
  scene.extras = scene_extras();

  // The surface and the blocks where the scene has them; the diagrams to
  // their right along +x, each 20 % of the plan size from the one before.
  const ViewContents& surface = views[kSurfaceView];
  const float plan_size = std::max({surface.hi.x - surface.lo.x, surface.hi.y - surface.lo.y, 1e-6f});
  float cursor = 0, centre_y = 0;
  if (!surface.empty()) {
    const float radius = one_pixel_radius(surface);
    scene.nodes.push_back(builder.group("3D surface", builder.view_children(geometry, surface, radius, options.tubes)));
    cursor = surface.hi.x + 0.2f * plan_size;
    centre_y = 0.5f * (surface.lo.y + surface.hi.y);
  }
  const BlockGeometry& blocks = geometry.blocks;
  if (!blocks.empty()) {
    std::vector<int> children;
    for (int b = 0; b < blocks.num_blocks(); ++b) children.push_back(builder.block(blocks, b));
    scene.nodes.push_back(builder.group("Blocks", children));
    cursor = std::max(cursor, float(blocks.hi.x()) + 0.2f * plan_size);
  }
  const std::pair<int, std::string> diagrams[] = {{kFormView, "Form diagram"}, {kForceView, "Force diagram"}};
  for (const auto& [v, name] : diagrams) {
    const ViewContents& view = views[v];
    if (view.empty()) continue;
    const float radius = one_pixel_radius(view);
    const int diagram = builder.group(name, builder.view_children(geometry, view, radius, options.tubes));
    const glm::vec3 translation(cursor - view.lo.x, centre_y - 0.5f * (view.lo.y + view.hi.y), 0.f);
    scene.nodes.push_back(builder.group(name + " placement", {diagram}, translation, placement_extras(translation)));
    cursor += (view.hi.x - view.lo.x) + 0.2f * plan_size;
  }
  if (model.buffers[0].data.empty()) model.buffers.clear();  // a buffer of 0 bytes is not valid glTF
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

void write_gltf(const SceneGeometry& geometry, const std::string& path, const GltfOptions& options) {
  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  tinygltf::Model model = build_gltf_model(geometry, options);
  write_file_atomically(path, gltf_bytes(model, binary));
}

}  // namespace voussoir::viewer
