#include "core/bestfit/loads_jacobian.h"

#include <algorithm>
#include <cmath>

namespace voussoir {

LoadProbes load_probes(int num_vertices, const std::vector<std::vector<int>>& faces,
                       const std::vector<bool>& supported) {
  LoadProbes probes;
  probes.neighbours.assign(static_cast<size_t>(num_vertices), {});
  for (const std::vector<int>& face : faces)
    for (int v : face) probes.neighbours[v].insert(probes.neighbours[v].end(), face.begin(), face.end());
  for (int v = 0; v < num_vertices; ++v) {
    std::vector<int>& n = probes.neighbours[v];
    n.push_back(v);
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  // Greedy colouring: two columns conflict when some load depends on both,
  // i.e. the vertices are within two face neighbourhoods of each other.
  std::vector<int> colour(static_cast<size_t>(num_vertices), -1);
  std::vector<int> seen_at;  // seen_at[c] == v: colour c is taken near v
  for (int v = 0; v < num_vertices; ++v) {
    if (supported[v]) continue;
    for (int a : probes.neighbours[v])
      for (int b : probes.neighbours[a])
        if (colour[b] >= 0) {
          if (static_cast<size_t>(colour[b]) >= seen_at.size()) seen_at.resize(colour[b] + 1, -1);
          seen_at[colour[b]] = v;
        }
    int c = 0;
    while (static_cast<size_t>(c) < seen_at.size() && seen_at[c] == v) ++c;
    colour[v] = c;
    if (static_cast<size_t>(c) >= probes.groups.size()) probes.groups.resize(c + 1);
    probes.groups[c].push_back(v);
  }
  return probes;
}

Eigen::SparseMatrix<double> loads_jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& loads_of,
                                           const Eigen::VectorXd& heights, const Eigen::VectorXd& loads,
                                           const LoadProbes& probes) {
  const Eigen::Index n = heights.size();
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd probe = heights;
  for (const std::vector<int>& group : probes.groups) {
    for (int j : group) probe(j) = heights(j) + 1e-7 * (1 + std::abs(heights(j)));
    const Eigen::VectorXd changed = loads_of(probe);
    for (int j : group) {
      const double step = probe(j) - heights(j);
      for (int i : probes.neighbours[j]) entries.emplace_back(i, j, (changed(i) - loads(i)) / step);
      probe(j) = heights(j);
    }
  }
  Eigen::SparseMatrix<double> jacobian(n, n);
  jacobian.setFromTriplets(entries.begin(), entries.end());
  return jacobian;
}

}  // namespace voussoir
