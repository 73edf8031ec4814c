#include "app/viewer/structures.h"

#include <utility>

namespace voussoir::viewer {

SurfaceMesh& SurfaceMesh::add_vertex_color_quantity(std::vector<glm::vec4> colors) {
  vertex_colors = std::move(colors);
  vertex_colors.resize(positions.size(), glm::vec4(0.8f));
  return *this;
}

SurfaceMesh& SurfaceMesh::set_uniform_color(glm::vec4 color) {
  vertex_colors.assign(positions.size(), color);
  return *this;
}

void SurfaceMesh::compute_normals() {
  normals.assign(positions.size(), glm::vec3(0));
  for (const glm::uvec3& t : triangles) {
    // Area-weighted face normals accumulated at the corners.
    const glm::vec3 n = glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
    for (int k = 0; k < 3; ++k) normals[t[k]] += n;
  }
  for (glm::vec3& n : normals) {
    const float length = glm::length(n);
    n = length > 0 ? n / length : glm::vec3(0, 0, 1);
  }
}

CurveNetwork& CurveNetwork::add_edge_color_quantity(std::vector<glm::vec4> colors) {
  edge_colors = std::move(colors);
  edge_colors.resize(edges.size(), glm::vec4(0.2f, 0.2f, 0.2f, 1));
  return *this;
}

CurveNetwork& CurveNetwork::add_edge_width_quantity(std::vector<float> widths) {
  edge_widths = std::move(widths);
  edge_widths.resize(edges.size(), 1.5f);
  return *this;
}

CurveNetwork& CurveNetwork::set_uniform(glm::vec4 color, float width) {
  edge_colors.assign(edges.size(), color);
  edge_widths.assign(edges.size(), width);
  return *this;
}

CircleSet& CircleSet::add_radius_quantity(std::vector<float> radii) {
  world_radii = std::move(radii);
  world_radii.resize(centers.size(), 0.f);
  return *this;
}

CircleSet& CircleSet::set_uniform_color(glm::vec4 color) {
  colors.assign(centers.size(), color);
  return *this;
}

SurfaceMesh& ViewContents::register_surface_mesh(std::string name, std::vector<glm::vec3> positions,
                                                 std::vector<glm::uvec3> triangles) {
  SurfaceMesh& mesh = meshes.emplace_back();
  mesh.name = std::move(name);
  mesh.positions = std::move(positions);
  mesh.triangles = std::move(triangles);
  mesh.compute_normals();
  mesh.set_uniform_color(glm::vec4(0.8f, 0.8f, 0.8f, 1));
  return mesh;
}

CurveNetwork& ViewContents::register_curve_network(std::string name, std::vector<glm::vec3> nodes,
                                                   std::vector<glm::ivec2> edges) {
  CurveNetwork& network = networks.emplace_back();
  network.name = std::move(name);
  network.nodes = std::move(nodes);
  network.edges = std::move(edges);
  network.set_uniform(glm::vec4(0.2f, 0.2f, 0.2f, 1), 1.5f);
  return network;
}

CircleSet& ViewContents::register_circle_set(std::string name, std::vector<glm::vec3> centers, float pixel_radius,
                                             float ring_width) {
  CircleSet& set = circles.emplace_back();
  set.name = std::move(name);
  set.centers = std::move(centers);
  set.world_radii.assign(set.centers.size(), 0.f);
  set.pixel_radius = pixel_radius;
  set.ring_width = ring_width;
  set.set_uniform_color(glm::vec4(0.1f, 0.1f, 0.1f, 1));
  return set;
}

bool ViewContents::empty() const {
  for (const auto& mesh : meshes)
    if (!mesh.triangles.empty()) return false;
  for (const auto& network : networks)
    if (!network.edges.empty()) return false;
  for (const auto& set : circles)
    if (!set.centers.empty()) return false;
  return true;
}

}  // namespace voussoir::viewer
