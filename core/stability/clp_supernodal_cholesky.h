#pragma once
// CLP's barrier with its normal equations A D A^T factorised by CHOLMOD's
// supernodal LL^T instead of CLP's own left-looking LDL^T
// (ClpCholeskyBase::factorizePart2). The rigid-block LP's normal matrix has
// the block adjacency pattern in 6 x 6 blocks (6 rows per free block), so its
// supernodes are dense and BLAS does the work. A D A^T is formed per column
// group: the columns of one contact share their rows, so each group adds
// one small dense outer-product sum, scattered by indices computed once,
// straight into the lower triangle of the permuted matrix P A D A^T P^T,
// which CHOLMOD factorises as it is (natural ordering: no transpose).
// When CHOLMOD finds the matrix not positive definite (a dependent row
// whose pivot vanishes), CLP's own factorisation takes that iteration, with
// its handling of dropped rows. docs/stability.md. Internal to core/stability.

#include <cholmod.h>
#include <coin/ClpCholeskyBase.hpp>

namespace voussoir {

struct ClpBarrierResult;

// CHOLMOD's orderings to try, keeping the least fill: AMD, METIS, NESDIS.
void choose_least_fill_orderings(cholmod_common& common);

// A ClpCholeskyBase ordered from the pattern of A D A^T: order() hands its
// lower triangle by columns (choleskyStart_, choleskyRow_; diagonal first)
// to order_pattern(), which fills permute_, then frees it for CLP's
// symbolic factorisation. Problems of at most 6 rows take CLP's own order()
// (as CLP skips its minimum degree on them), with small_ set.
class PatternOrderedCholesky : public ClpCholeskyBase {
 public:
  int order(ClpInterior* model) override;

 protected:
  virtual bool order_pattern() = 0;
  // That lower triangle's pattern as CHOLMOD's (a view: no copy, nothing to free).
  cholmod_sparse lower_pattern() const;
  bool small_ = false;
};

// A new Cholesky for ClpInterior::setCholesky (which owns it); `figures`
// (which must outlive it) receives the factor's size, flops, and how many
// factorisations CHOLMOD and CLP did.
ClpCholeskyBase* new_supernodal_cholesky(ClpBarrierResult* figures);

}  // namespace voussoir
