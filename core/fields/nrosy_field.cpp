#include "core/fields/nrosy_field.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/two_level_cg.h"
#include "core/input_error.h"

namespace voussoir {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

double wrap(double angle, double period) {
  double r = std::fmod(angle, period);
  if (r < 0) r += period;
  if (r >= period) r -= period;
  return r;
}

// The integer p for which from + p period is nearest to `to`.
int matching_jump(double from, double to, double period) { return static_cast<int>(std::lround((to - from) / period)); }

void validate(const PlanTriangleMesh& mesh, const FieldConstraints& c, const NRosyOptions& options) {
  const std::string source = "field constraints";
  if (options.symmetry < 1)
    throw InputError("field options", "symmetry", "is " + std::to_string(options.symmetry), "use N = 4 (cross) or 2 (line)");
  if (!(options.alpha >= 0 && options.alpha < 1))
    throw InputError("field options", "alpha", "is " + std::to_string(options.alpha), "use 0 <= alpha < 1 (Panozzo: 0.5)");
  if (c.hard_angles.size() != c.hard_triangles.size())
    throw InputError(source, "hard_angles", "has a different length than hard_triangles", "give one angle per triangle");
  if (c.soft_angles.size() != c.soft_triangles.size() || c.soft_weights.size() != c.soft_triangles.size())
    throw InputError(source, "soft_angles/soft_weights", "differ in length from soft_triangles",
                     "give one angle and one weight per triangle");
  const Eigen::Index T = mesh.triangles.rows();
  std::vector<char> hard(T, 0);
  for (size_t k = 0; k < c.hard_triangles.size(); ++k) {
    const int t = c.hard_triangles[k];
    const std::string element = "hard_triangles[" + std::to_string(k) + "]";
    if (t < 0 || t >= T) throw InputError(source, element, "is triangle " + std::to_string(t) + ", out of range", "use 0 <= t < #T");
    if (hard[t]++) throw InputError(source, element, "constrains triangle " + std::to_string(t) + " a second time", "constrain each triangle once");
    if (!std::isfinite(c.hard_angles[k])) throw InputError(source, "hard_angles[" + std::to_string(k) + "]", "is not finite", "give an angle in radians");
  }
  for (size_t k = 0; k < c.soft_triangles.size(); ++k) {
    const int t = c.soft_triangles[k];
    if (t < 0 || t >= T)
      throw InputError(source, "soft_triangles[" + std::to_string(k) + "]", "is triangle " + std::to_string(t) + ", out of range", "use 0 <= t < #T");
    if (!std::isfinite(c.soft_angles[k])) throw InputError(source, "soft_angles[" + std::to_string(k) + "]", "is not finite", "give an angle in radians");
    if (!(c.soft_weights[k] >= 0) || !std::isfinite(c.soft_weights[k]))
      throw InputError(source, "soft_weights[" + std::to_string(k) + "]", "is " + std::to_string(c.soft_weights[k]), "give a weight >= 0");
  }
}

// The Panozzo Eq. 8-9 system on the free triangles, factorised once: Eigen's
// simplicial LDLT on small systems (half the time of CHOLMOD's supernodal
// set-up at 20k triangles), CHOLMOD's supernodal LLT with AMD on large ones
// (0.9 of the simplicial time at 200k triangles), two-level preconditioned
// CG beyond NRosyOptions::iterative_above (docs/fields.md: the factorisation
// grows faster than linearly, CG about linearly).
using SmallFactor = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower>;

}  // namespace

struct NRosyPattern {
  std::vector<char> known;  // #T: hard triangles
  SparseMatrix structure;   // the free block's pattern (values unused)
  SmallFactor factor;       // analyzePattern(structure) done
};

void NRosyPatternDeleter::operator()(NRosyPattern* pattern) const { delete pattern; }

namespace {

struct FreeSystem {
  std::vector<int> index;  // #T: row of a free triangle, -1 for a hard one
  int size = 0;
  bool large = false, iterative = false;
  SmallFactor own_factor;
  SmallFactor* small = &own_factor;  // own_factor, or an analysed pattern's
  const SmallFactor& small_factor() const { return *small; }
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> large_factor;
  TwoLevelCg cg;
  mutable int cg_iterations = 0;
  // Each column of rhs solved; `warm` (same shape) is CG's start.
  template <class Rhs>
  Rhs solve(const Rhs& rhs, const Rhs& warm) const {
    if (!iterative) return large ? Rhs(large_factor.solve(rhs)) : Rhs(small_factor().solve(rhs));
    Rhs x = warm;
    for (Eigen::Index j = 0; j < rhs.cols(); ++j) {
      Eigen::VectorXd column = x.col(j);
      const TwoLevelCgSolve s = cg.solve(rhs.col(j), column);
      cg_iterations += s.iterations;
      if (!s.converged)
        throw NumericalFailure("solve_nrosy_field: conjugate gradients on the " + std::to_string(size) +
                               " free triangles stopped at relative residual " + std::to_string(s.relative_residual) +
                               " after " + std::to_string(s.iterations) + " iterations");
      x.col(j) = column;
    }
    return x;
  }
};

// Barycentres of the free triangles (rows of the system): CG's aggregates.
Eigen::MatrixX2d free_points(const PlanTriangleMesh& mesh, const FreeSystem& system) {
  Eigen::MatrixX2d points(system.size, 2);
  for (size_t t = 0; t < system.index.size(); ++t)
    if (system.index[t] >= 0) {
      const auto& v = mesh.triangles.row(static_cast<Eigen::Index>(t));
      points.row(system.index[t]) = (mesh.vertices.row(v[0]) + mesh.vertices.row(v[1]) + mesh.vertices.row(v[2])) / 3;
    }
  return points;
}

// Rows of the free triangles; their count.
int free_rows(const std::vector<char>& known, std::vector<int>& index) {
  int size = 0;
  index.assign(known.size(), -1);
  for (size_t t = 0; t < known.size(); ++t)
    if (!known[t]) index[t] = size++;
  return size;
}

bool same_structure(const SparseMatrix& a, const SparseMatrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a.nonZeros() == b.nonZeros() && a.isCompressed() &&
         b.isCompressed() && std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

void build_system(const PlanTriangleMesh& mesh, const Eigen::MatrixX2i& dual, const FieldConstraints& c,
                  const std::vector<char>& known, double alpha, const NRosyOptions& options, NRosyPattern* pattern,
                  FreeSystem& system) {
  system.size = free_rows(known, system.index);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(3 * dual.rows() + c.soft_triangles.size());
  const double w = 1 - alpha;
  for (Eigen::Index e = 0; e < dual.rows(); ++e) {
    const int f = system.index[dual(e, 0)], g = system.index[dual(e, 1)];
    if (f >= 0) entries.emplace_back(f, f, w);
    if (g >= 0) entries.emplace_back(g, g, w);
    if (f >= 0 && g >= 0) entries.emplace_back(std::max(f, g), std::min(f, g), -w);
  }
  for (size_t k = 0; k < c.soft_triangles.size(); ++k) {
    const int f = system.index[c.soft_triangles[k]];
    if (f >= 0) entries.emplace_back(f, f, alpha * c.soft_weights[k]);
  }
  SparseMatrix matrix(system.size, system.size);
  matrix.setFromTriplets(entries.begin(), entries.end());
  system.iterative = system.size > options.iterative_above;
  system.large = !system.iterative && system.size > options.supernodal_above;
  if (system.large) {
    cholmod_common& common = system.large_factor.cholmod();
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_AMD;  // METIS took 1.7x as long on 200k triangles
  }
  bool ok = false;
  if (system.iterative) {
    TwoLevelCgOptions cg;
    cg.tolerance = options.iterative_tolerance;
    ok = system.cg.compute(matrix, free_points(mesh, system), cg);
  } else if (system.large) {
    system.large_factor.compute(matrix);
    ok = system.large_factor.info() == Eigen::Success;
  } else if (pattern && pattern->known == known && same_structure(matrix, pattern->structure)) {
    system.small = &pattern->factor;  // ordered and analysed already: factorise only
    system.small->factorize(matrix);
    ok = system.small->info() == Eigen::Success;
  } else {
    system.own_factor.compute(matrix);
    ok = system.own_factor.info() == Eigen::Success;
  }
  if (!ok)
    throw NumericalFailure("solve_nrosy_field: the Cholesky factorisation of the " + std::to_string(system.size) +
                           " free triangles failed (a part of M with no constrained triangle?)");
}

// Knoppel et al. 2013: u = exp(i N theta), the hard faces known.
void solve_relaxation(const Eigen::MatrixX2i& dual, const FieldConstraints& c, const std::vector<char>& known,
                      double alpha, int N, const FreeSystem& system, Eigen::VectorXd& theta) {
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(system.size, 2);
  const double w = 1 - alpha;
  auto unit = [N](double angle) { return Eigen::RowVector2d(std::cos(N * angle), std::sin(N * angle)); };
  for (Eigen::Index e = 0; e < dual.rows(); ++e) {
    const int a = dual(e, 0), b = dual(e, 1);
    if (known[a] && !known[b]) rhs.row(system.index[b]) += w * unit(theta[a]);
    if (known[b] && !known[a]) rhs.row(system.index[a]) += w * unit(theta[b]);
  }
  for (size_t k = 0; k < c.soft_triangles.size(); ++k) {
    const int f = system.index[c.soft_triangles[k]];
    if (f >= 0) rhs.row(f) += alpha * c.soft_weights[k] * unit(c.soft_angles[k]);
  }
  const Eigen::MatrixX2d u = system.solve(rhs, Eigen::MatrixX2d::Zero(system.size, 2).eval());
  for (size_t t = 0; t < known.size(); ++t)
    if (!known[t]) theta[t] = std::atan2(u(system.index[t], 1), u(system.index[t], 0)) / N;
}

// Panozzo Eq. 8-9 with the jumps p (dual edges) and q (soft constraints) fixed: a quadratic in theta.
void solve_fixed_jumps(const Eigen::MatrixX2i& dual, const FieldConstraints& c, const std::vector<char>& known,
                       double alpha, double period, const Eigen::VectorXi& p, const Eigen::VectorXi& q,
                       const FreeSystem& system, Eigen::VectorXd& theta) {
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(system.size);
  const double w = 1 - alpha;
  for (Eigen::Index e = 0; e < dual.rows(); ++e) {
    const int a = dual(e, 0), b = dual(e, 1);
    const double jump = p[e] * period;  // term w (theta_a + jump - theta_b)^2
    if (!known[a]) rhs[system.index[a]] += w * ((known[b] ? theta[b] : 0) - jump);
    if (!known[b]) rhs[system.index[b]] += w * ((known[a] ? theta[a] : 0) + jump);
  }
  for (size_t k = 0; k < c.soft_triangles.size(); ++k) {
    const int f = system.index[c.soft_triangles[k]];
    if (f >= 0) rhs[f] += alpha * c.soft_weights[k] * (c.soft_angles[k] + q[k] * period);
  }
  Eigen::VectorXd warm(system.size);
  for (size_t t = 0; t < known.size(); ++t)
    if (!known[t]) warm[system.index[t]] = theta[t];
  const Eigen::VectorXd solved = system.solve(rhs, warm);
  for (size_t t = 0; t < known.size(); ++t)
    if (!known[t]) theta[t] = solved[system.index[t]];
}

void matching_jumps(const Eigen::MatrixX2i& dual, const FieldConstraints& c, const Eigen::VectorXd& theta,
                    double period, Eigen::VectorXi& p, Eigen::VectorXi& q) {
  p.resize(dual.rows());
  for (Eigen::Index e = 0; e < dual.rows(); ++e) p[e] = matching_jump(theta[dual(e, 0)], theta[dual(e, 1)], period);
  q.resize(static_cast<Eigen::Index>(c.soft_triangles.size()));
  for (size_t k = 0; k < c.soft_triangles.size(); ++k)
    q[k] = matching_jump(c.soft_angles[k], theta[c.soft_triangles[k]], period);
}

Eigen::MatrixX2i dual_edges_of(const MeshEdges& edges) {
  Eigen::Index count = 0;
  for (Eigen::Index e = 0; e < edges.faces.rows(); ++e) count += edges.faces(e, 0) >= 0 && edges.faces(e, 1) >= 0;
  Eigen::MatrixX2i dual(count, 2);
  count = 0;
  for (Eigen::Index e = 0; e < edges.faces.rows(); ++e)
    if (edges.faces(e, 0) >= 0 && edges.faces(e, 1) >= 0) dual.row(count++) = edges.faces.row(e);
  return dual;
}

}  // namespace

void evaluate_nrosy_field(const PlanTriangleMesh& mesh, const MeshEdges& edges, const FieldConstraints& constraints,
                          double alpha, DirectionField& field) {
  const int N = field.symmetry;
  const double period = 2 * M_PI / N;
  const Eigen::VectorXd& theta = field.angles;
  std::vector<Eigen::Index> edge_of_dual;
  for (Eigen::Index e = 0; e < edges.faces.rows(); ++e)
    if (edges.faces(e, 0) >= 0 && edges.faces(e, 1) >= 0) edge_of_dual.push_back(e);
  field.dual_edges.resize(static_cast<Eigen::Index>(edge_of_dual.size()), 2);
  field.period_jumps.resize(static_cast<Eigen::Index>(edge_of_dual.size()));
  Eigen::VectorXi numerator = Eigen::VectorXi::Zero(mesh.vertices.rows());
  double smooth = 0;
  for (size_t d = 0; d < edge_of_dual.size(); ++d) {
    const Eigen::Index e = edge_of_dual[d];
    const int left = edges.faces(e, 0), right = edges.faces(e, 1);
    const int p = matching_jump(theta[left], theta[right], period);
    const double difference = theta[left] + p * period - theta[right];
    smooth += difference * difference;
    field.dual_edges.row(static_cast<Eigen::Index>(d)) << left, right;
    field.period_jumps[static_cast<Eigen::Index>(d)] = p;
    // Counter-clockwise around vertex a the edge is crossed from right to
    // left: matched difference theta_left - theta_right - p period (sum of
    // the theta differences around a closed ring is 0, the jumps remain).
    numerator[edges.vertices(e, 0)] += p;
    numerator[edges.vertices(e, 1)] -= p;
  }
  double soft = 0;
  for (size_t k = 0; k < constraints.soft_triangles.size(); ++k) {
    const double angle = theta[constraints.soft_triangles[k]];
    const int q = matching_jump(constraints.soft_angles[k], angle, period);
    const double difference = angle - constraints.soft_angles[k] - q * period;
    soft += constraints.soft_weights[k] * difference * difference;
  }
  field.smoothness_energy = (1 - alpha) * smooth;
  field.soft_energy = alpha * soft;
  field.energy = field.smoothness_energy + field.soft_energy;
  field.singularities.clear();
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
    if (!edges.boundary_vertex[v] && numerator[v] != 0) {
      DirectionField::Singularity s;
      s.vertex = static_cast<int>(v);
      s.position = mesh.vertices.row(v).transpose();
      s.index_numerator = numerator[v];
      field.singularities.push_back(s);
    }
}

DirectionField solve_nrosy_field(const PlanTriangleMesh& mesh, const FieldConstraints& constraints,
                                 const NRosyOptions& options) {
  return solve_nrosy_field(mesh, mesh_edges(mesh.triangles, mesh.vertices.rows()), constraints, options);
}

NRosyPatternPtr analyse_nrosy_pattern(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                                      const std::vector<int>& hard_triangles, const NRosyOptions& options) {
  const Eigen::Index T = mesh.triangles.rows();
  NRosyPatternPtr pattern(new NRosyPattern);
  pattern->known.assign(T, 0);
  for (int t : hard_triangles) {
    if (t < 0 || t >= T) return nullptr;  // solve_nrosy_field reports it
    pattern->known[t] = 1;
  }
  std::vector<int> index;
  const int size = free_rows(pattern->known, index);
  if (size == 0 || size > options.supernodal_above || size > options.iterative_above) return nullptr;
  // The entries build_system makes: both diagonals and the pair of every dual
  // edge, each free triangle's diagonal (its soft weight's, if it has no
  // free neighbour).
  const Eigen::MatrixX2i dual = dual_edges_of(edges);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(dual.rows() + size);
  for (Eigen::Index e = 0; e < dual.rows(); ++e) {
    const int f = index[dual(e, 0)], g = index[dual(e, 1)];
    if (f >= 0 && g >= 0) entries.emplace_back(std::max(f, g), std::min(f, g), 1.0);
  }
  for (int f = 0; f < size; ++f) entries.emplace_back(f, f, 1.0);
  pattern->structure.resize(size, size);
  pattern->structure.setFromTriplets(entries.begin(), entries.end());
  pattern->factor.analyzePattern(pattern->structure);
  return pattern;
}

DirectionField solve_nrosy_field(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                                 const FieldConstraints& constraints, const NRosyOptions& options) {
  return solve_nrosy_field(mesh, edges, constraints, options, nullptr);
}

DirectionField solve_nrosy_field(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                                 const FieldConstraints& constraints, const NRosyOptions& options,
                                 NRosyPattern* pattern) {
  const auto start = std::chrono::steady_clock::now();
  validate(mesh, constraints, options);
  const int N = options.symmetry;
  const double period = 2 * M_PI / N, alpha = options.alpha;
  const Eigen::Index T = mesh.triangles.rows();
  DirectionField field;
  field.symmetry = N;
  field.angles = Eigen::VectorXd::Zero(T);
  std::vector<char> known(T, 0);
  for (size_t k = 0; k < constraints.hard_triangles.size(); ++k) {
    known[constraints.hard_triangles[k]] = 1;
    field.angles[constraints.hard_triangles[k]] = wrap(constraints.hard_angles[k], period);
  }
  double soft_weight = 0;
  for (size_t k = 0; k < constraints.soft_triangles.size(); ++k)
    if (!known[constraints.soft_triangles[k]]) soft_weight += constraints.soft_weights[k];
  field.hard = static_cast<int>(constraints.hard_triangles.size());
  field.soft = static_cast<int>(constraints.soft_triangles.size());
  field.free = static_cast<int>(T) - field.hard;

  const Eigen::MatrixX2i dual = dual_edges_of(edges);
  if (field.hard == 0 && (soft_weight == 0 || alpha == 0)) {
    // Nothing to align with: every constant field has zero energy (kappa = 0 in plan).
    field.relaxation_only = true;
  } else if (field.free > 0) {
    FreeSystem system;
    const auto factor_start = std::chrono::steady_clock::now();
    build_system(mesh, dual, constraints, known, alpha, options, pattern, system);
    field.factor_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - factor_start).count();
    solve_relaxation(dual, constraints, known, alpha, N, system, field.angles);
    Eigen::VectorXi p, q, next_p, next_q;
    matching_jumps(dual, constraints, field.angles, period, p, q);
    while (field.rounding_passes < options.max_rounding_passes) {
      solve_fixed_jumps(dual, constraints, known, alpha, period, p, q, system, field.angles);
      ++field.rounding_passes;
      matching_jumps(dual, constraints, field.angles, period, next_p, next_q);
      if (next_p == p && next_q == q) break;
      std::swap(p, next_p);
      std::swap(q, next_q);
    }
    field.iterative = system.iterative;
    field.analysed_pattern_used = system.small != &system.own_factor;
    field.cg_iterations = system.cg_iterations;
  }
  for (Eigen::Index t = 0; t < T; ++t) field.angles[t] = wrap(field.angles[t], period);
  evaluate_nrosy_field(mesh, edges, constraints, alpha, field);
  field.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return field;
}

}  // namespace voussoir
