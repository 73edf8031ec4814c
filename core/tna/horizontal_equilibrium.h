#pragma once
// Horizontal equilibrium of a form diagram: its force diagram by
// least-squares parallelisation (Panozzo et al. 2013 Sec. 5.1, Eq. 11-13;
// core/bestfit/least_squares_reciprocal.h), the step RhinoVAULT and COMPAS
// TNA call horizontal equilibrium (horizontal_nodal).
//
// COMPAS's alpha (0-100) weighs the target direction of each edge pair,
//     t_e ~ (alpha/100) e_e/|e_e| + (1 - alpha/100) e*_e/|e*_e|,
// which is Panozzo Eq. 11 with beta = 1 - alpha/100: at 100 the targets are
// the form diagram's own directions (it does not move; the force diagram
// turns to it), at 0 the force diagram's. Supports and `fixed` vertices keep
// their plan position. The start is options.start or the initial dual; at
// alpha = 100 it is first replaced by the parallel force diagram nearest it
// (one projection, when it has no tension). The
// force densities of the result are
//     q_e = e*_e . e_e / |e_e|^2  (= |e*_e| / |e_e| once parallel; Lemma 1),
// with the force diagram at the scale of its start (for the initial dual,
// face barycentres rotated by +90 degrees: COMPAS's q = scale |e*| / |e| with
// scale 1).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/bestfit/force_diagram.h"
#include "core/progress.h"

namespace voussoir {

struct HorizontalOptions {
  double alpha = 100;           // 0-100, as COMPAS's horizontal_nodal
  double tolerance_deg = 0.01;  // stop when every pair is parallel within this
  int max_iterations = 20000;
  std::vector<int> fixed;       // vertices that keep their plan position, besides the supports
  // #D by 2 force diagram to start from (e.g. the scene's, of an earlier
  // run); empty: the initial dual (Panozzo Sec. 5.1). Used when it has the
  // topology's #D rows, otherwise InputError.
  Eigen::MatrixX2d start;
  ProgressCallback progress;    // false cancels
};

struct HorizontalResult {
  bool success = false;         // converged within max_iterations
  bool cancelled = false;
  std::string message;          // how far it got, when it did not converge
  int iterations = 0;
  double max_angle_deg = 0;     // largest angle between corresponding edges, degrees
  double largest_plan_move = 0; // largest distance a form-diagram vertex moved
  double seconds = 0;           // the whole step: topology, start, iterations
  Eigen::MatrixX2d plan;        // #V by 2 plan positions of the form diagram
  ForceDiagramTopology topology;
  Eigen::MatrixX2d force_diagram;   // #D by 2 positions of Gamma*, edges parallel to Gamma's
  Eigen::VectorXd force_densities;  // #E, q_e >= 0; 0 on supported edges and on edges of zero force
};

// plan: #V by 2; faces: CCW polygons; edges: #E by 2; supported: #V flags.
// Throws InputError (source "form diagram") when faces and edges do not make
// a force diagram (core/bestfit/force_diagram.h).
HorizontalResult horizontal_equilibrium(const Eigen::MatrixX2d& plan, const std::vector<std::vector<int>>& faces,
                                        const Eigen::MatrixX2i& edges, const std::vector<bool>& supported,
                                        const HorizontalOptions& options = {});

}  // namespace voussoir
