#include "core/stability/clp_barrier.h"

#include "core/stability/clp_grouped_matrix.h"
#include "core/stability/clp_supernodal_cholesky.h"

#include <cholmod.h>
#include <coin/ClpCholeskyBase.hpp>
#include <coin/ClpEventHandler.hpp>
#include <coin/ClpInterior.hpp>
#include <coin/ClpSimplex.hpp>

#include <memory>


namespace voussoir {
namespace {

// CLP's Cholesky with the fill-reducing permutation from CHOLMOD's analysis
// of the pattern of A D A^T (the same pattern CLP's own ordering sees).
class CholmodOrderedCholesky : public PatternOrderedCholesky {
 public:
  explicit CholmodOrderedCholesky(ClpBarrierResult* figures) : figures_(figures) {}
  ClpCholeskyBase* clone() const override { return new CholmodOrderedCholesky(*this); }

 private:
  // permute_[k] = the row in position k; false when CHOLMOD fails.
  bool order_pattern() override {
    cholmod_common common;
    cholmod_start(&common);
    choose_least_fill_orderings(common);
    common.supernodal = CHOLMOD_SIMPLICIAL;
    cholmod_sparse pattern = lower_pattern();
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
  ClpCholeskyBase* cholesky = options.factorisation == ClpBarrierOptions::Factorisation::CholmodSupernodal
                                  ? new_supernodal_cholesky(&result)
                              : options.ordering == ClpBarrierOptions::Ordering::Cholmod
                                  ? new CholmodOrderedCholesky(&result)
                                  : new ClpCholeskyBase();
  barrier.setCholesky(cholesky);
  // The barrier's products by column group (the same values, fewer memory
  // passes); returnModel hands back the model's own matrix.
  std::unique_ptr<GroupedClpMatrix> grouped;
  if (const auto* packed = dynamic_cast<const ClpPackedMatrix*>(barrier.clpMatrix()); packed) {
    grouped = std::make_unique<GroupedClpMatrix>(*packed);
    barrier.replaceMatrix(grouped.get(), false);
  }
  barrier.scaling(0);
  try {
    barrier.primalDual();
  } catch (...) {
    // Hand the model back first: the barrier must not outlive `grouped`
    // pointing at it, nor delete the borrowed arrays.
    barrier.returnModel(model);
    throw;
  }
  result.iterations = barrier.numberIterations();
  // CLP's stored factor, or CHOLMOD's supernodal one.
  const bool supernodal = options.factorisation == ClpBarrierOptions::Factorisation::CholmodSupernodal;
  if (supernodal && result.cholmod_factorisations == 0) {
    // CLP's fallback factorised every iteration: no CHOLMOD factor was made.
    result.factor_nonzeros = result.factor_flops = 0;
  }
  result.factor_entries = supernodal && result.cholmod_factorisations > 0 ? result.factor_nonzeros : cholesky->size();
  barrier.returnModel(model);
  result.status = model.status();
  return result;
}

}  // namespace voussoir
