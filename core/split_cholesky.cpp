#include "core/split_cholesky.h"

#include <cholmod.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <thread>
#include <vector>

namespace voussoir {
namespace {

// Runs f(1) on a second thread and f(0) on this one; an exception of either
// is thrown here once both are done.
template <class F>
void on_both_sides(F&& f) {
  std::exception_ptr failures[2];
  auto run = [&](int side) {
    try {
      f(side);
    } catch (...) {
      failures[side] = std::current_exception();
    }
  };
  std::thread other(run, 1);
  run(0);
  other.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

// The graph of a lower triangle: neighbours of each unknown, both ways.
struct Graph {
  std::vector<int> start, neighbours;
};

Graph graph_of(const SplitCholesky::SparseMatrix& lower) {
  const int n = static_cast<int>(lower.cols());
  const int* p = lower.outerIndexPtr();
  const int* rows = lower.innerIndexPtr();
  Graph g;
  g.start.assign(static_cast<size_t>(n) + 1, 0);
  for (int c = 0; c < n; ++c)
    for (int k = p[c]; k < p[c + 1]; ++k)
      if (rows[k] != c) {
        ++g.start[rows[k] + 1];
        ++g.start[c + 1];
      }
  for (int c = 0; c < n; ++c) g.start[c + 1] += g.start[c];
  g.neighbours.resize(static_cast<size_t>(g.start[n]));
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (int c = 0; c < n; ++c)
    for (int k = p[c]; k < p[c + 1]; ++k)
      if (rows[k] != c) {
        g.neighbours[fill[rows[k]]++] = c;
        g.neighbours[fill[c]++] = rows[k];
      }
  return g;
}

// Breadth-first levels from `root` (-1 where not reached); returns the
// number of levels.
int bfs_levels(const Graph& g, int root, std::vector<int>& level) {
  level.assign(g.start.size() - 1, -1);
  std::vector<int> queue{root};
  level[root] = 0;
  for (size_t head = 0; head < queue.size(); ++head) {
    const int v = queue[head];
    for (int k = g.start[v]; k < g.start[v + 1]; ++k)
      if (level[g.neighbours[k]] < 0) {
        level[g.neighbours[k]] = level[v] + 1;
        queue.push_back(g.neighbours[k]);
      }
  }
  return level[queue.back()] + 1;
}

}  // namespace

struct SplitCholesky::Impl {
  // One side: its interior unknowns and the separator, factorised together
  // with the separator last.
  struct Side {
    std::vector<int> rows;           // global unknowns: the interior, then the separator in `separator` order
    int interior = 0;
    cholmod_common common;
    cholmod_sparse* matrix = nullptr;  // lower triangle in the side's numbering
    std::vector<int> value_source;     // per entry of `matrix`: its value's index in the whole matrix
    cholmod_factor* factor = nullptr;  // simplicial LL^T
    std::vector<int> separator_at;     // elimination position interior + t -> index into `separator`
    Eigen::MatrixXd lambda;            // |S| by |S|: L's separator block, in elimination order
    Eigen::MatrixXd update;            // Lambda Lambda^T, in elimination order (lower part)

    Side() { cholmod_start(&common); }
    ~Side() {
      cholmod_free_factor(&factor, &common);
      cholmod_free_sparse(&matrix, &common);
      cholmod_finish(&common);
    }
    Side(const Side&) = delete;
    Side& operator=(const Side&) = delete;
  };

  int n = 0;
  std::vector<int> separator;              // global unknowns of S
  std::vector<std::pair<int, int>> separator_entries;  // (value index in the whole matrix, a * |S| + b) with a >= b
  mutable Side sides[2];  // solve() uses each side's CHOLMOD workspace
  Eigen::LLT<Eigen::MatrixXd> schur;

  bool build_side(const SparseMatrix& lower, const std::vector<int>& side_of, int s);
  bool factorize_side(const SparseMatrix& lower, int s);
};

SplitCholesky::SplitCholesky() : impl_(std::make_unique<Impl>()) {}
SplitCholesky::~SplitCholesky() = default;
SplitCholesky::SplitCholesky(SplitCholesky&&) noexcept = default;
SplitCholesky& SplitCholesky::operator=(SplitCholesky&&) noexcept = default;

int SplitCholesky::separator_size() const { return static_cast<int>(impl_->separator.size()); }

// The side's matrix in its own numbering (interior, then separator), CAMD's
// ordering with the separator constrained last, and the symbolic analysis.
bool SplitCholesky::Impl::build_side(const SparseMatrix& lower, const std::vector<int>& side_of, int s) {
  Side& side = sides[s];
  std::vector<int> local(static_cast<size_t>(n), -1);
  side.rows.clear();
  for (int r = 0; r < n; ++r)
    if (side_of[r] == s) {
      local[r] = static_cast<int>(side.rows.size());
      side.rows.push_back(r);
    }
  side.interior = static_cast<int>(side.rows.size());
  for (int r : separator) {
    local[r] = static_cast<int>(side.rows.size());
    side.rows.push_back(r);
  }
  const int size = static_cast<int>(side.rows.size());
  // Entries (local row >= local column) with their source, column by column.
  std::vector<std::vector<std::pair<int, int>>> columns(static_cast<size_t>(size));
  const int* p = lower.outerIndexPtr();
  const int* rows = lower.innerIndexPtr();
  for (int c = 0; c < n; ++c) {
    if (local[c] < 0) continue;
    for (int k = p[c]; k < p[c + 1]; ++k) {
      if (local[rows[k]] < 0) continue;
      const int a = local[rows[k]], b = local[c];
      columns[std::min(a, b)].emplace_back(std::max(a, b), k);
    }
  }
  size_t entries = 0;
  for (auto& column : columns) {
    std::sort(column.begin(), column.end());
    entries += column.size();
  }
  side.matrix = cholmod_allocate_sparse(size, size, entries, 1, 1, -1, CHOLMOD_REAL, &side.common);
  if (!side.matrix) return false;
  int* mp = static_cast<int*>(side.matrix->p);
  int* mi = static_cast<int*>(side.matrix->i);
  side.value_source.clear();
  side.value_source.reserve(entries);
  mp[0] = 0;
  for (int c = 0; c < size; ++c) {
    for (const auto& [row, source] : columns[c]) {
      mi[side.value_source.size()] = row;
      side.value_source.push_back(source);
    }
    mp[c + 1] = static_cast<int>(side.value_source.size());
  }
  std::vector<int> constraint(static_cast<size_t>(size), 0), order(static_cast<size_t>(size));
  std::fill(constraint.begin() + side.interior, constraint.end(), 1);
  if (!cholmod_camd(side.matrix, nullptr, 0, constraint.data(), order.data(), &side.common)) return false;
  side.common.nmethods = 1;
  side.common.method[0].ordering = CHOLMOD_GIVEN;
  side.common.postorder = 0;  // keeps the separator last
  side.common.supernodal = CHOLMOD_SIMPLICIAL;
  side.common.final_asis = 0;
  side.common.final_ll = 1;
  side.factor = cholmod_analyze_p(side.matrix, order.data(), nullptr, 0, &side.common);
  if (!side.factor) return false;
  const int* perm = static_cast<const int*>(side.factor->Perm);
  side.separator_at.resize(separator.size());
  for (size_t t = 0; t < separator.size(); ++t) {
    const int at = perm[side.interior + static_cast<int>(t)];
    if (at < side.interior) return false;
    side.separator_at[t] = at - side.interior;
  }
  return true;
}

bool SplitCholesky::analyze(const SparseMatrix& lower, const SplitCholeskyOptions& options) {
  Impl& s = *impl_;
  s.n = static_cast<int>(lower.cols());
  s.separator.clear();
  if (s.n < 8) return false;
  const Graph g = graph_of(lower);
  // A pseudo-peripheral root: the farthest unknown from the farthest of 0.
  std::vector<int> level;
  bfs_levels(g, 0, level);
  if (std::count(level.begin(), level.end(), -1) > 0) return false;  // not connected
  const int root = static_cast<int>(std::max_element(level.begin(), level.end()) - level.begin());
  const int num_levels = bfs_levels(g, root, level);
  std::vector<int> count(static_cast<size_t>(num_levels), 0);
  for (int l : level) ++count[l];
  // The level that balances the unknowns before it against those after it.
  int best = -1;
  long long before = 0, best_gap = -1;
  for (int l = 0; l < num_levels; ++l) {
    const long long after = s.n - before - count[l];
    const long long gap = std::abs(after - before);
    if (best < 0 || gap < best_gap) {
      best = l;
      best_gap = gap;
    }
    before += count[l];
  }
  long long smaller = 0;
  for (int l = 0; l < best; ++l) smaller += count[l];
  smaller = std::min(smaller, static_cast<long long>(s.n) - smaller - count[best]);
  if (count[best] > options.max_separator_per_sqrt_unknowns * std::sqrt(static_cast<double>(s.n)) ||
      smaller < options.min_side_fraction * s.n)
    return false;

  std::vector<int> side_of(static_cast<size_t>(s.n));
  for (int r = 0; r < s.n; ++r) {
    side_of[r] = level[r] < best ? 0 : level[r] > best ? 1 : 2;
    if (side_of[r] == 2) s.separator.push_back(r);
  }
  const int m = static_cast<int>(s.separator.size());
  std::vector<int> index_in_separator(static_cast<size_t>(s.n), -1);
  for (int t = 0; t < m; ++t) index_in_separator[s.separator[t]] = t;
  s.separator_entries.clear();
  const int* p = lower.outerIndexPtr();
  const int* rows = lower.innerIndexPtr();
  for (int c = 0; c < s.n; ++c)
    if (index_in_separator[c] >= 0)
      for (int k = p[c]; k < p[c + 1]; ++k)
        if (index_in_separator[rows[k]] >= 0) {
          const int a = index_in_separator[rows[k]], b = index_in_separator[c];
          s.separator_entries.emplace_back(k, std::max(a, b) * m + std::min(a, b));
        }
  bool built[2] = {false, false};
  on_both_sides([&](int side) { built[side] = s.build_side(lower, side_of, side); });
  if (!built[0] || !built[1]) {
    s.separator.clear();
    return false;
  }
  return true;
}

// The side's numeric factorisation and its separator block Lambda Lambda^T.
bool SplitCholesky::Impl::factorize_side(const SparseMatrix& lower, int s) {
  Side& side = sides[s];
  const double* values = lower.valuePtr();
  double* x = static_cast<double*>(side.matrix->x);
  for (size_t k = 0; k < side.value_source.size(); ++k) x[k] = values[side.value_source[k]];
  if (!cholmod_factorize(side.matrix, side.factor, &side.common) || side.common.status != CHOLMOD_OK ||
      side.factor->minor < side.factor->n)
    return false;
  const int m = static_cast<int>(separator.size());
  const int* lp = static_cast<const int*>(side.factor->p);
  const int* li = static_cast<const int*>(side.factor->i);
  const int* lnz = static_cast<const int*>(side.factor->nz);
  const double* lx = static_cast<const double*>(side.factor->x);
  side.lambda.setZero(m, m);
  for (int j = 0; j < m; ++j) {
    const int column = side.interior + j;
    for (int k = lp[column]; k < lp[column] + lnz[column]; ++k) side.lambda(li[k] - side.interior, j) = lx[k];
  }
  side.update.setZero(m, m);
  side.update.selfadjointView<Eigen::Lower>().rankUpdate(side.lambda);
  return true;
}

bool SplitCholesky::factorize(const SparseMatrix& lower) {
  Impl& s = *impl_;
  bool done[2] = {false, false};
  on_both_sides([&](int side) { done[side] = s.factorize_side(lower, side); });
  if (!done[0] || !done[1]) return false;
  // T = Lambda_0 Lambda_0^T + Lambda_1 Lambda_1^T - C, in the separator's order.
  const int m = static_cast<int>(s.separator.size());
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(m, m);
  for (const Impl::Side& side : s.sides)
    for (int b = 0; b < m; ++b)
      for (int a = b; a < m; ++a) {
        const int i = side.separator_at[a], j = side.separator_at[b];
        t(std::max(i, j), std::min(i, j)) += side.update(a, b);
      }
  const double* values = lower.valuePtr();
  for (const auto& [source, at] : s.separator_entries) t(at / m, at % m) -= values[source];
  s.schur.compute(t);  // reads the lower triangle
  return s.schur.info() == Eigen::Success;
}

Eigen::VectorXd SplitCholesky::solve(const Eigen::VectorXd& b) const {
  const Impl& s = *impl_;
  const int m = static_cast<int>(s.separator.size());
  Eigen::VectorXd x(s.n);
  Eigen::VectorXd forward[2], reduced[2];
  cholmod_dense* work[2] = {nullptr, nullptr};
  // Forward: L_i [c_i; g_i] = P_i [b_i; 0]; the separator's right-hand side
  // gains Lambda_i g_i (= -W_i^T c_i).
  on_both_sides([&](int side_index) {
    Impl::Side& side = s.sides[side_index];
    const int size = static_cast<int>(side.rows.size());
    const int* perm = static_cast<const int*>(side.factor->Perm);
    cholmod_dense* rhs = cholmod_zeros(size, 1, CHOLMOD_REAL, &side.common);
    double* y = static_cast<double*>(rhs->x);
    for (int t = 0; t < size; ++t)
      if (perm[t] < side.interior) y[t] = b(side.rows[perm[t]]);
    work[side_index] = cholmod_solve(CHOLMOD_L, side.factor, rhs, &side.common);
    cholmod_free_dense(&rhs, &side.common);
    const double* c = static_cast<const double*>(work[side_index]->x);
    const Eigen::VectorXd g = Eigen::Map<const Eigen::VectorXd>(c + side.interior, m);
    const Eigen::VectorXd lg = side.lambda.triangularView<Eigen::Lower>() * g;
    reduced[side_index] = Eigen::VectorXd::Zero(m);
    for (int a = 0; a < m; ++a) reduced[side_index](side.separator_at[a]) = lg(a);
  });
  Eigen::VectorXd r(m);
  for (int t = 0; t < m; ++t) r(t) = b(s.separator[t]) + reduced[0](t) + reduced[1](t);
  const Eigen::VectorXd xs = s.schur.solve(r);
  for (int t = 0; t < m; ++t) x(s.separator[t]) = xs(t);
  // Backward: L_i^T [x_i; x_S] = [c_i; Lambda_i^T x_S].
  on_both_sides([&](int side_index) {
    Impl::Side& side = s.sides[side_index];
    const int size = static_cast<int>(side.rows.size());
    const int* perm = static_cast<const int*>(side.factor->Perm);
    Eigen::VectorXd d(m);
    for (int a = 0; a < m; ++a) d(a) = xs(side.separator_at[a]);
    double* u = static_cast<double*>(work[side_index]->x);
    Eigen::Map<Eigen::VectorXd>(u + side.interior, m) = side.lambda.transpose().triangularView<Eigen::Upper>() * d;
    cholmod_dense* v = cholmod_solve(CHOLMOD_Lt, side.factor, work[side_index], &side.common);
    cholmod_free_dense(&work[side_index], &side.common);
    const double* values = static_cast<const double*>(v->x);
    for (int t = 0; t < size; ++t)
      if (perm[t] < side.interior) x(side.rows[perm[t]]) = values[t];
    cholmod_free_dense(&v, &side.common);
  });
  return x;
}

}  // namespace voussoir
