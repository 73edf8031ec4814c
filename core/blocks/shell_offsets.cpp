#include "core/blocks/shell_offsets.h"

#include <stdexcept>

#include "core/blocks/extrude_blocks.h"
#include "core/blocks/quad_surface_mesh.h"

namespace voussoir {

ShellOffsets shell_offset_surfaces(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                   const Eigen::VectorXd& thickness) {
  ShellOffsets offsets;
  if (thickness.size() != points.rows() || faces.empty()) {
    offsets.failure = "no thickness per vertex or no faces";
    return offsets;
  }
  QuadSurfaceMesh mesh;
  mesh.points = points;
  mesh.faces = faces;
  try {
    mesh.normals = area_weighted_vertex_normals(points, faces);
  } catch (const std::exception& error) {
    offsets.failure = error.what();
    return offsets;
  }
  // The blocks' cap on the offset scale (ExtrudeBlocksOptions::max_offset_scale).
  const Eigen::VectorXd half = 0.5 * thickness.cwiseProduct(extrusion_offset_scales(mesh, ExtrudeBlocksOptions().max_offset_scale));
  const Eigen::MatrixX3d along = half.asDiagonal() * mesh.normals;
  offsets.intrados = points - along;
  offsets.extrados = points + along;
  return offsets;
}

}  // namespace voussoir
