#pragma once
// Self-weight that follows the surface: loads F_i = F0_i + rho t_i A_i(z),
// with A the vertex dual areas measured on the surface the loads hold up and
// t a per-vertex thickness (Panozzo et al. 2013 Sec. 3, F_i = rho A_i with rho
// the density times the thickness; COMPAS TNA's LoadUpdater, t_i times its
// density, in vertical_from_q with density > 0). Without a thickness t = 1 and
// rho is the weight per unit area. The loads are the unknowns of F = G(F),
//     G(F) = F0 + rho t A(x, y, heights(F)),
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
  double density = 1;                      // rho: weight per unit volume (x t), or per unit area without t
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
//   thickness: #V t_i >= 0, or empty for t = 1 everywhere
SelfWeightResult iterate_self_weight(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces,
                                     const std::vector<bool>& supported, const Eigen::VectorXd& fixed_loads,
                                     const Eigen::VectorXd& thickness, const HeightsForLoads& heights_for_loads,
                                     const SelfWeightOptions& options);

// report.self_weight: density, thickness ("per vertex" with thickness_min and
// thickness_max, or "none"), area, method, tolerance, iterations,
// newton_steps, load_residual. thickness: as iterate_self_weight's.
nlohmann::json self_weight_report(const SelfWeightOptions& options, const SelfWeightResult& result,
                                  const Eigen::VectorXd& thickness);

}  // namespace voussoir
