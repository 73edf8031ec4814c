#include "core/edge_rows.h"

#include <algorithm>
#include <unordered_map>

namespace voussoir {

std::vector<int> edge_rows_in(const Eigen::MatrixX2i& edges, const Eigen::MatrixX2i& reference, int num_vertices) {
  auto key = [num_vertices](int a, int b) {
    return static_cast<long long>(std::min(a, b)) * num_vertices + std::max(a, b);
  };
  std::unordered_map<long long, int> row_of;
  row_of.reserve(static_cast<size_t>(reference.rows()));
  for (Eigen::Index r = 0; r < reference.rows(); ++r) row_of.emplace(key(reference(r, 0), reference(r, 1)), static_cast<int>(r));
  std::vector<int> rows(static_cast<size_t>(edges.rows()), -1);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const auto it = row_of.find(key(edges(e, 0), edges(e, 1)));
    if (it != row_of.end()) rows[static_cast<size_t>(e)] = it->second;
  }
  return rows;
}

}  // namespace voussoir
