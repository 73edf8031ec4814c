#pragma once
// Interactive, unconstrained weight editing (Liu et al. 2013 Sec. 5 and 6:
// "editing is possible in milliseconds; the computation involves only edge
// flipping ... and sparse linear equation solution"), for the viewer.
// The session keeps the regular triangulation, its topology and the
// equilibrium solver's symbolic factorisation between edits: each edit flips
// from the previous triangulation (core/processing/weighted_edge_flips.h),
// recomputes the Hodge stars (Liu Eq. 5) and solves vertical equilibrium (Eq. 2).
// The Cholesky factor (CHOLMOD) of an earlier equilibrium matrix is reused as
// the preconditioner of conjugate gradients started from the previous
// heights; a small edit converges in a few iterations, also after edge flips
// (the unknowns stay the same). The factor is rebuilt only when CG needs more
// than 25 iterations, i.e. after the weights drifted far from the factored state.
//
// Scope: scenes whose boundary vertices are all supported (Liu Fig. 5, 11 and the
// editing inset); boundary segments with unsupported vertices need the
// segment points for their boundary force densities: use edit_weights
// (core/processing/weight_editing.h), which goes through mesh_from_weights.

#include <Eigen/Core>
#include <string>
#include <vector>

#include <memory>

#include "core/processing/power_mesh.h"
#include "core/processing/weight_editing.h"
#include "core/scene.h"

namespace voussoir {

class WeightEditSession {
 public:
  // scene: faces = its regular triangulation (triangles) holding every vertex
  // (no hidden vertex: flips cannot bring one back), weights, loads, supports
  // covering the boundary. Throws InputError otherwise.
  explicit WeightEditSession(const Scene& scene, const std::string& source = "scene");

  // Applies #V weights. On rejection (a vertex would be hidden, equilibrium
  // failed) the session keeps its previous state and result.success is false.
  WeightEditResult set_weights(const Eigen::VectorXd& weights);

  // Writes weights, faces, edges, force_densities and heights (z) into the scene.
  void store(Scene& scene) const;

  const Eigen::VectorXd& weights() const { return mesh_.w; }
  const Eigen::MatrixX3i& triangles() const { return mesh_.F; }
  const Eigen::MatrixX2i& edges() const { return mesh_.topology.edges; }
  const Eigen::VectorXd& force_densities() const { return mesh_.hodge_star; }
  const Eigen::VectorXd& heights() const { return heights_; }
  int factorisations() const;
  // Times the equilibrium matrix's sparsity pattern was built: once, then
  // only when a flip brings an edge the pattern has never held.
  int pattern_builds() const;
  int last_cg_iterations() const;
  double relative_residual() const;  // max |sum_j q_ij (z_i - z_j) - F_i| / max |F| now (one O(E) pass)

  WeightEditSession(WeightEditSession&&) noexcept;
  WeightEditSession& operator=(WeightEditSession&&) noexcept;
  ~WeightEditSession();

 private:
  struct Solver;
  PowerMesh mesh_;
  Eigen::MatrixX3i triangle_neighbors_;  // #F by 3 adjacency of mesh_.F (weighted_edge_flips.h)
  std::vector<bool> supported_;
  Eigen::VectorXd loads_, heights_;
  std::unique_ptr<Solver> solver_;
};

}  // namespace voussoir
