#pragma once
// CLP's primal-dual barrier (no presolve, no crossover) on a loaded model,
// with the normal equations A D A^T ordered by CHOLMOD instead of CLP's own
// minimum degree. The rigid-block LPs (rigid_block_lp.h) spend most of the
// barrier in that Cholesky factorisation; the ordering sets its fill, and
// CHOLMOD tries AMD, METIS and its nested dissection and keeps the least
// fill. CLP's own symbolic and numeric factorisation then run unchanged, so
// its handling of dropped (dependent) rows is kept. docs/stability.md.
// Internal to core/stability.

class ClpSimplex;

namespace voussoir {

struct ClpBarrierOptions {
  // CHOLMOD's best of AMD, METIS, NESDIS; or CLP's own ordering (as
  // ClpSolve::useBarrierNoCross does).
  enum class Ordering { Cholmod, Clp } ordering = Ordering::Cholmod;
  // CLP's own LDL^T in that ordering, or CHOLMOD's supernodal LL^T in the
  // least-fill ordering of its analysis (clp_supernodal_cholesky.h; the
  // ordering field is then unused).
  enum class Factorisation { Clp, CholmodSupernodal } factorisation = Factorisation::Clp;
};

struct ClpBarrierResult {
  // model.status() after the barrier: 0 optimal, 1 infeasible, other: stopped.
  int status = 0;
  int iterations = 0;
  // CHOLMOD's figures for the chosen ordering (0 with Ordering::Clp, and
  // with Factorisation::CholmodSupernodal when CLP's fallback made every
  // factorisation): nonzeros of the factor and flops of one factorisation.
  double factor_nonzeros = 0, factor_flops = 0;
  // Entries of the factor used: CLP's stored one with either ordering (its
  // dense trailing block counted whole: the ordering's fill as CLP sees
  // it), or CHOLMOD's supernodal one.
  double factor_entries = 0;
  // Factorisation::CholmodSupernodal: barrier iterations factorised by
  // CHOLMOD, and by CLP's own (a pivot CHOLMOD found not positive).
  int cholmod_factorisations = 0, clp_factorisations = 0;
};

// Inputs:
//   model    a ClpSimplex with its problem loaded; on return it holds the
//            barrier's primal and dual solution and status
//   options  the ordering
ClpBarrierResult solve_clp_barrier(ClpSimplex& model, const ClpBarrierOptions& options = {});

}  // namespace voussoir
