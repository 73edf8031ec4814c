#include "core/bestfit/start_force_diagram.h"

#include <string>

#include "core/bestfit/reciprocal_from_force_densities.h"

namespace voussoir {

Eigen::MatrixX2d start_force_diagram(const Eigen::MatrixX2d& plan, const std::vector<std::vector<int>>& faces,
                                     const Eigen::MatrixX2i& edges, const std::vector<bool>& supported,
                                     const Eigen::VectorXd& force_densities, const ForceDiagramTopology& topology) {
  if (force_densities.size() != edges.rows())
    throw StartForceDensitiesError("bestfit", "force_densities",
                                   "has " + std::to_string(force_densities.size()) + " entries for " +
                                       std::to_string(edges.rows()) + " edges",
                                   "give one force density per edge, or start from the least-squares diagrams");
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (topology.in_form[e] && !(force_densities(e) >= 0))
      throw StartForceDensitiesError("bestfit", "force_densities[" + std::to_string(e) + "]",
                                     "is negative or not a number, so it is no compression-only start",
                                     "give force densities >= 0, or start from the least-squares diagrams");
  const ReciprocalFromForceDensitiesResult start =
      reciprocal_from_force_densities(plan, faces, edges, supported, force_densities);
  if (!start.reciprocal || start.diagram.vertices.rows() != topology.num_dual_vertices())
    throw StartForceDensitiesError("bestfit", "force_densities", "cannot start the fit: " + start.reason,
                                   "start from the least-squares diagrams (drop \"start\"), or give the force "
                                   "densities the plan is in horizontal equilibrium under");
  return start.diagram.vertices;
}

}  // namespace voussoir
