#include "core/compas/compas_force_keys.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "core/compas/compas_keys.h"

namespace voussoir::compas_files {

ForceDiagramTopology scene_force_topology(const Scene& scene) {
  return force_diagram_topology(scene.num_vertices(), scene.faces, scene.edges, scene.supported_mask());
}

std::vector<long long> dual_vertex_face_keys(const Scene& scene, const CompasDiagramRecord& record,
                                             const ForceDiagramTopology& topology) {
  std::vector<long long> keys(static_cast<size_t>(topology.num_dual_vertices()), -1);
  for (int f = 0; f < topology.num_faces; ++f) keys[f] = record.face_keys[f];
  std::unordered_map<EdgeKey, long long, EdgeKeyHash> other_face_of_side;
  for (const auto& face : record.other_faces)
    for (size_t k = 0; k < face.vertices.size(); ++k)
      other_face_of_side[make_edge_key(face.vertices[k], face.vertices[(k + 1) % face.vertices.size()])] = face.key;
  for (int c = 0; c < topology.num_chains; ++c) {
    const int e = topology.chain_edges[c].front();
    const auto it = other_face_of_side.find(
        make_edge_key(record.vertex_keys[scene.edges(e, 0)], record.vertex_keys[scene.edges(e, 1)]));
    if (it != other_face_of_side.end()) keys[topology.num_faces + c] = it->second;
  }
  return keys;
}

std::vector<int> chain_outer_walk(const Scene& scene, const ForceDiagramTopology& topology, int chain) {
  std::unordered_set<EdgeKey, EdgeKeyHash> face_sides;
  for (const auto& face : scene.faces)
    for (size_t k = 0; k < face.size(); ++k) face_sides.insert({face[k], face[(k + 1) % face.size()]});
  // The outer face walks each open edge against the scene face that has it.
  std::unordered_map<int, int> next;
  std::unordered_set<int> targets;
  for (int e : topology.chain_edges[chain]) {
    int a = scene.edges(e, 0), b = scene.edges(e, 1);
    if (face_sides.count({b, a})) std::swap(a, b);  // a -> b: the scene face's direction
    next[b] = a;
    targets.insert(a);
  }
  const std::vector<bool> supported = scene.supported_mask();
  int start = -1;
  for (const auto& [from, to] : next)
    if (!targets.count(from)) start = from;  // an open chain starts at a supported end
  if (start < 0) {
    for (const auto& [from, to] : next)
      if (supported[from] && (start < 0 || from < start)) start = from;
    if (start < 0)
      for (const auto& [from, to] : next) start = start < 0 ? from : std::min(start, from);
  }
  std::vector<int> walk = {start};
  for (auto it = next.find(start); it != next.end() && it->second != start && walk.size() <= next.size();
       it = next.find(it->second))
    walk.push_back(it->second);
  return walk;
}

}  // namespace voussoir::compas_files
