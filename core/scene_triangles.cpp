#include "core/scene_triangles.h"

#include "core/input_error.h"

namespace voussoir {

Eigen::MatrixX3i scene_triangles(const Scene& scene, const std::string& source, const std::string& requirement,
                                 const std::string& fix) {
  Eigen::MatrixX3i triangles(static_cast<Eigen::Index>(scene.faces.size()), 3);
  for (size_t f = 0; f < scene.faces.size(); ++f) {
    const std::vector<int>& face = scene.faces[f];
    if (face.size() != 3)
      throw InputError(source, "faces[" + std::to_string(f) + "]",
                       "has " + std::to_string(face.size()) + " vertices; " + requirement, fix);
    triangles.row(static_cast<Eigen::Index>(f)) << face[0], face[1], face[2];
  }
  return triangles;
}

void set_scene_triangles(const Eigen::MatrixX3i& triangles, Scene& scene) {
  scene.faces.resize(static_cast<size_t>(triangles.rows()));
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    scene.faces[static_cast<size_t>(f)].assign({triangles(f, 0), triangles(f, 1), triangles(f, 2)});
}

bool scene_faces_are_triangles(const Scene& scene) {
  if (scene.faces.empty()) return false;
  for (const auto& face : scene.faces)
    if (face.size() != 3) return false;
  return true;
}

}  // namespace voussoir
