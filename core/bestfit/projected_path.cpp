#include "core/bestfit/projected_path.h"

#include <algorithm>
#include <cmath>

#include "core/bestfit/parallel_projector.h"

namespace voussoir {

StepBound compressive_step_bound(const ForceDiagramTopology& topology, const std::vector<bool>& held,
                                 const Eigen::VectorXd& densities, const Eigen::VectorXd& density_change) {
  StepBound bound;
  const double typical = densities.cwiseAbs().maxCoeff();
  for (Eigen::Index e = 0; e < densities.size(); ++e) {
    if (!topology.in_form[e] || held[e]) continue;
    if (density_change(e) < 0 && std::max(densities(e), 0.0) / -density_change(e) < bound.largest_step) {
      bound.largest_step = std::max(densities(e), 0.0) / -density_change(e);
      bound.blocking = static_cast<int>(e);
    }
    bound.relative_change =
        std::max(bound.relative_change, std::abs(density_change(e)) / std::max(densities(e), 1e-3 * typical));
  }
  return bound;
}

int ProjectedPath::segments_before(double t) const {
  int count = 1;
  while (count < static_cast<int>(start.size()) && start[static_cast<size_t>(count)] <= t) ++count;
  return count;
}

// Segment k's share of parameter t: t - start[k] for the last segment begun,
// its whole length for the ones before.
static double segment_length(const ProjectedPath& path, size_t k, double t, int segments) {
  return k + 1 < static_cast<size_t>(segments) ? path.start[k + 1] - path.start[k] : t - path.start[k];
}

Eigen::MatrixX2d ProjectedPath::displacement(double t) const {
  const int segments = segments_before(t);
  Eigen::MatrixX2d move = segment_length(*this, 0, t, segments) * directions[0];
  for (size_t k = 1; k < static_cast<size_t>(segments); ++k) move += segment_length(*this, k, t, segments) * directions[k];
  return move;
}

Eigen::VectorXd ProjectedPath::density_change(double t) const {
  const int segments = segments_before(t);
  Eigen::VectorXd change = segment_length(*this, 0, t, segments) * density_changes[0];
  for (size_t k = 1; k < static_cast<size_t>(segments); ++k)
    change += segment_length(*this, k, t, segments) * density_changes[k];
  return change;
}

double ProjectedPath::mean_slope(double t) const {
  const int segments = segments_before(t);
  if (segments == 1) return slopes[0];
  double total = 0;
  for (size_t k = 0; k < static_cast<size_t>(segments); ++k) total += segment_length(*this, k, t, segments) * slopes[k];
  return total / t;
}

ProjectedPath projected_path(ParallelProjector& projector, const ForceDiagramTopology& topology,
                             const std::vector<bool>& held, const Eigen::VectorXd& densities,
                             const Eigen::MatrixX2d& direction, const Eigen::MatrixX2d& gradient, double slope,
                             double length, int max_bends, int max_updates) {
  ProjectedPath path;
  path.first_downdate = projector.num_updates();
  std::vector<bool> held_here = held;
  Eigen::VectorXd at_bend = densities;
  Eigen::MatrixX2d along = direction;
  double position = 0;
  for (;;) {
    path.start.push_back(position);
    path.directions.push_back(along);
    path.density_changes.push_back(projector.densities_times(along));
    path.slopes.push_back(path.slopes.empty() ? slope : (gradient.array() * along.array()).sum());
    const StepBound bound = compressive_step_bound(topology, held_here, at_bend, path.density_changes.back());
    if (position + bound.largest_step > length) {
      path.end = length;
      return path;
    }
    path.end = position + bound.largest_step;
    path.blocking = bound.blocking;
    if (static_cast<int>(path.bend_edges.size()) >= max_bends || projector.num_updates() >= max_updates ||
        !projector.hold(bound.blocking, false))
      return path;
    // Bend: the edge stays at zero force, the rest of the step goes on in the
    // smaller subspace (along was in the larger one, so one u removes it).
    const Eigen::MatrixX2d& u = projector.last_downdate();
    at_bend += bound.largest_step * path.density_changes.back();
    held_here[static_cast<size_t>(bound.blocking)] = true;
    path.bend_edges.push_back(bound.blocking);
    path.blocking = -1;
    along -= (u.array() * along.array()).sum() * u;
    position = path.end;
  }
}

}  // namespace voussoir
