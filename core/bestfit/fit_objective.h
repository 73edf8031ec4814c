#pragma once
// The best-fit energy and its analytic gradient (Panozzo et al. 2013 Eq. 14,
// 18 and the Appendix). With loads p and target heights h fixed for a step,
//     K(w) z_U = p_U - K_UB(w) z_B,   K = C_U^T D_w C_U              (14)
//     f(w) = |z_U(w) - h_U|^2                                        (18)
//     grad f = -2 (C lambda) o (C z),  K lambda = z_U - h_U          (Appendix)
// (lambda = 0 at supports) so the gradient costs one adjoint solve with the
// factorisation the forward solve already made. The matrix pattern is analysed
// once (CHOLMOD, symbolic analysis kept); each evaluation pays one numeric
// factorisation. Voussoir's sign convention: sum_j w_ij (z_i - z_j) = F_i.
// The Gauss-Newton products J v and J^T u (J = dz_U/dw) reuse the same
// factorisation.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

namespace voussoir {

class FitObjective {
 public:
  // edges: #E by 2 (edges not in Gamma get w = 0 and never enter K);
  // supported: #V flags.
  FitObjective(int num_vertices, const Eigen::MatrixX2i& edges, const std::vector<bool>& supported);
  ~FitObjective();

  // Numeric factorisation with these force densities, then the forward solve.
  //   force_densities #E; loads #V; heights #V (read at supports)
  // Returns false when K is not positive definite.
  bool set_force_densities(const Eigen::VectorXd& force_densities, const Eigen::VectorXd& loads,
                           const Eigen::VectorXd& heights);
  // New loads or support heights with the force densities of the last
  // factorisation: the solve alone, no factorisation.
  bool resolve(const Eigen::VectorXd& loads, const Eigen::VectorXd& heights);
  // #V heights of the last solve (supports as given).
  const Eigen::VectorXd& heights() const;
  // f of the last solve against #V targets (only unsupported entries count).
  double energy(const Eigen::VectorXd& targets) const;
  // #E gradient of f at the last solve (one adjoint solve). With
  // loads_jacobian (#V by #V dp/dz, loads_jacobian.h) the loads follow the
  // heights: the adjoint solves (K - dp/dz)^T lambda = z - H, by the fixed
  // point lambda <- K^-1 (z - H + (dp/dz)^T lambda) (one solve a round, at
  // most kAdjointRounds; it converges where the loads settle).
  static constexpr int kAdjointRounds = 30;
  Eigen::VectorXd gradient(const Eigen::VectorXd& targets,
                           const Eigen::SparseMatrix<double>* loads_jacobian = nullptr) const;
  // K^{-1} b for a #V right-hand side (read at unsupported rows; 0 at supports).
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const;
  // (K - dp/dz)^-T b by the fixed point of gradient() (K^-1 b without loads_jacobian).
  Eigen::VectorXd adjoint(const Eigen::VectorXd& rhs, const Eigen::SparseMatrix<double>* loads_jacobian) const;
  // J v (#V, zero at supports) and J^T u (#E) with J = dz/dw at the last solve.
  Eigen::VectorXd jacobian_times(const Eigen::VectorXd& direction) const;
  Eigen::VectorXd jacobian_transpose_times(const Eigen::VectorXd& vertex_values) const;
  const std::vector<bool>& supported() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace voussoir
