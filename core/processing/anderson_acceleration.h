#pragma once
// Anderson acceleration of a fixed-point map x -> g(x) = x + f(x) (Walker & Ni
// 2011, "Anderson acceleration for fixed-point iterations", Sec. 2, type II),
// the accelerator of Liu et al. 2013's Eq. 14 iteration in
// stress_potential_remeshing.h. From the last memory + 1 steps f_k and images
// g_k = x_k + f_k since the last restart:
//   gamma = argmin |f_k - dF gamma|,  x_{k+1} = g_k - dG gamma,
// dF, dG the differences of consecutive steps and images, oldest first.

#include <Eigen/Core>

namespace voussoir {

class AndersonAcceleration {
 public:
  // size: length of x; memory: differences kept (>= 0; 0 never extrapolates).
  AndersonAcceleration(Eigen::Index size, int memory);

  // Forgets the stored steps (the map changed, or a step was shortened).
  void restart() { stored_ = 0; }

  // Stores the step f taken at x (both `size`) and writes the extrapolated
  // next iterate into next. Returns false, next untouched, while fewer than two
  // steps are stored since the last restart or when the extrapolation is not finite.
  bool extrapolate(const Eigen::VectorXd& x, const Eigen::VectorXd& f, Eigen::VectorXd& next);

 private:
  int memory_;
  int stored_ = 0;  // steps stored since the last restart
  Eigen::MatrixXd history_f_, history_g_;  // ring buffers of memory + 1 columns
  Eigen::MatrixXd dF_, dG_;                // memory columns
};

}  // namespace voussoir
