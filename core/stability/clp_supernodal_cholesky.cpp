#include "core/stability/clp_supernodal_cholesky.h"

#include <coin/ClpCholeskyBase.hpp>
#include <coin/ClpInterior.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/stability/clp_barrier.h"

namespace voussoir {

void choose_least_fill_orderings(cholmod_common& common) {
  common.nmethods = 3;
  common.method[0].ordering = CHOLMOD_AMD;
  common.method[1].ordering = CHOLMOD_METIS;
  common.method[2].ordering = CHOLMOD_NESDIS;
  common.postorder = 1;
}

cholmod_sparse PatternOrderedCholesky::lower_pattern() const {
  cholmod_sparse pattern;
  std::memset(&pattern, 0, sizeof(pattern));
  pattern.nrow = pattern.ncol = static_cast<size_t>(numberRows_);
  pattern.nzmax = static_cast<size_t>(choleskyStart_[numberRows_]);
  pattern.p = choleskyStart_;
  pattern.i = choleskyRow_;
  pattern.stype = -1;
  pattern.itype = CHOLMOD_INT;
  pattern.xtype = CHOLMOD_PATTERN;
  pattern.dtype = CHOLMOD_DOUBLE;
  pattern.sorted = 0;
  pattern.packed = 1;
  return pattern;
}

int PatternOrderedCholesky::order(ClpInterior* model) {
  model_ = model;
  small_ = model->numberRows() <= 6;
  if (small_) return ClpCholeskyBase::order(model);
  if (preOrder(false, true, false)) return -1;
  permute_ = new int[numberRows_];
  permuteInverse_ = new int[numberRows_];
  const bool ordered = order_pattern();
  delete[] choleskyRow_;
  choleskyRow_ = nullptr;
  delete[] choleskyStart_;
  choleskyStart_ = nullptr;
  if (!ordered) return 1;
  for (int k = 0; k < numberRows_; ++k) permuteInverse_[permute_[k]] = k;
  return 0;
}

namespace {

// CHOLMOD's supernodal numeric factorisation opens OpenMP regions of a fixed
// 4 threads (zeroing and assembling supernodes): on a machine shared with
// other work their wake-ups cost more than the loops. While one lives, no
// region of the process is active (OpenMP's max-active-levels 0), then the
// setting is restored. Looked up at run time: nothing when the process has
// no OpenMP runtime. The setting is the process's: LPs are solved one at a
// time (two threads saving and restoring it could leave it at 0).
class SerialOpenMp {
 public:
  SerialOpenMp() {
    if (!functions().found()) return;
    saved_ = functions().get();
    functions().set(0);
  }
  ~SerialOpenMp() {
    if (functions().found()) functions().set(saved_);
  }
  SerialOpenMp(const SerialOpenMp&) = delete;
  SerialOpenMp& operator=(const SerialOpenMp&) = delete;

 private:
  struct Functions {
    int (*get)() = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
    void (*set)(int) = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
    bool found() const { return get != nullptr && set != nullptr; }
  };
  // Looked up once: a lookup per factorisation and solve was 1 % of the barrier.
  static const Functions& functions() {
    static const Functions looked_up;
    return looked_up;
  }
  int saved_ = 0;
};

// sum[(u, v)] += w e_u e_v for v >= u, row by row of the upper triangle; M
// fixed for the common sizes (12 rows: a contact between two free blocks, 6:
// with a support) so that the compiler unrolls it.
template <int M>
void add_outer_product(const double* e, double w, double* sum) {
  for (int u = 0; u < M; ++u) {
    const double we = w * e[u];
    for (int v = u; v < M; ++v) *sum++ += we * e[v];
  }
}

void add_outer_product(const double* e, double w, int m, double* sum) {
  if (m == 12) return add_outer_product<12>(e, w, sum);
  if (m == 6) return add_outer_product<6>(e, w, sum);
  for (int u = 0; u < m; ++u) {
    const double we = w * e[u];
    for (int v = u; v < m; ++v) *sum++ += we * e[v];
  }
}

// Consecutive columns of A with the same rows, and where each entry of their
// dense outer-product sum goes in the upper triangle of A D A^T (CHOLMOD stype 1).
struct ColumnGroup {
  int first_column = 0, end_column = 0;
  int rows = 0;          // m rows, listed at row_offset
  int row_offset = 0;    // into GroupedNormalMatrix::rows
  int target_offset = 0;  // m (m + 1) / 2 positions into ::targets, by column of the triangle
};

// Values of the upper triangle of A D A^T + diag(s) in a fixed CSC pattern.
class GroupedNormalMatrix {
 public:
  // pattern: CSC upper triangle, rows sorted (the diagonal last in each column).
  void build(const ClpMatrixBase& a, const cholmod_sparse& pattern) {
    const CoinBigIndex* start = a.getVectorStarts();
    const int* length = a.getVectorLengths();
    const int* row = a.getIndices();
    const int* p = static_cast<const int*>(pattern.p);
    const int* i = static_cast<const int*>(pattern.i);
    // The entry (r, c), r <= c, of the pattern.
    auto position = [&](int r, int c) {
      return static_cast<int>(std::lower_bound(i + p[c], i + p[c + 1], r) - i);
    };
    groups_.clear();
    rows_.clear();
    targets_.clear();
    for (int c = 0; c < a.getNumCols(); ++c) {
      const int m = length[c];
      if (m == 0) continue;
      const int* r = row + start[c];
      if (!groups_.empty()) {
        ColumnGroup& last = groups_.back();
        if (last.end_column == c && last.rows == m && std::equal(r, r + m, rows_.begin() + last.row_offset)) {
          last.end_column = c + 1;
          continue;
        }
      }
      ColumnGroup g;
      g.first_column = c;
      g.end_column = c + 1;
      g.rows = m;
      g.row_offset = static_cast<int>(rows_.size());
      g.target_offset = static_cast<int>(targets_.size());
      rows_.insert(rows_.end(), r, r + m);
      for (int u = 0; u < m; ++u)
        for (int v = u; v < m; ++v) targets_.push_back(position(std::min(r[u], r[v]), std::max(r[u], r[v])));
      groups_.push_back(g);
      largest_ = std::max(largest_, m);
    }
    sum_.assign(static_cast<size_t>(largest_) * (largest_ + 1) / 2, 0.0);
  }

  // x = the pattern's values of A diag(d) A^T; the diagonal left to the caller.
  void form(const ClpMatrixBase& a, const double* d, double* x, size_t entries) {
    const CoinBigIndex* start = a.getVectorStarts();
    const double* element = a.getElements();
    std::fill(x, x + entries, 0.0);
    for (const ColumnGroup& g : groups_) {
      const int m = g.rows, n = m * (m + 1) / 2;
      std::fill(sum_.begin(), sum_.begin() + n, 0.0);
      for (int c = g.first_column; c < g.end_column; ++c) add_outer_product(element + start[c], d[c], m, sum_.data());
      const int* t = targets_.data() + g.target_offset;
      for (int k = 0; k < n; ++k) x[t[k]] += sum_[k];
    }
  }

 private:
  std::vector<ColumnGroup> groups_;
  std::vector<int> rows_, targets_;
  std::vector<double> sum_;
  int largest_ = 0;
};

// ClpCholeskyBase with CHOLMOD's supernodal factor; CLP's own symbolic
// factorisation (in the same ordering) is made for the fallback when first
// needed.
class SupernodalCholesky : public PatternOrderedCholesky {
 public:
  explicit SupernodalCholesky(ClpBarrierResult* figures) : figures_(figures) {
    cholmod_start(&common_);
    common_.print = 0;
    common_.supernodal = CHOLMOD_SUPERNODAL;
    common_.quick_return_if_not_posdef = 1;
  }
  ~SupernodalCholesky() override {
    cholmod_free_factor(&factor_, &common_);
    cholmod_free_sparse(&normal_, &common_);
    cholmod_free_dense(&b_, &common_);
    cholmod_free_dense(&x_, &common_);
    cholmod_free_dense(&y_, &common_);
    cholmod_free_dense(&e_, &common_);
    cholmod_finish(&common_);
  }
  SupernodalCholesky(const SupernodalCholesky&) = delete;
  SupernodalCholesky& operator=(const SupernodalCholesky&) = delete;
  // ClpInterior clones only a Cholesky it copies with the model; a fresh one
  // orders again.
  ClpCholeskyBase* clone() const override { return new SupernodalCholesky(figures_); }

  // CLP's symbolic factorisation only when its factorisation is first needed.
  int symbolic() override {
    if (!small_) return 0;
    clp_symbolic_done_ = true;
    return ClpCholeskyBase::symbolic();
  }

  int factorize(const double* diagonal, int* rowsDropped) override {
    if (small_ || !form_normal_matrix(diagonal) || !factorize_by_cholmod()) {
      using_clp_ = true;
      ++figures_->clp_factorisations;
      if (!clp_symbolic_done_ && ClpCholeskyBase::symbolic()) return -1;
      clp_symbolic_done_ = true;
      return ClpCholeskyBase::factorize(diagonal, rowsDropped);
    }
    using_clp_ = false;
    ++figures_->cholmod_factorisations;
    // Nothing dropped (what CLP's factorize reports when its last one dropped rows).
    const int was_dropped = numberRowsDropped_;
    std::fill(rowsDropped, rowsDropped + numberRows_, 0);
    std::memset(rowsDropped_, 0, numberRows_);
    numberRowsDropped_ = 0;
    // CLP's ratio of the largest to the least pivot of L D L^T.
    const double rcond = cholmod_rcond(factor_, &common_);
    choleskyCondition_ = rcond > 0 ? 1 / rcond : 1e300;
    status_ = 0;
    return was_dropped ? -2 : 0;
  }

  void solve(double* region) override {
    if (using_clp_) return ClpCholeskyBase::solve(region);
    std::memcpy(b_->x, region, sizeof(double) * numberRows_);
    const SerialOpenMp serial;
    cholmod_solve2(CHOLMOD_A, factor_, b_, nullptr, &x_, nullptr, &y_, &e_, &common_);
    std::memcpy(region, x_->x, sizeof(double) * numberRows_);
  }

 private:
  // The pattern from preOrder as the upper triangle in normal_ (what
  // cholmod_factorize permutes with one transpose; the lower takes two),
  // CHOLMOD's supernodal analysis of it (least fill of its orderings), that
  // ordering in permute_.
  bool order_pattern() override {
    const int n = numberRows_;
    cholmod_sparse lower = lower_pattern();
    // Its transpose: the upper triangle, rows sorted; then values.
    normal_ = cholmod_transpose(&lower, 0, &common_);
    b_ = cholmod_zeros(n, 1, CHOLMOD_REAL, &common_);
    if (normal_ == nullptr || b_ == nullptr || normal_->stype <= 0) return false;
    if (!cholmod_sparse_xtype(CHOLMOD_REAL, normal_, &common_)) return false;
    choose_least_fill_orderings(common_);
    {
      // Its parallel regions would start the threads that then spin idle.
      const SerialOpenMp serial;
      factor_ = cholmod_analyze(normal_, &common_);
    }
    if (factor_ == nullptr || common_.status != CHOLMOD_OK) return false;
    std::copy_n(static_cast<const int*>(factor_->Perm), n, permute_);
    figures_->factor_nonzeros = common_.lnz;
    figures_->factor_flops = common_.fl;
    grouped_.build(*model_->clpMatrix(), *normal_);
    return true;
  }

  bool factorize_by_cholmod() {
    const SerialOpenMp serial;
    return cholmod_factorize(normal_, factor_, &common_) && common_.status == CHOLMOD_OK;
  }

  // normal_ = the upper triangle of A D A^T + diag(slack D + delta^2 + CLP's perturbation), as
  // ClpCholeskyBase::factorize forms it; false when a row would be dropped
  // before factorising (a diagonal below 1e-20 of the largest entry).
  bool form_normal_matrix(const double* diagonal) {
    const int columns = model_->clpMatrix()->getNumCols();
    double* x = static_cast<double*>(normal_->x);
    const int* p = static_cast<const int*>(normal_->p);
    const size_t entries = static_cast<size_t>(p[numberRows_]);
    grouped_.form(*model_->clpMatrix(), diagonal, x, entries);
    const double delta2 = model_->delta() * model_->delta();
    double perturbation = model_->diagonalPerturbation() * model_->diagonalNorm();
    if (perturbation > 1.0) perturbation = 1.0;
    // The largest entry of a positive semidefinite matrix is on its
    // diagonal, the last entry of each column.
    double largest = 1e-20;
    for (int r = 0; r < numberRows_; ++r) {
      x[p[r + 1] - 1] += diagonal[columns + r] + delta2;
      largest = std::max(largest, std::abs(x[p[r + 1] - 1]));
    }
    for (int r = 0; r < numberRows_; ++r) {
      if (!(x[p[r + 1] - 1] > largest * 1e-20)) return false;
      x[p[r + 1] - 1] += perturbation;
    }
    return true;
  }

  ClpBarrierResult* figures_;
  cholmod_common common_;
  cholmod_sparse* normal_ = nullptr;
  cholmod_factor* factor_ = nullptr;
  cholmod_dense *b_ = nullptr, *x_ = nullptr, *y_ = nullptr, *e_ = nullptr;
  GroupedNormalMatrix grouped_;
  bool using_clp_ = false, clp_symbolic_done_ = false;
};

}  // namespace

ClpCholeskyBase* new_supernodal_cholesky(ClpBarrierResult* figures) { return new SupernodalCholesky(figures); }

}  // namespace voussoir
