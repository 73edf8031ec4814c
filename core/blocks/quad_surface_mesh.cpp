#include "core/blocks/quad_surface_mesh.h"

#include <Eigen/Geometry>
#include <map>
#include <string>

#include "core/blocks/fold_vertex_normals.h"
#include "core/input_error.h"

namespace voussoir {

QuadMeshConnectivity quad_mesh_connectivity(const std::vector<std::vector<int>>& faces, int num_vertices) {
  QuadMeshConnectivity c;
  std::map<std::pair<int, int>, int> index;
  std::vector<std::array<int, 2>> edges;
  c.face_edges.resize(faces.size());
  c.vertex_edges.assign(static_cast<size_t>(num_vertices), {});
  for (size_t f = 0; f < faces.size(); ++f) {
    const auto& face = faces[f];
    const std::string element = "faces[" + std::to_string(f) + "]";
    if (face.size() < 3)
      throw InputError("quad mesh", element, "has fewer than 3 corners", "remove the face or give its corners");
    for (size_t k = 0; k < face.size(); ++k) {
      const int u = face[k], v = face[(k + 1) % face.size()];
      if (u < 0 || u >= num_vertices || v < 0 || v >= num_vertices)
        throw InputError("quad mesh", element, "has a corner out of range", "use vertex indices 0.." +
                                                                               std::to_string(num_vertices - 1));
      if (u == v) throw InputError("quad mesh", element, "repeats a corner", "list each corner once");
      const std::pair<int, int> key(std::min(u, v), std::max(u, v));
      auto found = index.find(key);
      int e;
      if (found == index.end()) {
        e = static_cast<int>(edges.size());
        index.emplace(key, e);
        edges.push_back({key.first, key.second});
        c.edge_faces.push_back({-1, -1});
        c.vertex_edges[u].push_back(e);
        c.vertex_edges[v].push_back(e);
      } else {
        e = found->second;
      }
      const int side = u < v ? 0 : 1;
      if (c.edge_faces[e][side] >= 0)
        throw InputError("quad mesh", element,
                         "walks edge (" + std::to_string(u) + ", " + std::to_string(v) + ") in the same direction as faces[" +
                             std::to_string(c.edge_faces[e][side]) + "] (non-manifold or inconsistently oriented)",
                         "orient all faces counter-clockwise seen from above and keep at most two faces per edge");
      c.edge_faces[e][side] = static_cast<int>(f);
      c.face_edges[f].push_back(e);
    }
  }
  c.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) c.edges.row(static_cast<Eigen::Index>(e)) << edges[e][0], edges[e][1];
  return c;
}

Eigen::MatrixX3d area_weighted_vertex_normals(const Eigen::MatrixX3d& points,
                                              const std::vector<std::vector<int>>& faces) {
  Eigen::MatrixX3d normals = Eigen::MatrixX3d::Zero(points.rows(), 3);
  for (const auto& face : faces) {
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    const Eigen::Vector3d origin = points.row(face[0]).transpose();
    for (size_t k = 1; k + 1 < face.size(); ++k)
      area += 0.5 * (points.row(face[k]).transpose() - origin).cross(points.row(face[k + 1]).transpose() - origin);
    for (int v : face) normals.row(v) += area.transpose();
  }
  for (Eigen::Index v = 0; v < normals.rows(); ++v) {
    const double length = normals.row(v).norm();
    if (!(length > 0))
      throw NumericalFailure("vertex normal of S: the face areas around vertex " + std::to_string(v) +
                             " sum to zero (isolated or fully degenerate vertex)");
    normals.row(v) /= length;
  }
  return normals;
}

QuadSurfaceMesh make_quad_surface_mesh(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                       const std::vector<bool>& supported, const QuadMeshConnectivity& connectivity) {
  QuadSurfaceMesh mesh;
  mesh.points = points;
  mesh.faces = faces;
  mesh.normals = fold_vertex_normals(points, faces, area_weighted_vertex_normals(points, faces));
  mesh.supported = supported;
  mesh.supported.resize(static_cast<size_t>(points.rows()), false);
  mesh.open_boundary.assign(static_cast<size_t>(points.rows()), false);
  for (int e = 0; e < connectivity.num_edges(); ++e)
    if (is_open_edge(mesh, connectivity, e)) {
      mesh.open_boundary[connectivity.edges(e, 0)] = true;
      mesh.open_boundary[connectivity.edges(e, 1)] = true;
    }
  return mesh;
}

bool is_open_edge(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity, int e) {
  return connectivity.is_boundary_edge(e) &&
         !(mesh.supported[connectivity.edges(e, 0)] && mesh.supported[connectivity.edges(e, 1)]);
}

}  // namespace voussoir
