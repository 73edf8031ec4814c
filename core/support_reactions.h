#pragma once
// Support reactions of a thrust network: the force each support exerts on
// the network, vertical and horizontal, from the force densities.
//
// Voussoir's convention (core/vertical_equilibrium.h; Panozzo et al. 2013
// Panozzo Eq. 4 and 7, Liu et al. 2013 Eq. 2): a bar ij in compression (q_ij > 0)
// pushes vertex i with q_ij (x_i - x_j), and the load F_i (positive
// downward) acts as (0, 0, -F_i). Equilibrium of a supported vertex i with
// its reaction R_i gives
//     R_i = sum_{j ~ i} q_ij (x_j - x_i) + (0, 0, F_i),
// so under gravity a vault's reactions point up and inward (the thrust the
// vault puts on its support is -R_i). Summed over all vertices the bar forces
// cancel, so sum_i R_i = (0, 0, sum_i F_i) minus the residual forces left at
// unsupported vertices: the reactions balance the total load exactly when
// the network is in equilibrium.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct SupportReactionsResult {
  Eigen::MatrixX3d reactions;        // #V by 3 reactions, zero rows at unsupported vertices
  Eigen::Vector3d total_reaction = Eigen::Vector3d::Zero();  // sum of the rows
  double total_load = 0;             // sum_i F_i over every vertex (supported too)
  // The largest |net force| at an unsupported vertex (bars plus load): what
  // the network lacks of equilibrium, and so of sum R = total load.
  double max_unsupported_residual = 0;
  int num_supports = 0;
};

// Inputs:
//   vertices: #V by 3 positions
//   edges: #E by 2 vertex indices; force_densities: #E (q > 0: compression)
//   loads: #V vertical loads, positive downward (empty: no loads)
//   supported: #V flags
// Output: the reactions and their totals (above).
SupportReactionsResult support_reactions(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX2i& edges,
                                         const Eigen::VectorXd& force_densities, const Eigen::VectorXd& loads,
                                         const std::vector<bool>& supported);

}  // namespace voussoir
