#pragma once
// A weighted plan triangulation with the quantities every processing loop of
// Liu et al. 2013 Sec. 4-5 reads: edge topology, Hodge stars (Eq. 5, the signed
// force densities), power-cell areas (Liu Eq. 7), and heights from vertical
// equilibrium (Liu Eq. 2) with a solver that keeps its symbolic factorisation
// while the edge set is unchanged.

#include <Eigen/Core>
#include <vector>

#include "core/power/hodge_star.h"
#include "core/vertical_equilibrium_cache.h"

namespace voussoir {

struct PowerMesh {
  Eigen::MatrixX2d V;               // #V by 2 plan positions
  Eigen::VectorXd w;                // #V power weights
  Eigen::MatrixX3i F;               // #F by 3 CCW triangles
  TriangleEdgeTopology topology;    // edges of F
  Eigen::VectorXd hodge_star;       // #E (Liu Eq. 5) aligned with topology.edges
  Eigen::VectorXd power_cell_areas; // #V (Liu Eq. 7; meaningful at interior vertices)
};

// Recomputes topology, Hodge stars and power-cell areas from V, w, F.
void update_power_mesh(PowerMesh& mesh);
// Recomputes Hodge stars and areas only (F unchanged since the last update).
void update_power_mesh_weights(PowerMesh& mesh);

// #V flags: vertex on a boundary edge of the triangulation.
std::vector<bool> boundary_vertex_mask(const TriangleEdgeTopology& topology, int num_vertices);

// The vertices a processing loop moves (Liu Sec. 4.2-4.3): neither on the
// boundary of mesh's triangulation nor supported (#V flags).
struct FreeVertices {
  std::vector<bool> is_free;  // #V
  std::vector<int> index;     // #V: position in list, -1 when not free
  std::vector<int> list;      // the free vertices in index order
};
FreeVertices free_vertices(const PowerMesh& mesh, const std::vector<bool>& supported);

// Mean, minimum, maximum, and relative standard deviation (std / mean) of values at flagged entries.
struct SpreadStatistics {
  double mean = 0, minimum = 0, maximum = 0, relative_std = 0;
};
SpreadStatistics spread_statistics(const Eigen::VectorXd& values, const std::vector<bool>& include);

// Heights of the thrust network whose force densities are the Hodge stars.
// Re-analyses the sparsity pattern only when the edge set changed.
class PowerMeshEquilibrium {
 public:
  // supported: #V flags; loads: #V; heights: #V (read at supports).
  VerticalEquilibriumResult solve(const PowerMesh& mesh, const std::vector<bool>& supported,
                                  const Eigen::VectorXd& loads, const Eigen::VectorXd& heights);
  int analyses() const { return solver_.analyses(); }

 private:
  CachedVerticalEquilibriumSolver solver_;
};

}  // namespace voussoir
