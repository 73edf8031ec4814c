#include "core/fields/plan_mesh.h"

#include <string>

#include "core/input_error.h"

namespace voussoir {

void check_triangle_vertex_indices(const PlanTriangleMesh& mesh) {
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles(t, k) < 0 || mesh.triangles(t, k) >= mesh.vertices.rows())
        throw InputError("plan mesh", "triangles[" + std::to_string(t) + "]", "refers to a vertex out of range",
                         "use vertex indices in [0, #V)");
}

}  // namespace voussoir
