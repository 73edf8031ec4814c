#pragma once
// Best-fit's start from given force densities (Panozzo et al. 2013 Sec. 5.1,
// instead of the least-squares diagrams of Panozzo Eq. 11-13): Gamma*
// integrated from them on the fixed plan (reciprocal_from_force_densities.h),
// which exists only when the plan is in horizontal equilibrium under them
// (Panozzo Eq. 3).

#include <Eigen/Core>
#include <vector>

#include "core/bestfit/force_diagram.h"
#include "core/input_error.h"

namespace voussoir {

// An error in the start's force densities, said of "bestfit": the scene job
// says it again of the file they came from.
class StartForceDensitiesError : public InputError {
 public:
  using InputError::InputError;
};

// Inputs:
//   plan             #V by 2 Gamma_+
//   faces            CCW in plan
//   edges            #E by 2
//   supported        #V flags
//   force_densities  #E start force densities (>= 0 on the edges of Gamma)
//   topology         Gamma*'s topology (force_diagram.h)
// Output: #D by 2 Gamma* vertices.
// Throws StartForceDensitiesError when there is not one per edge, one on an
// edge of Gamma is negative or not a number, or the plan is not in horizontal
// equilibrium under them.
Eigen::MatrixX2d start_force_diagram(const Eigen::MatrixX2d& plan, const std::vector<std::vector<int>>& faces,
                                     const Eigen::MatrixX2i& edges, const std::vector<bool>& supported,
                                     const Eigen::VectorXd& force_densities, const ForceDiagramTopology& topology);

}  // namespace voussoir
