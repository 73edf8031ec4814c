#include "app/viewer/block_animation_gltf.h"

#include <tiny_gltf.h>

#include <cstdio>
#include <cstring>
#include <limits>
#include <tuple>

#include "app/viewer/gltf_export.h"
#include "core/scene_io.h"

namespace voussoir::viewer {
namespace {

// z-up (x, y, z) -> y-up (x, z, -y): a proper rotation, applied alike to
// positions and to rotation axes.
Eigen::Vector3f y_up(const Eigen::Vector3d& p) { return Eigen::Vector3f(float(p.x()), float(p.z()), float(-p.y())); }

struct Builder {
  tinygltf::Model model;
  tinygltf::Buffer buffer;

  int add_view(const void* data, size_t bytes, int target) {
    while (buffer.data.size() % 4) buffer.data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.data.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    buffer.data.insert(buffer.data.end(), begin, begin + bytes);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
  }

  int add_accessor(const std::vector<float>& values, int type, int components, bool bounds, int target) {
    tinygltf::Accessor accessor;
    accessor.bufferView = add_view(values.data(), values.size() * sizeof(float), target);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = values.size() / components;
    accessor.type = type;
    if (bounds) {
      accessor.minValues.assign(components, std::numeric_limits<double>::infinity());
      accessor.maxValues.assign(components, -std::numeric_limits<double>::infinity());
      for (size_t k = 0; k < values.size(); ++k) {
        accessor.minValues[k % components] = std::min(accessor.minValues[k % components], double(values[k]));
        accessor.maxValues[k % components] = std::max(accessor.maxValues[k % components], double(values[k]));
      }
    }
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  int add_indices(const std::vector<unsigned>& indices) {
    tinygltf::Accessor accessor;
    accessor.bufferView =
        add_view(indices.data(), indices.size() * sizeof(unsigned), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.count = indices.size();
    accessor.type = TINYGLTF_TYPE_SCALAR;
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size()) - 1;
  }
};

// The block's faces fanned into triangles about its rest centroid.
tinygltf::Mesh block_mesh(Builder& builder, const BlockAssembly& assembly, int b) {
  std::vector<float> positions;
  std::vector<unsigned> indices;
  const Eigen::Vector3d centroid = assembly.blocks[b].centroid;
  for (const auto& face : assembly.blocks[b].faces) {
    const unsigned first = static_cast<unsigned>(positions.size() / 3);
    for (int p : face) {
      const Eigen::Vector3f q = y_up(assembly.points.row(p).transpose() - centroid);
      positions.insert(positions.end(), {q.x(), q.y(), q.z()});
    }
    for (unsigned k = 1; k + 1 < face.size(); ++k) indices.insert(indices.end(), {first, first + k, first + k + 1});
  }
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] =
      builder.add_accessor(positions, TINYGLTF_TYPE_VEC3, 3, true, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.indices = builder.add_indices(indices);
  primitive.material = 0;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.primitives.push_back(primitive);
  return mesh;
}

}  // namespace

void write_block_animation_glb(const BlockAssembly& assembly, const RigidBodySimulationResult& motion,
                               const std::string& path) {
  Builder builder;
  tinygltf::Model& model = builder.model;
  model.asset.version = "2.0";
  model.asset.generator = "voussoir simulate";
  tinygltf::Material stone;
  stone.name = "stone";
  stone.pbrMetallicRoughness.baseColorFactor = {0.78, 0.72, 0.62, 1.0};
  stone.pbrMetallicRoughness.metallicFactor = 0;
  stone.pbrMetallicRoughness.roughnessFactor = 0.9;
  stone.doubleSided = true;
  model.materials.push_back(stone);

  std::vector<float> times(motion.times.begin(), motion.times.end());
  const int time_accessor = builder.add_accessor(times, TINYGLTF_TYPE_SCALAR, 1, true, 0);
  tinygltf::Animation animation;
  animation.name = "simulation";
  tinygltf::Scene scene;
  const int count = static_cast<int>(assembly.blocks.size());
  for (int b = 0; b < count; ++b) {
    model.meshes.push_back(block_mesh(builder, assembly, b));
    tinygltf::Node node;
    char name[32];
    std::snprintf(name, sizeof name, "block_%04d", b + 1);
    node.name = name;
    node.mesh = b;
    const Eigen::Vector3f rest = y_up(assembly.blocks[b].centroid);
    node.translation = {rest.x(), rest.y(), rest.z()};
    model.nodes.push_back(node);
    scene.nodes.push_back(b);
    if (assembly.blocks[b].support) continue;  // held fixed: no channels
    std::vector<float> translations, rotations;
    for (size_t f = 0; f < motion.times.size(); ++f) {
      const Eigen::Vector3f t = y_up(assembly.blocks[b].centroid + motion.displacements[f].row(b).transpose());
      translations.insert(translations.end(), {t.x(), t.y(), t.z()});
      const Eigen::Quaterniond& q = motion.rotations[f][b];
      const Eigen::Vector3f axis = y_up(q.vec());
      rotations.insert(rotations.end(), {axis.x(), axis.y(), axis.z(), float(q.w())});
    }
    for (auto [values, type, components, target] :
         {std::tuple{&translations, TINYGLTF_TYPE_VEC3, 3, "translation"},
          std::tuple{&rotations, TINYGLTF_TYPE_VEC4, 4, "rotation"}}) {
      tinygltf::AnimationSampler sampler;
      sampler.input = time_accessor;
      sampler.output = builder.add_accessor(*values, type, components, false, 0);
      sampler.interpolation = "LINEAR";
      animation.samplers.push_back(sampler);
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
      channel.target_node = b;
      channel.target_path = target;
      animation.channels.push_back(channel);
    }
  }
  if (!animation.channels.empty()) model.animations.push_back(animation);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.buffers.push_back(std::move(builder.buffer));
  write_file_atomically(path, gltf_bytes(model, true));
}

}  // namespace voussoir::viewer
