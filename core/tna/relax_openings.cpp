#include "core/tna/relax_openings.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

struct Opening {
  int chain = -1;
  int end_a = -1, end_b = -1;  // its two supports
  std::vector<int> vertices;   // its free vertices
};

// Largest distance of the opening's free vertices from its chord, over the chord.
double opening_sag(const Opening& opening, const Eigen::MatrixX2d& plan) {
  const Eigen::Vector2d a = plan.row(opening.end_a).transpose(), b = plan.row(opening.end_b).transpose();
  const Eigen::Vector2d chord = b - a;
  const double length = chord.norm();
  double largest = 0;
  for (int v : opening.vertices) {
    const Eigen::Vector2d d = plan.row(v).transpose() - a;
    largest = std::max(largest, std::abs(chord.x() * d.y() - chord.y() * d.x()) / length);
  }
  return largest / length;
}

}  // namespace

RelaxOpeningsResult relax_openings(const Eigen::MatrixX2d& plan, const Eigen::MatrixX2i& edges,
                                   const std::vector<bool>& supported, const ForceDiagramTopology& topology,
                                   const RelaxOpeningsOptions& options) {
  RelaxOpeningsResult result;
  std::vector<bool> held = supported;
  for (int v : options.fixed) held[static_cast<size_t>(v)] = true;
  std::vector<Opening> openings;
  for (int c = 0; c < topology.num_chains; ++c) {
    std::set<int> ends, inner;
    for (int e : topology.chain_edges[c])
      for (int v : {edges(e, 0), edges(e, 1)}) (held[v] ? ends : inner).insert(v);
    if (ends.size() != 2 || inner.empty()) {
      ++result.unsupported_loops;
      continue;
    }
    openings.push_back({c, *ends.begin(), *ends.rbegin(), std::vector<int>(inner.begin(), inner.end())});
  }
  result.openings = static_cast<int>(openings.size());

  VerticalEquilibriumSolver solver;
  solver.analyze(static_cast<int>(plan.rows()), edges, held);
  const Eigen::VectorXd no_load = Eigen::VectorXd::Zero(plan.rows());
  Eigen::VectorXd q = Eigen::VectorXd::Ones(edges.rows());
  auto relax = [&](const std::vector<double>& log_q) {
    for (size_t k = 0; k < openings.size(); ++k)
      for (int e : topology.chain_edges[openings[k].chain]) q(e) = std::exp(log_q[k]);
    Eigen::MatrixX2d relaxed(plan.rows(), 2);
    for (int axis = 0; axis < 2; ++axis) relaxed.col(axis) = solver.solve(q, no_load, plan.col(axis)).heights;
    ++result.iterations;
    std::vector<double> error(openings.size());
    for (size_t k = 0; k < openings.size(); ++k) error[k] = std::log(opening_sag(openings[k], relaxed) / options.sag);
    result.plan = relaxed;
    return error;
  };

  // Secant steps per opening on f(log q) = log(sag / target); the first step
  // takes the slope -1 (the sag of a cable under fixed pull is about 1 / q).
  std::vector<double> log_q(openings.size(), 0.0), previous_log_q, previous_error;
  std::vector<double> error = relax(log_q);
  auto worst = [&](const std::vector<double>& errors) {
    double largest = 0;
    for (double e : errors) largest = std::max(largest, std::abs(std::expm1(e)));
    return largest;
  };
  while (worst(error) > options.tolerance && result.iterations < options.max_iterations) {
    std::vector<double> next(log_q.size());
    for (size_t k = 0; k < log_q.size(); ++k) {
      double slope = -1;
      if (!previous_error.empty() && log_q[k] != previous_log_q[k])
        slope = (error[k] - previous_error[k]) / (log_q[k] - previous_log_q[k]);
      if (!(slope < 0)) slope = -1;  // the sag must fall with q: keep the step downhill
      next[k] = log_q[k] - std::clamp(error[k] / slope, -4.0, 4.0);
    }
    previous_log_q = log_q;
    previous_error = error;
    log_q = next;
    error = relax(log_q);
  }
  result.max_sag_error = worst(error);
  for (size_t k = 0; k < openings.size(); ++k) {
    result.sags.push_back(options.sag * std::exp(error[k]));
    result.force_densities.push_back(std::exp(log_q[k]));
    result.chains.push_back(openings[k].chain);
  }
  result.edge_force_densities = q;
  result.success = result.max_sag_error <= options.tolerance && result.plan.allFinite();
  if (!result.success) {
    std::ostringstream message;
    message << "the openings did not reach the sag " << options.sag << " within " << options.tolerance
            << " after " << result.iterations << " relaxations (largest relative error " << result.max_sag_error
            << "; a sag larger than an opening reaches with no force on it cannot be met)";
    result.message = message.str();
  }
  return result;
}

}  // namespace voussoir
