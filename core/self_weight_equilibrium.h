#pragma once
// Self-weight that follows the surface: loads F = F0 + rho A(z), with A the
// vertex dual areas measured on the surface the loads hold up (Panozzo et al.
// 2013 Sec. 3, F_i = rho A_i with rho the density times the thickness; the
// self-weight iteration of COMPAS TNA's vertical_from_q with density > 0).
// The loads are the unknowns of the fixed point F = G(F),
//     G(F) = F0 + rho A(x, y, heights(F)),
// heights(F) being one equilibrium solve (Panozzo Eq. 4, 7; or the solve to a
// height, core/tna/scene_vertical.h). The plain iteration F <- G(F) can cycle:
// G's Jacobian has eigenvalues far below -1 where mixed Voronoi cells of
// near-degenerate surface triangles trade area between two vertices
// (docs/tna.md, "Why the plain loop cycles"). Newton's method on
// R(F) = G(F) - F solves those modes instead of amplifying them: after two
// plain steps, each Newton step solves J d = -R by GMRES with J v the finite
// difference (R(F + h v) - R(F)) / h (Jacobian-free Newton-Krylov, Knoll and
// Keyes 2004), then backtracks until |R| falls. J - I is the identity plus
// the few modes the plain loop gets wrong, so GMRES needs few products.

#include <Eigen/Core>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/progress.h"
#include "core/vertex_loads.h"

namespace voussoir {

enum class SelfWeightMethod {
  Plain,   // F <- G(F) (COMPAS's loop; cycles on the grids of docs/tna.md)
  Newton,  // Jacobian-free Newton-Krylov with backtracking (default)
};

struct SelfWeightOptions {
  double density = 1;                      // rho: weight per unit surface area
  DualArea area_kind = DualArea::Voronoi;  // triangles' cells; polygons use midpoint cells either way
  // Stop when max_i |G(F)_i - F_i| <= tolerance max_i |G(F)_i| over unsupported i.
  double tolerance = 1e-9;
  int max_iterations = 500;  // equilibrium solves (every evaluation of G, Newton's products included)
  SelfWeightMethod method = SelfWeightMethod::Newton;
  int krylov_dimension = 40;  // most GMRES products per Newton step
  // Called after every accepted iterate with the share of the way, in orders
  // of magnitude, from the first residual to the tolerance; false cancels.
  ProgressCallback progress;
};

struct SelfWeightResult {
  bool converged = false;
  bool cancelled = false;     // the progress callback asked to stop (message: cancelled_message() ...)
  std::string message;        // how far it got when it did not converge
  int iterations = 0;         // equilibrium solves
  int newton_steps = 0;
  double load_residual = 0;   // the last relative residual of the loads against the surface
  std::vector<double> residuals;  // per accepted iterate
  Eigen::VectorXd loads;      // #V loads the heights are in equilibrium with
  Eigen::VectorXd heights;    // #V heights(loads)
};

// Heights of the network for these #V loads (supports at their fixed
// heights). May throw (InputError, NumericalFailure); the error passes through.
using HeightsForLoads = std::function<Eigen::VectorXd(const Eigen::VectorXd& loads)>;

// Iterates the loads to the surface they produce.
//   vertices: #V by 3, x and y the plan; z the start surface
//   faces: polygons (the load cells); supported: #V flags (their loads are not iterated)
//   fixed_loads: #V loads F0 added to the self-weight (zeros for none)
SelfWeightResult iterate_self_weight(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces,
                                     const std::vector<bool>& supported, const Eigen::VectorXd& fixed_loads,
                                     const HeightsForLoads& heights_for_loads, const SelfWeightOptions& options);

// report.self_weight: density, area, method, tolerance, iterations, newton_steps, load_residual.
nlohmann::json self_weight_report(const SelfWeightOptions& options, const SelfWeightResult& result);

}  // namespace voussoir
