#include "core/stability/rigid_block_margins.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "core/option_error.h"
#include "core/stability/rigid_block_lp.h"

namespace voussoir {
namespace {

// One bisection probe: the relaxed LP (always feasible, so no slow proof of
// infeasibility) at mu; it stands when the total slack is within tolerance.
// When it stands, its forces fit any pyramid wider than their largest
// |f_t| / f_n, so every mu from that ratio up stands too.
struct FrictionProbe {
  bool stands = false;
  double ratio = 0;
  // When it fails: the largest mu' for which the relaxed LP's dual still
  // proves failure (0 when it proves nothing beyond mu).
  double certified_failing = 0;
  int iterations = 0;
};

// The relaxed LP's dual y (|y| <= 1, a^T y <= 0 for every pyramid edge a)
// bounds its optimum from below by b^T y at every mu' for which it stays
// feasible (weak duality): with contact c's columns a_n, a_t1, a_t2, edge
// (s1, s2) is a_n + mu' (s1 a_t1 + s2 a_t2), so y stays feasible while
// y.a_n + mu' (|y.a_t1| + |y.a_t2|) <= 0 at every contact (inscribed
// pyramid: y.a_n + mu' max(|y.a_t1|, |y.a_t2|) <= 0). Returns the
// largest such mu' up to cap, or 0 when some y.a_n is positive (beyond the
// barrier's round-off) or b^T y does not exceed the tolerance.
double certified_failing_friction(const RigidBlockSystem& system, const RigidBlockLpSolution& relaxed,
                                  double slack_tolerance, double cap, bool inscribed) {
  const Eigen::VectorXd& y = relaxed.row_duals;
  if (y.size() != system.rhs.size() || !(system.rhs.dot(y) > slack_tolerance)) return 0;
  Eigen::VectorXd projected = Eigen::VectorXd::Zero(3 * system.contact_points.rows());
  for (size_t k = 0; k < system.values.size(); ++k) projected(system.columns[k]) += system.values[k] * y(system.rows[k]);
  // Round-off of the barrier's dual: CLP's dual tolerance is 1e-7.
  constexpr double kRoundOff = 1e-9;
  double mu = cap;
  for (Eigen::Index c = 0; c < system.contact_points.rows(); ++c) {
    const double normal = projected(3 * c), t1 = std::abs(projected(3 * c + 1)), t2 = std::abs(projected(3 * c + 2));
    // The edges' largest tangential term: s1 t1 + s2 t2, or t1, t2 inscribed.
    const double tangential = inscribed ? std::max(t1, t2) : t1 + t2;
    if (normal > kRoundOff) return 0;
    if (tangential > 0) mu = std::min(mu, (kRoundOff - normal) / tangential);
  }
  return mu;
}

FrictionProbe probe_friction(const RigidBlockSystem& system, double mu, double slack_tolerance, double certify_up_to,
                             bool inscribed, std::vector<unsigned char>* basis) {
  RigidBlockLp lp;
  lp.inscribed_pyramid = inscribed;
  lp.basis = basis;
  lp.objective = RigidBlockLp::Objective::Slack;
  lp.friction = mu;
  const RigidBlockLpSolution solution = solve_rigid_block_lp(system, lp);
  if (solution.status != 0)
    throw NumericalFailure("relaxed rigid-block LP at mu = " + std::to_string(mu) + ": CLP stopped with status " +
                           std::to_string(solution.status) + " after " + std::to_string(solution.iterations) +
                           " iterations (it is always feasible)");
  FrictionProbe probe;
  probe.iterations = solution.iterations;
  probe.stands = solution.objective <= slack_tolerance;
  if (!probe.stands) {
    probe.certified_failing = certified_failing_friction(system, solution, slack_tolerance, certify_up_to, inscribed);
    return probe;
  }
  for (Eigen::Index c = 0; c < system.contact_points.rows(); ++c) {
    const Eigen::Vector3d f = solution.x.segment<3>(3 * c);
    // The smallest pyramid of this shape that holds f.
    const double tangential = inscribed ? f.tail<2>().cwiseAbs().sum() : f.tail<2>().cwiseAbs().maxCoeff();
    if (tangential > 0) probe.ratio = std::max(probe.ratio, f(0) > 0 ? tangential / f(0) : mu);
  }
  probe.ratio = std::min(probe.ratio, mu);
  return probe;
}

// Is the load alone carried, without the weights? Then lambda's LP is
// unbounded (A f = -P, f in the pyramids, is its recession direction: the
// load column sits beside the contact columns, A f + lambda P = weights). The
// least total compression, at a vertex (the crossover's), gives a sparse
// load path: the blocks and supports its forces touch.
bool carries_load_alone(const RigidBlockSystem& system, const Eigen::VectorXd& load_column,
                        const RigidBlockOptions& options, LoadMarginResult& result) {
  RigidBlockSystem weightless = system;
  weightless.rhs = -load_column;
  RigidBlockLp lp;
  lp.method = RigidBlockLp::Method::BarrierCrossover;
  lp.friction = options.friction;
  lp.inscribed_pyramid = options.inscribed_pyramid;
  const RigidBlockLpSolution solution = solve_rigid_block_lp(weightless, lp);
  result.iterations += solution.iterations;
  if (solution.status == 1) return false;
  if (solution.status != 0)
    throw NumericalFailure("load-margin LP without weight: CLP stopped with status " +
                           std::to_string(solution.status) + " after " + std::to_string(solution.iterations) +
                           " iterations");
  blocks_carrying_force(system, solution.x, 1e-9 * solution.objective, result.path_blocks, result.path_supports);
  return true;
}

}  // namespace

LoadMarginResult load_margin(const RigidBlockSystem& system, const PointLoad& load, const RigidBlockOptions& options,
                             double cap) {
  std::vector<bool> supports(system.num_blocks);
  for (int b = 0; b < system.num_blocks; ++b) supports[b] = system.equation_group[b] < 0;
  check_point_load(load, supports);
  const int g = system.equation_group[load.block];
  const double size = load.force.norm();
  if (!(options.friction > 0))
    throw OptionError("friction", "must be > 0", "give a friction coefficient mu > 0");

  RigidBlockLp lp;
  lp.objective = RigidBlockLp::Objective::LoadFactor;
  // The optimum is the answer: the crossover's vertex gives it exactly (the
  // barrier alone within 2e-8).
  lp.method = RigidBlockLp::Method::BarrierCrossover;
  lp.friction = options.friction;
  lp.inscribed_pyramid = options.inscribed_pyramid;
  const Eigen::Vector3d point = load.at_centroid ? system.centroids[load.block] : load.point;
  const Eigen::Vector3d force = load.force / system.force_scale;
  const Eigen::Vector3d moment = ((point - system.centroids[load.block]) / system.length_scale).cross(force);
  lp.load_column = Eigen::VectorXd::Zero(system.rhs.size());
  lp.load_column.segment<3>(6 * g) = force;
  lp.load_column.segment<3>(6 * g + 3) = moment;
  lp.load_cap = cap * system.force_scale / size;
  const RigidBlockLpSolution solution = solve_rigid_block_lp(system, lp);
  LoadMarginResult result;
  result.iterations = solution.iterations;
  if (solution.status == 1) {
    result.status = "does not stand";
    return result;
  }
  if (solution.status != 0)
    throw NumericalFailure("load-margin LP: CLP stopped with status " + std::to_string(solution.status) + " after " +
                           std::to_string(solution.iterations) + " iterations");
  result.factor = solution.x(solution.columns - 1);
  result.status = "bounded";
  if (result.factor >= (1 - 1e-9) * lp.load_cap) {
    result.status = carries_load_alone(system, lp.load_column, options, result) ? "unbounded" : "above cap";
    const auto load_block = std::find(result.path_blocks.begin(), result.path_blocks.end(), load.block);
    if (load_block != result.path_blocks.end()) std::rotate(result.path_blocks.begin(), load_block, load_block + 1);
  }
  return result;
}

FrictionMarginResult smallest_friction(const RigidBlockSystem& system, const RigidBlockOptions& options,
                                       const FrictionMarginOptions& margin) {
  if (!(margin.largest > 0) || !(margin.tolerance > 0))
    throw OptionError("friction margin", "needs largest > 0 and tolerance > 0", "give positive values");
  FrictionMarginResult result;
  // Standing is monotone in mu: every mu >= stands_from stands, every
  // mu <= fails_to does not; only the probes in between need an LP.
  double stands_from = std::numeric_limits<double>::infinity(), fails_to = -1;
  if (margin.known_friction > 0) (margin.known_stands ? stands_from : fails_to) = margin.known_friction;
  // The bases of the nearest probes that stood and that failed: a probe
  // within warm_start_fraction of one starts from its basis (the primal
  // simplex then takes few iterations; from farther it can take more time
  // than the barrier from scratch).
  struct Known {
    double friction = -1;
    std::vector<unsigned char> basis;
  } standing, failing;
  bool last_stood = false;
  auto stands_with = [&](double mu) {
    if (mu >= stands_from) return true;
    if (mu <= fails_to) return false;
    ++result.lp_solves;
    const auto start = std::chrono::steady_clock::now();
    // Ties (bisection's usual case) go to the last probe.
    const double to_standing = std::abs(standing.friction - mu), to_failing = std::abs(failing.friction - mu);
    Known* nearest = to_standing < to_failing || (to_standing == to_failing && last_stood) ? &standing : &failing;
    std::vector<unsigned char> basis;
    if (mu > 0 && !nearest->basis.empty() && std::abs(nearest->friction - mu) <= margin.warm_start_fraction * mu)
      basis = nearest->basis;
    const bool warm = !basis.empty();
    // mu = 0, where the pyramid collapses, shares no basis.
    const FrictionProbe probe = probe_friction(system, mu, options.slack_tolerance,
                                               margin.certificates ? std::min(stands_from, margin.largest) : 0,
                                               options.inscribed_pyramid, mu > 0 ? &basis : nullptr);
    result.probes.push_back({mu, probe.stands, warm, probe.iterations,
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
    if (mu > 0) (probe.stands ? standing : failing) = Known{mu, std::move(basis)};
    last_stood = probe.stands;
    if (probe.stands) stands_from = std::min(stands_from, probe.ratio);
    else fails_to = std::max({fails_to, mu, std::min(probe.certified_failing, std::nextafter(stands_from, 0.0))});
    return probe.stands;
  };
  if (!stands_with(margin.largest)) {
    result.failing_friction = margin.largest;
    return result;
  }
  result.stands = true;
  double lo = 0, hi = margin.largest;
  if (stands_with(0.0)) hi = 0;
  while (hi - lo > margin.tolerance) {
    const double mid = (lo + hi) / 2;
    (stands_with(mid) ? hi : lo) = mid;
  }
  result.friction = hi;
  result.failing_friction = lo;
  return result;
}

}  // namespace voussoir
