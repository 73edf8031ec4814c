#pragma once
// Vertical equilibrium of a thrust network with given force densities.
//
// Panozzo et al. 2013, Eq. 4, 7 and 14; Liu et al. 2013, Eq. 2. Voussoir's
// sign convention (docs/scene-format.md): at every unsupported vertex i
//     sum_{j ~ i} q_ij (z_i - z_j) = F_i,
// with loads F_i positive downward, so a network under gravity rises above
// its supports. Supported heights are fixed. The reduced system
//     L_UU z_U = F_U - L_UB z_B
// is symmetric positive definite exactly when every unsupported vertex is
// joined to a support through edges of positive force density; it is
// factorised with CHOLMOD (LLT, AMD ordering, simplicial or supernodal by the
// flops per nonzero of the factor), refined by one
// step of iterative refinement, and the symbolic analysis is kept so that an
// editing loop that changes only force densities or loads pays for the
// numeric factorisation alone; a solve with the force densities of the last
// factorisation (a self-weight iteration: only the loads change) reuses it.
// A large network whose plan is given to analyze() is solved instead by
// conjugate gradients preconditioned by core/two_level_cg.h (the plan's cells
// as aggregates) to a relative residual of 1e-8, then refined by CG solves
// of the correction to 1e-4 until every vertex's relative residual is within
// 1e-10 (one step on the COMPAS grids; docs/compas.md has the figures). The
// factorisation stays for a second solve with the same force densities and
// whenever CG stops short or misses that.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace voussoir {

struct VerticalEquilibriumResult {
  bool success = false;
  std::string message;          // why it failed, when it failed
  Eigen::VectorXd heights;      // #V solved z (supports keep their input z)
  Eigen::VectorXd residuals;    // #V sum_j q_ij (z_i - z_j) - F_i; 0 at supports
  double max_residual = 0;      // max_i |residual_i| over unsupported i
  // max_i |residual_i| / max(|F_i|, 1e-6 max_k |F_k|): residual over load;
  // vertices carrying no load are measured against a millionth of the
  // largest load, so round-off at unloaded vertices is not divided by zero.
  double max_relative_residual = 0;
  int num_unsupported = 0;
  int cg_iterations = 0;        // conjugate-gradient iterations of the solve; 0 when it was factorised
};

// Residuals of the equilibrium equation for given heights, computed edge by
// edge (independently of any assembled matrix).
//   edges: #E by 2; force_densities: #E; loads, heights: #V
//   returns #V residuals, zero at supported vertices
Eigen::VectorXd vertical_equilibrium_residuals(const Eigen::MatrixX2i& edges,
                                               const Eigen::VectorXd& force_densities,
                                               const Eigen::VectorXd& loads,
                                               const Eigen::VectorXd& heights,
                                               const std::vector<bool>& supported);

// max_i |residual_i| / max(|F_i|, 1e-6 max_k |F_k|) over unsupported i (the
// absolute residual when there is no load anywhere): VerticalEquilibriumResult's
// max_relative_residual for given residuals.
double max_relative_residual(const Eigen::VectorXd& residuals, const Eigen::VectorXd& loads,
                             const std::vector<bool>& supported);

// The largest max_relative_residual of a solved surface. Beyond it the heights
// do not balance the loads (round-off swamped the solve, e.g. force densities
// of 1e308 beside tiny ones), so the scene jobs (equilibrium, from-weights)
// report a numerical failure instead of writing them.
constexpr double kMaxRelativeResidual = 1e-6;

// Throws NumericalFailure naming `source` and `what` (the job) with the
// residual reached when max_relative_residual > kMaxRelativeResidual.
void check_relative_residual(double max_relative_residual, const std::string& source, const std::string& what);

// The first unsupported vertex whose connected part of the network (through
// edges with force density > 0) holds no support, or -1 when there is none.
int first_unsupported_floating_vertex(int num_vertices, const Eigen::MatrixX2i& edges,
                                      const Eigen::VectorXd& force_densities,
                                      const std::vector<bool>& supported);

struct VerticalEquilibriumSolverOptions {
  // Conjugate gradients from this many unknowns on, when analyze() is given the plan.
  int iterative_from_unknowns = 10000;
  double iterative_tolerance = 1e-8;   // relative residual |b - A z| / |b| of the first CG solve
  double refinement_tolerance = 1e-4;  // the same of a refinement step's correction
  int max_refinements = 2;             // refinement steps before the factorisation takes over
  int aggregate_size = 8;              // unknowns per coarse aggregate (core/two_level_cg.h)
  int max_iterations = 500;            // per CG solve; then the factorisation
};

class VerticalEquilibriumSolver {
 public:
  explicit VerticalEquilibriumSolver(const VerticalEquilibriumSolverOptions& options = {});
  ~VerticalEquilibriumSolver();
  VerticalEquilibriumSolver(VerticalEquilibriumSolver&&) noexcept;
  VerticalEquilibriumSolver& operator=(VerticalEquilibriumSolver&&) noexcept;

  // Builds the sparsity pattern of L_UU and its symbolic factorisation.
  // Call again whenever the edges or the set of supports change.
  //   edges: #E by 2 vertex indices; supported: #V flags
  //   plan:  #V by 2 plan positions, or null: with it, a network of at least
  //          options.iterative_from_unknowns unknowns is solved by CG (above)
  void analyze(int num_vertices, const Eigen::MatrixX2i& edges, const std::vector<bool>& supported,
               const Eigen::MatrixX2d* plan = nullptr);

  // Numeric factorisation with these force densities (kept from the last
  // solve when they are the same), then the solve.
  //   force_densities: #E (>= 0); loads: #V; heights: #V, read at supports
  VerticalEquilibriumResult solve(const Eigen::VectorXd& force_densities, const Eigen::VectorXd& loads,
                                  const Eigen::VectorXd& heights);

  bool analyzed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-shot convenience: analyze + solve.
VerticalEquilibriumResult solve_vertical_equilibrium(const Eigen::MatrixX2i& edges,
                                                     const std::vector<bool>& supported,
                                                     const Eigen::VectorXd& force_densities,
                                                     const Eigen::VectorXd& loads,
                                                     const Eigen::VectorXd& heights);

}  // namespace voussoir
