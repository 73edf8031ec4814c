#include "core/fields/anticlastic_parts.h"

#include <algorithm>

namespace voussoir {

AnticlasticParts anticlastic_parts(const MeshEdges& edges, const CurvatureDirections& curvature, double threshold) {
  const Eigen::Index T = curvature.gaussian.size();
  AnticlasticParts result;
  result.part_of_triangle.assign(T, -1);
  auto anticlastic = [&](Eigen::Index t) { return curvature.gaussian[t] < -threshold; };
  std::vector<int> stack;
  for (Eigen::Index seed = 0; seed < T; ++seed) {
    if (!anticlastic(seed) || result.part_of_triangle[seed] >= 0) continue;
    const int index = static_cast<int>(result.parts.size());
    AnticlasticParts::Part part;
    result.part_of_triangle[seed] = index;
    stack.assign(1, static_cast<int>(seed));
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      ++part.triangles;
      // K < 0 makes k_min < 0 < k_max, so the ratio is finite.
      part.largest_ratio = std::max(part.largest_ratio, curvature.k_max[t] / -curvature.k_min[t]);
      for (int k = 0; k < 3; ++k) {
        const int e = edges.triangle_edges(t, k);
        const int other = edges.faces(e, 0) == t ? edges.faces(e, 1) : edges.faces(e, 0);
        if (other >= 0 && anticlastic(other) && result.part_of_triangle[other] < 0) {
          result.part_of_triangle[other] = index;
          stack.push_back(other);
        }
      }
    }
    result.parts.push_back(part);
  }
  return result;
}

}  // namespace voussoir
