#pragma once
// Relaxed openings: the plan of a form diagram relaxed by the force density
// method (Schek 1974) so that every unsupported opening curves inward by a
// target sag, the starting geometry of RhinoVAULT / COMPAS TNA's
// relax_boundary_openings. With force density 1 on inner edges and q_c on
// the edges of opening c, the plan solves
//     sum_j q_ij (x_i - x_j) = 0   at every free vertex,  supports (and fixed vertices) held,
// one linear solve per coordinate (core/vertical_equilibrium.h with no load).
// An opening is a chain of open edges (core/bestfit/force_diagram.h) between
// two supports; its sag is the largest distance of its vertices from the
// chord joining them, over the chord's length. The sag falls as q_c grows
// (a taut opening is straight), so each q_c is found by the secant method on
// log sag against log q_c, all openings at once.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/bestfit/force_diagram.h"

namespace voussoir {

struct RelaxOpeningsOptions {
  double sag = 0.1;          // target sag over chord
  double tolerance = 1e-9;   // |sag - target| <= tolerance x target for every opening
  int max_iterations = 100;  // relaxations
  std::vector<int> fixed;    // vertices held besides the supports
};

struct RelaxOpeningsResult {
  bool success = false;
  std::string message;       // which opening did not reach its sag, and how far it got
  int iterations = 0;        // relaxations (two linear solves each)
  int openings = 0;          // chains between two supports
  int unsupported_loops = 0; // open loops with fewer than two supports: relaxed with q = 1, no target
  std::vector<double> sags;              // per opening, reached
  std::vector<double> force_densities;   // per opening, q_c
  std::vector<int> chains;               // per opening, its chain in the topology
  double max_sag_error = 0;              // max |sag - target| / target
  Eigen::MatrixX2d plan;                 // #V by 2 relaxed plan
  Eigen::VectorXd edge_force_densities;  // #E: 1 inside, q_c on opening c
};

// plan: #V by 2; edges: #E by 2; supported: #V flags; topology of the form
// diagram (its chains are the openings).
RelaxOpeningsResult relax_openings(const Eigen::MatrixX2d& plan, const Eigen::MatrixX2i& edges,
                                   const std::vector<bool>& supported, const ForceDiagramTopology& topology,
                                   const RelaxOpeningsOptions& options = {});

}  // namespace voussoir
