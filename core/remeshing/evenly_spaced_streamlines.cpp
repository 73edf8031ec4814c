#include "core/remeshing/evenly_spaced_streamlines.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace voussoir {

namespace {

struct Sample {
  Eigen::Vector2d p, tangent;
  int line;
  double arc;  // signed arc length from the line's seed
  int index;   // position in its half line (-1 for the seed and guide samples)
};

struct Seed {
  Eigen::Vector2d p, direction;
};

// Samples of every line in a uniform grid of d_sep cells over the plan, each
// cell's samples stored in it in the order inserted (the queries below are
// most of the tracing: contiguous samples, and the square root only for those
// that may be nearer).
class SampleGrid {
 public:
  SampleGrid(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, double cell) : lower_(lower), cell_(cell) {
    columns_ = std::max(1, static_cast<int>((upper.x() - lower.x()) / cell) + 1);
    rows_ = std::max(1, static_cast<int>((upper.y() - lower.y()) / cell) + 1);
    cells_.resize(static_cast<size_t>(columns_) * rows_);
  }

  void insert(const Sample& s) { cells_[cell_of(s.p)].push_back(s); }

  // The nearest sample within `radius` (at most one cell) of p that is
  // parallel to `tangent`, not on `line` within `exclusion` of `arc`, and
  // not on line `ignore`; the first one found of equally near ones (cells
  // row by row, then as inserted); null if none. Valid until the next insert.
  const Sample* nearest_parallel(const Eigen::Vector2d& p, const Eigen::Vector2d& tangent, int line, double arc,
                                 double radius, double exclusion, const std::vector<char>& alive,
                                 const std::vector<char>& guide, double guide_cos, int ignore = -1) const {
    const int ci = column_of(p.x()), cj = row_of(p.y());
    const Sample* best = nullptr;
    double best_distance = radius;
    // Above this squared distance the distance is surely >= best_distance
    // (the margin covers the rounding of the square and of the sum).
    double far = best_distance * best_distance * (1 + 1e-14);
    for (int j = std::max(0, cj - 1); j <= std::min(rows_ - 1, cj + 1); ++j)
      for (int i = std::max(0, ci - 1); i <= std::min(columns_ - 1, ci + 1); ++i)
        for (const Sample& s : cells_[static_cast<size_t>(j) * columns_ + i]) {
          const double dx = s.p.x() - p.x(), dy = s.p.y() - p.y();
          if (dx * dx + dy * dy > far) continue;
          if (!alive[s.line] || s.line == ignore) continue;
          const double distance = (s.p - p).norm();
          if (distance >= best_distance) continue;
          if (std::abs(s.tangent.dot(tangent)) < (guide[s.line] ? guide_cos : std::sqrt(0.5))) continue;
          if (s.line == line && std::abs(s.arc - arc) < exclusion) continue;
          best = &s;
          best_distance = distance;
          far = best_distance * best_distance * (1 + 1e-14);
        }
    return best;
  }

 private:
  int column_of(double x) const { return std::clamp(static_cast<int>((x - lower_.x()) / cell_), 0, columns_ - 1); }
  int row_of(double y) const { return std::clamp(static_cast<int>((y - lower_.y()) / cell_), 0, rows_ - 1); }
  size_t cell_of(const Eigen::Vector2d& p) const { return static_cast<size_t>(row_of(p.y())) * columns_ + column_of(p.x()); }

  Eigen::Vector2d lower_;
  double cell_;
  int columns_, rows_;
  std::vector<std::vector<Sample>> cells_;
};

// Douglas-Peucker simplification of points[first..last] within `tolerance`,
// keeping pinned points (other lines end on them).
void simplify(const std::vector<Eigen::Vector2d>& points, const std::vector<char>& pinned, size_t first,
              size_t last, double tolerance, std::vector<char>& keep) {
  if (last <= first + 1) return;
  const Eigen::Vector2d a = points[first], d = points[last] - a;
  const double length = d.norm();
  size_t worst = first;
  double worst_distance = -1;
  for (size_t k = first + 1; k < last; ++k) {
    const Eigen::Vector2d r = points[k] - a;
    double distance = length > 0 ? std::abs(d.x() * r.y() - d.y() * r.x()) / length : r.norm();
    if (pinned[k]) distance = std::numeric_limits<double>::infinity();
    if (distance > worst_distance) worst_distance = distance, worst = k;
  }
  if (worst_distance <= tolerance) return;
  keep[worst] = 1;
  simplify(points, pinned, first, worst, tolerance, keep);
  simplify(points, pinned, worst, last, tolerance, keep);
}

class Tracer {
 public:
  Tracer(const CrossFieldSampler& field, const StreamlineOptions& options)
      : field_(field),
        options_(options),
        d_sep_(options.spacing),
        d_test_(options.test_ratio * options.spacing),
        step_(options.step_ratio * options.spacing),
        grid_(field.mesh().vertices.colwise().minCoeff().transpose(),
              field.mesh().vertices.colwise().maxCoeff().transpose(), options.spacing) {}

  int add_guide(const std::vector<Eigen::Vector2d>& points) {
    const int line = new_line(true);
    for (size_t k = 0; k + 1 < points.size(); ++k) {
      const Eigen::Vector2d d = points[k + 1] - points[k];
      const double length = d.norm();
      if (length == 0) continue;
      const int pieces = std::max(1, static_cast<int>(std::ceil(length / step_)));
      for (int s = 0; s <= pieces; ++s)
        grid_.insert({points[k] + d * (double(s) / pieces), d / length, line, 0, -1});
    }
    queue_seeds(points);
    return line;
  }

  // Continues guide `line` from its end `p` (direction d, pointing away).
  void extend(int guide_line, const Eigen::Vector2d& p, const Eigen::Vector2d& d) {
    const int t = field_.locate(p);
    if (t < 0 || field_.locate(p + 0.5 * step_ * d) < 0) return;  // the continuation leaves the domain
    const int line = new_line(false);
    std::vector<Eigen::Vector2d> out;
    if (trace_half(p, t, field_.direction(p, t, d), line, 1, out, guide_line) == 0) {
      alive_[line] = 0;
      return;
    }
    grid_.insert({p, d, line, 0, -1});
    std::vector<Eigen::Vector2d>& points = lines_[line];
    points.push_back(p);
    points.insert(points.end(), out.begin(), out.end());
    queue_seeds(points);
  }

  // A line from `point` along `direction` only: one step out, then traced.
  // Its samples within d_test of `point` are left out of the grid: the
  // separatrices of a point of index -1/4 are 72 degrees apart, so a pair two
  // apart (144 degrees, 36 as lines) is one the tracer takes for parallel:
  // they would stop each other there.
  void trace_separatrix(const Eigen::Vector2d& point, const Eigen::Vector2d& direction) {
    const Eigen::Vector2d start = point + step_ * direction;
    const int t = field_.locate(start);
    if (t < 0) return;
    const int line = new_line(false);
    hidden_centre_ = point;
    hidden_radius_ = d_test_;
    std::vector<Eigen::Vector2d> out{start};
    const double length = step_ + trace_half(start, t, field_.direction(start, t, direction), line, 1, out);
    hidden_radius_ = 0;
    if (length < options_.min_length_ratio * d_sep_) {
      alive_[line] = 0;
      return;
    }
    std::vector<Eigen::Vector2d>& points = lines_[line];
    points.push_back(point);
    points.insert(points.end(), out.begin(), out.end());
    queue_seeds(points);
  }

  void seed_anywhere() {
    const auto& m = field_.mesh();
    const Eigen::Vector2d c = (m.vertices.row(m.triangles(0, 0)) + m.vertices.row(m.triangles(0, 1)) +
                               m.vertices.row(m.triangles(0, 2))).transpose() / 3;
    seeds_.push_back({c, Eigen::Vector2d(1, 0)});
  }

  // Traces seeds until none is left.
  void run(Streamlines& out) {
    while (!seeds_.empty()) {
      const Seed seed = seeds_.front();
      seeds_.pop_front();
      ++out.seeds_tried;
      const int t = field_.locate(seed.p);
      if (t < 0) continue;
      const Eigen::Vector2d d = field_.direction(seed.p, t, seed.direction);
      if (grid_.nearest_parallel(seed.p, d, -1, 0, options_.seed_ratio * d_sep_, 0, alive_, guide_,
                                 options_.guide_parallel_cos))
        continue;
      if (!trace_line(seed.p, t, d)) ++out.lines_dropped;
    }
  }

  // The kept lines, simplified, with the points other lines end on kept.
  void finish(double tolerance, Streamlines& out) {
    std::vector<std::vector<char>> pinned(lines_.size());
    for (size_t l = 0; l < lines_.size(); ++l) pinned[l].assign(lines_[l].size(), 0);
    for (const auto& j : joins_) {
      if (!alive_[j.line] || guide_[j.line]) continue;
      const int s = static_cast<int>(backward_size_[j.line]);
      pinned[j.line][j.index < 0 ? s : (j.sign > 0 ? s + 1 + j.index : s - 1 - j.index)] = 1;
    }
    for (size_t l = 0; l < lines_.size(); ++l) {
      if (!alive_[l] || guide_[l]) continue;
      const auto& points = lines_[l];
      std::vector<char> keep(points.size(), 0);
      keep.front() = keep.back() = 1;
      simplify(points, pinned[l], 0, points.size() - 1, tolerance, keep);
      std::vector<Eigen::Vector2d> kept;
      for (size_t k = 0; k < points.size(); ++k)
        if (keep[k]) kept.push_back(points[k]);
      out.lines.push_back(std::move(kept));
    }
  }

 private:
  struct Join {
    int line;
    double sign;
    int index;
  };

  int new_line(bool is_guide) {
    alive_.push_back(1);
    guide_.push_back(is_guide ? 1 : 0);
    lines_.emplace_back();
    backward_size_.push_back(0);
    return static_cast<int>(alive_.size()) - 1;
  }

  // Seeds every d_sep / 2 along a line: beside it on both sides (same
  // family) and on it (the crossing family).
  void queue_seeds(const std::vector<Eigen::Vector2d>& points) {
    double start = 0, next = 0;
    for (size_t k = 0; k + 1 < points.size(); ++k) {
      const Eigen::Vector2d d = points[k + 1] - points[k];
      const double length = d.norm();
      if (length == 0) continue;
      const Eigen::Vector2d t = d / length, n(-t.y(), t.x());
      for (; next <= start + length; next += 0.5 * d_sep_) {
        const Eigen::Vector2d p = points[k] + (next - start) * t;
        seeds_.push_back({p + d_sep_ * n, t});
        seeds_.push_back({p - d_sep_ * n, t});
        seeds_.push_back({p, n});
      }
      start += length;
    }
  }

  bool trace_line(const Eigen::Vector2d& seed, int t, const Eigen::Vector2d& d);
  double trace_half(Eigen::Vector2d p, int t, Eigen::Vector2d d, int line, double sign,
                    std::vector<Eigen::Vector2d>& out, int ignore = -1);

  const CrossFieldSampler& field_;
  StreamlineOptions options_;
  double d_sep_, d_test_, step_;
  SampleGrid grid_;
  std::vector<char> alive_, guide_;
  std::vector<std::vector<Eigen::Vector2d>> lines_;
  std::vector<size_t> backward_size_;
  std::vector<Join> joins_;
  std::deque<Seed> seeds_;
  Eigen::Vector2d hidden_centre_ = Eigen::Vector2d::Zero();  // samples closer than hidden_radius_ stay out of the grid
  double hidden_radius_ = 0;
};

bool Tracer::trace_line(const Eigen::Vector2d& seed, int t, const Eigen::Vector2d& d) {
  const int line = new_line(false);
  grid_.insert({seed, d, line, 0, -1});
  std::vector<Eigen::Vector2d> forward, backward;
  const double length = trace_half(seed, t, d, line, 1, forward) + trace_half(seed, t, -d, line, -1, backward);
  if (length < options_.min_length_ratio * d_sep_) {
    alive_[line] = 0;
    return false;
  }
  std::vector<Eigen::Vector2d>& points = lines_[line];
  points.assign(backward.rbegin(), backward.rend());
  points.push_back(seed);
  points.insert(points.end(), forward.begin(), forward.end());
  backward_size_[line] = backward.size();
  queue_seeds(points);
  return true;
}

// Whether the straight run from p along d reaches the line through sample
// s (its tangent line) within `length`.
bool meets_within(const Eigen::Vector2d& p, const Eigen::Vector2d& d, const Sample& s, double length) {
  const Eigen::Vector2d normal(-s.tangent.y(), s.tangent.x());
  const double gap = (p - s.p).dot(normal);
  const double approach = gap > 0 ? -d.dot(normal) : d.dot(normal);
  return gap == 0 || (approach > 0 && std::abs(gap) <= approach * length);
}

// Integrates from p along d until the line leaves the domain, meets a
// parallel line, or turns sharply; appends the points to `out` and
// returns the length traced.
double Tracer::trace_half(Eigen::Vector2d p, int t, Eigen::Vector2d d, int line, double sign,
                          std::vector<Eigen::Vector2d>& out, int ignore) {
  const double exclusion = std::max(3 * d_test_, 2 * step_);
  const int max_steps = static_cast<int>(20 * field_.diagonal() / step_) + 10;
  double arc = 0;
  for (int k = 0; k < max_steps; ++k) {
    const Eigen::Vector2d k1 = field_.direction(p, t, d);
    const Eigen::Vector2d mid = p + 0.5 * step_ * k1;
    const int tm = field_.locate(mid);
    const Eigen::Vector2d k2 = tm >= 0 ? field_.direction(mid, tm, k1) : k1;
    if (k2.dot(d) < 0.8) return arc;  // sharp turn: a singularity
    const Eigen::Vector2d q = p + step_ * k2;
    const int tq = field_.locate(q);
    if (tq < 0) {  // leaves the domain: the last segment crosses the boundary
      out.push_back(q);
      return arc + step_;
    }
    const Sample* hit = grid_.nearest_parallel(q, k2, line, sign * (arc + step_), d_test_, exclusion, alive_, guide_,
                                               options_.guide_parallel_cos, ignore);
    if (hit) {
      const Sample& s = *hit;
      if (guide_[s.line]) return arc;  // runs along a guide: stop short of it
      const Eigen::Vector2d to = s.p - p;
      if (to.norm() > 0 && to.normalized().dot(k2) > std::cos(M_PI / 6)) {
        out.push_back(s.p);  // head-on: join the other line (closes loops)
        joins_.push_back({s.line, s.arc >= 0 ? 1.0 : -1.0, s.index});
        return arc + step_;
      }
      const double run_on = 1.5 * d_test_;
      if (options_.run_on_only_to_meet && !meets_within(p, k2, s, run_on)) return arc;
      out.push_back(p + run_on * k2);  // run on to meet the line it converges to
      return arc + step_;
    }
    arc += step_;
    if ((q - hidden_centre_).norm() >= hidden_radius_)
      grid_.insert({q, k2, line, sign * arc, static_cast<int>(out.size())});
    out.push_back(q);
    p = q;
    t = tq;
    d = k2;
  }
  return arc;
}

}  // namespace

Streamlines trace_evenly_spaced_streamlines(const CrossFieldSampler& field,
                                            const std::vector<GuideLine>& guides,
                                            const StreamlineOptions& options,
                                            const std::vector<PointLine>& separatrices) {
  Tracer tracer(field, options);
  std::vector<int> ids;
  for (const auto& guide : guides) ids.push_back(tracer.add_guide(guide.points));
  for (size_t g = 0; g < guides.size(); ++g) {
    const auto& p = guides[g].points;
    if (!guides[g].extend_ends || p.size() < 2) continue;
    tracer.extend(ids[g], p.front(), (p[0] - p[1]).normalized());
    tracer.extend(ids[g], p.back(), (p[p.size() - 1] - p[p.size() - 2]).normalized());
  }
  for (const auto& s : separatrices) tracer.trace_separatrix(s.point, s.direction);
  if (guides.empty() && separatrices.empty()) tracer.seed_anywhere();
  Streamlines out;
  tracer.run(out);
  tracer.finish(options.simplify_ratio * options.spacing, out);
  return out;
}

}  // namespace voussoir
