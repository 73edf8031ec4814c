#pragma once
// A side x side triangular lattice's Laplacian plus 1e-12 I, in AMD order
// with its upper triangle stored: a matrix shaped like the best-fit
// projector's P P^T (core/bestfit/parallel_projector.cpp orders and
// regularises it so), for test_subtree_parallel_solve and its benchmark.

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <vector>

namespace voussoir {

inline Eigen::SparseMatrix<double> ordered_lattice_matrix(int side) {
  const int n = side * side;
  std::vector<Eigen::Triplet<double>> triplets;
  auto link = [&](int a, int b, double w) {
    triplets.emplace_back(a, a, w), triplets.emplace_back(b, b, w);
    triplets.emplace_back(a, b, -w), triplets.emplace_back(b, a, -w);
  };
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const int v = i * side + j;
      if (j + 1 < side) link(v, v + 1, 1.0 + 0.01 * (v % 7));
      if (i + 1 < side) link(v, v + side, 1.0 + 0.02 * (v % 5));
      if (i + 1 < side && j + 1 < side) link(v, v + side + 1, 0.5);
    }
  for (int v = 0; v < n; ++v) triplets.emplace_back(v, v, 1e-12);  // singular Laplacian made definite, as P P^T
  Eigen::SparseMatrix<double> matrix(n, n);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse_order;
  Eigen::AMDOrdering<int>()(matrix, inverse_order);
  Eigen::SparseMatrix<double> ordered(n, n);
  ordered.selfadjointView<Eigen::Upper>() = matrix.selfadjointView<Eigen::Lower>().twistedBy(inverse_order.inverse());
  return ordered;
}

}  // namespace voussoir
