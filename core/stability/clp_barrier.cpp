#include "core/stability/clp_barrier.h"

#include <cholmod.h>
#include <coin/ClpCholeskyBase.hpp>
#include <coin/ClpEventHandler.hpp>
#include <coin/ClpInterior.hpp>
#include <coin/ClpSimplex.hpp>

#include <cstring>

namespace voussoir {
namespace {

// CLP's Cholesky with the fill-reducing permutation from CHOLMOD's analysis
// of the pattern of A D A^T (the same pattern CLP's own ordering sees).
class CholmodOrderedCholesky : public ClpCholeskyBase {
 public:
  explicit CholmodOrderedCholesky(ClpBarrierResult* figures) : figures_(figures) {}
  ClpCholeskyBase* clone() const override { return new CholmodOrderedCholesky(*this); }

  int order(ClpInterior* model) override {
    model_ = model;
    // CLP orders tiny problems without its minimum degree either.
    if (model->numberRows() <= 6) return ClpCholeskyBase::order(model);
    // The upper triangle of A D A^T by rows, diagonal first.
    if (preOrder(false, true, false)) return -1;
    permute_ = new int[numberRows_];
    permuteInverse_ = new int[numberRows_];
    const bool ordered = cholmod_permutation();
    delete[] choleskyRow_;
    choleskyRow_ = nullptr;
    delete[] choleskyStart_;
    choleskyStart_ = nullptr;
    if (!ordered) return 1;
    for (int k = 0; k < numberRows_; ++k) permuteInverse_[permute_[k]] = k;
    return 0;
  }

 private:
  // permute_[k] = the row in position k; false when CHOLMOD fails.
  bool cholmod_permutation() {
    cholmod_common common;
    cholmod_start(&common);
    common.nmethods = 3;
    common.method[0].ordering = CHOLMOD_AMD;
    common.method[1].ordering = CHOLMOD_METIS;
    common.method[2].ordering = CHOLMOD_NESDIS;
    common.postorder = 1;
    common.supernodal = CHOLMOD_SIMPLICIAL;
    cholmod_sparse pattern;
    std::memset(&pattern, 0, sizeof(pattern));
    // Row i's entries j >= i are column i of the lower triangle.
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
    cholmod_factor* factor = cholmod_analyze(&pattern, &common);
    const bool ok = factor != nullptr && common.status == CHOLMOD_OK;
    if (ok) {
      const int* perm = static_cast<const int*>(factor->Perm);
      for (int k = 0; k < numberRows_; ++k) permute_[k] = perm[k];
      figures_->factor_nonzeros = common.lnz;
      figures_->factor_flops = common.fl;
    }
    cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
    return ok;
  }

  ClpBarrierResult* figures_;
};

}  // namespace

ClpBarrierResult solve_clp_barrier(ClpSimplex& model, const ClpBarrierOptions& options) {
  ClpBarrierResult result;
  ClpInterior barrier;
  barrier.borrowModel(model);
  // The borrowed event handler still points at the simplex model.
  barrier.eventHandler()->setSimplex(nullptr);
  // As ClpSolve sets it for the barrier.
  if (barrier.numberRows() + barrier.numberColumns() > 10000) barrier.setMaximumBarrierIterations(1000);
  // The barrier owns it; kept to read the factor's size.
  ClpCholeskyBase* cholesky = options.ordering == ClpBarrierOptions::Ordering::Cholmod
                                  ? new CholmodOrderedCholesky(&result)
                                  : new ClpCholeskyBase();
  barrier.setCholesky(cholesky);
  barrier.scaling(0);
  barrier.primalDual();
  result.iterations = barrier.numberIterations();
  result.factor_entries = cholesky->size();
  barrier.returnModel(model);
  result.status = model.status();
  return result;
}

}  // namespace voussoir
