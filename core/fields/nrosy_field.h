#pragma once
// A smooth N-RoSy direction field on a plan triangle mesh M (Panozzo et al.
// 2013 Sec. 4.2): one angle theta_t per triangle minimising Panozzo Eq. 8
//   E = (1 - alpha) sum_(i,j) (theta_i + kappa_ij + 2 pi p_ij / N - theta_j)^2
// plus the soft constraints of Panozzo Eq. 9
//   + alpha sum_soft omega_i (theta_i - theta_bar_i)^2
// subject to the hard constraints of Panozzo Eq. 10, theta_k = theta_bar_k.
// N = 4: the cross field that guides the form diagram; N = 2: a line field
// (the blocks' pattern orientation, Panozzo Sec. 6).
//
// M lies in the plane, so all triangles share the frame of the +x axis and
// kappa_ij = 0. Instead of MIQ's greedy rounding the field is found by the
// globally optimal relaxation of Knoppel et al. 2013: u_t = exp(i N theta_t),
// minimise (1 - alpha) sum |u_i - u_j|^2 + alpha sum omega_i |u_i - u_bar_i|^2
// (which is N^2 E for small angle differences) with the hard faces as known
// values: one sparse Cholesky factorisation of the free faces' block (Eigen
// SimplicialLDLT, CHOLMOD supernodal on large meshes, two-level CG on the
// largest; kappa = 0 makes it real), solved for the real and imaginary
// parts, then normalised. With
// nothing hard-constrained and no soft weight, every constant field is a
// minimiser (the smallest eigenvector of the dual Laplacian is constant) and
// theta = 0 is returned. The period jumps are
// then rounded (p_ij = round(N (theta_j - theta_i) / 2 pi)) and, with them
// fixed, Panozzo Eq. 8 is a quadratic whose minimiser is solved with the same
// factorisation; rounding and solving repeat until no jump changes, so the
// angles are a minimiser of Panozzo Eq. 8 for the reported jumps.
//
// Singularities: at an interior vertex the matched angle differences summed
// counter-clockwise around it are (index_numerator / N) 2 pi.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/fields/mesh_edges.h"
#include "core/fields/plan_mesh.h"

namespace voussoir {

// Directional constraints per triangle (angles in radians from +x, any
// representative of the N directions).
struct FieldConstraints {
  std::vector<int> hard_triangles;
  std::vector<double> hard_angles;
  std::vector<int> soft_triangles;
  std::vector<double> soft_angles;
  std::vector<double> soft_weights;  // omega_i of Panozzo Eq. 9 (>= 0)
};

struct NRosyOptions {
  int symmetry = 4;             // N
  double alpha = 0.5;           // Panozzo Eq. 8-9: smoothness (1 - alpha) vs soft constraints alpha; [0, 1)
  int max_rounding_passes = 10; // round jumps, solve Panozzo Eq. 8, until no jump changes
  // Free triangles above which CHOLMOD's supernodal Cholesky replaces
  // Eigen's simplicial LDLT.
  int supernodal_above = 60000;
  // Free triangles above which the systems are solved by two-level
  // preconditioned conjugate gradients (core/two_level_cg.h) to
  // iterative_tolerance (relative residual) instead of factorised.
  int iterative_above = 400000;
  double iterative_tolerance = 1e-10;
};

struct DirectionField {
  int symmetry = 4;
  // #T: representative angle per triangle, in [0, 2 pi / N).
  Eigen::VectorXd angles;
  // #D by 2: pairs of triangles sharing an edge (rows of MeshEdges with two faces:
  // left, right of the edge), and #D period jumps p from the first to the second.
  Eigen::MatrixX2i dual_edges;
  Eigen::VectorXi period_jumps;
  // Panozzo Eq. 8's smoothness part (with its (1 - alpha)), Eq. 9's soft part (with alpha), their sum.
  double smoothness_energy = 0, soft_energy = 0, energy = 0;
  struct Singularity {
    int vertex = -1;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    int index_numerator = 0;  // index = index_numerator / N
  };
  std::vector<Singularity> singularities;
  int hard = 0, soft = 0, free = 0;  // triangle counts
  int rounding_passes = 0;           // Panozzo Eq. 8 solves after the relaxation
  bool relaxation_only = false;      // nothing constrained: the constant field theta = 0
  bool iterative = false;            // solved by conjugate gradients (NRosyOptions::iterative_above)
  bool analysed_pattern_used = false;  // factorised on the given analyse_nrosy_pattern's ordering
  int cg_iterations = 0;             // summed over the solves
  double factor_seconds = 0;         // building and factorising the free block (CG: its preconditioner)
  double seconds = 0;
};

// Inputs:
//   mesh         M (#V by 2 vertices, #T by 3 CCW triangles)
//   constraints  hard and soft per-triangle directions
//   options      N, alpha
// Output: the field, its period jumps, energies and singularities.
// Throws InputError for a triangle index out of range, a triangle hard-
// constrained twice, a negative weight, non-finite angles, N < 1 or alpha
// outside [0, 1); NumericalFailure when the factorisation fails.
DirectionField solve_nrosy_field(const PlanTriangleMesh& mesh, const FieldConstraints& constraints,
                                 const NRosyOptions& options = {});
// The same with M's edges already built (mesh_edges(mesh.triangles, #V)).
DirectionField solve_nrosy_field(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                                 const FieldConstraints& constraints, const NRosyOptions& options = {});

// The simplicial LDLT's fill-reducing ordering (AMD) and symbolic analysis of
// the free triangles' system, which depend only on M and on which triangles
// are hard, not on the soft constraints: made beside the curvature that gives
// those (core/fields/form_diagram_field.cpp). solve_nrosy_field then only
// factorises; the angles are the same bit for bit (Eigen's compute() is
// the same ordering, analysis and factorisation in one). Opaque.
struct NRosyPattern;
struct NRosyPatternDeleter {
  void operator()(NRosyPattern* pattern) const;
};
using NRosyPatternPtr = std::unique_ptr<NRosyPattern, NRosyPatternDeleter>;
// Null when the system will not be the simplicial LDLT's (too large for it, or
// nothing free).
NRosyPatternPtr analyse_nrosy_pattern(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                                      const std::vector<int>& hard_triangles, const NRosyOptions& options = {});
// As above; `pattern`, if given, is used where the system has its pattern and
// hard triangles (else the system is analysed here, as without it).
DirectionField solve_nrosy_field(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                                 const FieldConstraints& constraints, const NRosyOptions& options,
                                 NRosyPattern* pattern);

// Panozzo Eq. 8 + 9 of given angles, with the jumps (and the soft targets'
// representatives) that best match: fills the energies, jumps and
// singularities of `field` from field.angles. Exposed for tests and tools
// that edit angles.
void evaluate_nrosy_field(const PlanTriangleMesh& mesh, const MeshEdges& edges, const FieldConstraints& constraints,
                          double alpha, DirectionField& field);

}  // namespace voussoir
