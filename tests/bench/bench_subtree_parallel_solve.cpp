// Benchmark: solves with an LDL^T factor of a plan-mesh matrix (a triangular
// lattice's Laplacian + 1e-12 I in AMD order, as the best-fit projector
// orders P P^T), Eigen's SimplicialLDLT against subtree_parallel_solve.h on
// one thread and on two, side by side in one run; every solve's result is
// checked to be the same bits as Eigen's.
//   bench_subtree_parallel_solve [SOLVES [SIDE...]]   (default 300; 70 100 140)

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/bestfit/subtree_parallel_solve.h"
#include "tests/support/ordered_lattice_matrix.h"

namespace {

using Factor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>;


template <typename Solve>
double microseconds_per_solve(int solves, const Eigen::VectorXd& rhs, const Eigen::VectorXd& expected, Solve solve,
                              bool& same) {
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < solves; ++k) {
    const Eigen::VectorXd x = solve(rhs);
    same = same && std::memcmp(x.data(), expected.data(), sizeof(double) * static_cast<size_t>(x.size())) == 0;
  }
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / solves;
}

}  // namespace

int main(int argc, char** argv) {
  const int solves = argc > 1 ? std::atoi(argv[1]) : 300;
  std::vector<int> sides;
  for (int k = 2; k < argc; ++k) sides.push_back(std::atoi(argv[k]));
  if (sides.empty()) sides = {70, 100, 140};
  std::printf("| rows | nnz(L) | top share | jobs | Eigen (us) | subtrees, 1 thread (us) | subtrees, 2 threads (us) | "
              "Eigen / 2 threads | same bits |\n|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const int side : sides) {
    const Eigen::SparseMatrix<double> matrix = voussoir::ordered_lattice_matrix(side);
    Factor factor(matrix);
    const voussoir::SubtreeParallelSolve parallel(factor.matrixL().nestedExpression(), factor.vectorD());
    const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(matrix.rows(), -1, 1).array().sin();
    const Eigen::VectorXd expected = factor.solve(rhs);
    bool same = true;
    const double eigen = microseconds_per_solve(solves, rhs, expected, [&](const Eigen::VectorXd& b) {
      return Eigen::VectorXd(factor.solve(b));
    }, same);
    const double one = microseconds_per_solve(solves, rhs, expected, [&](const Eigen::VectorXd& b) {
      return parallel.solve(b, 1);
    }, same);
    const double two = microseconds_per_solve(solves, rhs, expected, [&](const Eigen::VectorXd& b) {
      return parallel.solve(b, 2);
    }, same);
    std::printf("| %lld | %lld | %.3f | %d | %.0f | %.0f | %.0f | %.2fx | %s |\n",
                static_cast<long long>(matrix.rows()), static_cast<long long>(factor.matrixL().nestedExpression().nonZeros()),
                parallel.top_share(), parallel.jobs(), eigen, one, two, eigen / two, same ? "yes" : "NO");
  }
  return 0;
}
