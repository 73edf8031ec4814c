#pragma once
// Best-fit's last pass (Panozzo et al. 2013 Sec. 3, F_i = rho A_i,
// and Panozzo Eq. 1): the loads must be those of the surface they hold up. With the force
// densities w fixed, the plan of the unsupported vertices is put in exact
// horizontal equilibrium (Panozzo Eq. 3, the plan solve with the matrix of Eq. 14 and
// zero loads; it depends on w alone), then the loads F = G(F) = rho A(z(F))
// are iterated: first the plain loop F <- G(F), which settles at once on most
// surfaces; when it does not (mixed Voronoi cells switch formula where a
// triangle turns obtuse, so on a square grid split into right triangles the
// loop cycles with period 2 or 4), Newton-Krylov on G(F) - F
// (core/self_weight_equilibrium.h) from where the loop stopped. Loads that do
// not settle either way are reported with the residual each method reached.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/bestfit/fit_objective.h"
#include "core/progress.h"
#include "core/vertex_loads.h"

namespace voussoir {

struct SettleLoadsOptions {
  double density = 1;  // rho
  DualArea area_kind = DualArea::Voronoi;
  AreaMeasure area_measure = AreaMeasure::Surface;
  bool correct_plan = true;       // the plan solve of Panozzo Eq. 3 (off: the plan as given)
  int plain_rounds = 300;         // most rounds of the plain loop
  double plain_tolerance = 1e-14; // the plain loop stops below this relative load change
  // The plain loop hands over to Newton when after this many rounds the change
  // is still above newton_threshold (a cycle, or a slow contraction).
  int newton_after_rounds = 50;
  double newton_threshold = 1e-6;
  bool newton = true;       // false: the plain loop alone
  double tolerance = 1e-9;  // loads settled: relative change (plain) or residual (Newton) at most this
  ProgressCallback progress;  // fraction of the plain rounds, stage "last pass"; false cancels
};

struct SettleLoadsResult {
  bool settled = false;
  bool cancelled = false;
  std::string message;          // why not (with the figures), empty when settled
  int plain_rounds = 0;         // rounds of the plain loop
  double plain_change = 0;      // its last relative load change
  bool newton = false;          // Newton-Krylov ran
  int newton_solves = 0;        // its equilibrium solves
  double newton_residual = 0;   // its last relative load residual
  Eigen::VectorXd loads;        // #V loads the heights are in equilibrium with
};

// Inputs:  objective   the equilibrium solver of the form diagram (FitObjective)
//          faces       polygons (the load cells)
//          densities   #E force densities w (fixed)
//          supported   #V flags
//          support_heights  z at the plan positions (#V by 2 in, #V out; read at supports)
// In/out:  plan        #V by 2 plan positions (unsupported ones put in equilibrium)
//          heights     #V heights: the start, then the surface of the settled loads
SettleLoadsResult settle_loads(FitObjective& objective, const std::vector<std::vector<int>>& faces,
                               const Eigen::VectorXd& densities, const std::vector<bool>& supported,
                               const std::function<Eigen::VectorXd(const Eigen::MatrixX2d&)>& support_heights,
                               Eigen::MatrixX2d& plan, Eigen::VectorXd& heights,
                               const SettleLoadsOptions& options = {});

}  // namespace voussoir
