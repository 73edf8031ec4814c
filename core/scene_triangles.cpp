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

bool scene_faces_are_triangles(const Scene& scene) {
  if (scene.faces.empty()) return false;
  for (const auto& face : scene.faces)
    if (face.size() != 3) return false;
  return true;
}

}  // namespace voussoir
