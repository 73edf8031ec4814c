#include "core/stability/clp_supernodal_cholesky.h"

#include <coin/ClpCholeskyBase.hpp>
#include <coin/ClpInterior.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/stability/clp_barrier.h"
#include "core/stability/clp_grouped_matrix.h"
#include "core/stability/serial_openmp.h"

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

// Values of the lower triangle of P (A D A^T + diag(s)) P^T in a fixed CSC
// pattern, formed per column group (clp_grouped_matrix.h).
class GroupedNormalMatrix {
 public:
  // pattern: CSC lower triangle of the permuted matrix, rows sorted (the
  // diagonal first in each column); row r of A is row position[r] there.
  void build(const ClpMatrixBase& a, const cholmod_sparse& pattern, const int* position_of_row) {
    const int* p = static_cast<const int*>(pattern.p);
    const int* i = static_cast<const int*>(pattern.i);
    // The entry of rows r, s of A in the pattern.
    auto position = [&](int r, int s) {
      const int u = position_of_row[r], v = position_of_row[s], c = std::min(u, v);
      return static_cast<int>(std::lower_bound(i + p[c], i + p[c + 1], std::max(u, v)) - i);
    };
    groups_ = find_column_groups(a);
    // A row listed twice in a column would lose the cross term of its two
    // entries below; the rigid-block LPs list each row once (rigid_block_lp.cpp).
    if (!groups_.rows_ascending)
      throw std::logic_error("GroupedNormalMatrix: a column of the LP lists a row twice or out of order");
    target_offsets_.clear();
    targets_.clear();
    // m (m + 1) / 2 positions per group, by column of the group's triangle.
    for (const ColumnGroup& g : groups_.groups) {
      target_offsets_.push_back(static_cast<int>(targets_.size()));
      const int m = g.row_count, *r = groups_.rows.data() + g.row_offset;
      for (int u = 0; u < m; ++u)
        for (int v = u; v < m; ++v) targets_.push_back(position(r[u], r[v]));
    }
    sum_.assign(static_cast<size_t>(groups_.largest) * (groups_.largest + 1) / 2, 0.0);
  }

  // x = the pattern's values of A diag(d) A^T; the diagonal left to the caller.
  void form(const ClpMatrixBase& a, const double* d, double* x, size_t entries) {
    const CoinBigIndex* start = a.getVectorStarts();
    const double* element = a.getElements();
    std::fill(x, x + entries, 0.0);
    for (size_t k = 0; k < groups_.groups.size(); ++k) {
      const ColumnGroup& g = groups_.groups[k];
      const int m = g.row_count, n = m * (m + 1) / 2;
      std::fill(sum_.begin(), sum_.begin() + n, 0.0);
      for (int c = g.first_column; c < g.end_column; ++c) add_outer_product(element + start[c], d[c], m, sum_.data());
      const int* t = targets_.data() + target_offsets_[k];
      for (int j = 0; j < n; ++j) x[t[j]] += sum_[j];
    }
  }

 private:
  ColumnGroups groups_;
  std::vector<int> target_offsets_, targets_;
  std::vector<double> sum_;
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
    // The factor is of the permuted matrix (natural ordering).
    double* b = static_cast<double*>(b_->x);
    for (int r = 0; r < numberRows_; ++r) b[permuteInverse_[r]] = region[r];
    const SerialOpenMp serial;
    cholmod_solve2(CHOLMOD_A, factor_, b_, nullptr, &x_, nullptr, &y_, &e_, &common_);
    const double* x = static_cast<const double*>(x_->x);
    for (int r = 0; r < numberRows_; ++r) region[r] = x[permuteInverse_[r]];
  }

 private:
  // CHOLMOD's supernodal analysis of the pattern from preOrder (least fill
  // of its orderings), that ordering in permute_; then normal_ = the lower
  // triangle of the permuted pattern, analysed again in its natural order,
  // so that cholmod_factorize takes it as it is (for a permuted factor it
  // transposes A D A^T on every factorisation).
  bool order_pattern() override {
    const int n = numberRows_;
    cholmod_sparse lower = lower_pattern();
    // Its transpose, the upper triangle with rows sorted, is what is analysed.
    cholmod_sparse* upper = cholmod_transpose(&lower, 0, &common_);
    if (upper == nullptr) return false;
    choose_least_fill_orderings(common_);
    {
      // Its parallel regions, if any, on this thread (serial_openmp.h).
      const SerialOpenMp serial;
      factor_ = cholmod_analyze(upper, &common_);
    }
    const bool analysed = factor_ != nullptr && common_.status == CHOLMOD_OK;
    if (analysed) {
      std::copy_n(static_cast<const int*>(factor_->Perm), n, permute_);
      for (int k = 0; k < n; ++k) permuteInverse_[permute_[k]] = k;
      figures_->factor_nonzeros = common_.lnz;
      figures_->factor_flops = common_.fl;
      // P A P^T, stored as the lower triangle (the opposite one); then its
      // rows sorted (the diagonal first), which the permuted transpose leaves not.
      normal_ = cholmod_ptranspose(upper, 0, permute_, nullptr, 0, &common_);
      if (normal_ != nullptr && !cholmod_sort(normal_, &common_)) cholmod_free_sparse(&normal_, &common_);
    }
    cholmod_free_factor(&factor_, &common_);
    cholmod_free_sparse(&upper, &common_);
    b_ = cholmod_zeros(n, 1, CHOLMOD_REAL, &common_);
    if (normal_ == nullptr || b_ == nullptr || normal_->stype >= 0) return false;
    if (!cholmod_sparse_xtype(CHOLMOD_REAL, normal_, &common_)) return false;
    common_.nmethods = 1;
    common_.method[0].ordering = CHOLMOD_NATURAL;
    common_.postorder = 0;
    {
      const SerialOpenMp serial;
      factor_ = cholmod_analyze(normal_, &common_);
    }
    if (factor_ == nullptr || common_.status != CHOLMOD_OK) return false;
    grouped_.build(*model_->clpMatrix(), *normal_, permuteInverse_);
    return true;
  }

  bool factorize_by_cholmod() {
    const SerialOpenMp serial;
    return cholmod_factorize(normal_, factor_, &common_) && common_.status == CHOLMOD_OK;
  }

  // normal_ = the lower triangle of P (A D A^T + diag(slack D + delta^2 +
  // CLP's perturbation)) P^T, as ClpCholeskyBase::factorize forms it; false
  // when a row would be dropped before factorising (a diagonal below 1e-20
  // of the largest entry).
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
    // diagonal, the first entry of each column.
    double largest = 1e-20;
    for (int r = 0; r < numberRows_; ++r) {
      double& d = x[p[permuteInverse_[r]]];
      d += diagonal[columns + r] + delta2;
      largest = std::max(largest, std::abs(d));
    }
    for (int r = 0; r < numberRows_; ++r) {
      double& d = x[p[permuteInverse_[r]]];
      if (!(d > largest * 1e-20)) return false;
      d += perturbation;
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
