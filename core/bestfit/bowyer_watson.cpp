#include "core/bestfit/bowyer_watson.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

namespace voussoir {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Triangle {
  std::array<int, 3> v;
  std::array<int, 3> neighbour;  // across edge (v[k], v[k+1]); -1: none
  Eigen::Vector2d circumcenter;
  double radius2;
  bool alive;
};

class Triangulation {
 public:
  explicit Triangulation(const std::vector<Eigen::Vector2d>& input, BowyerWatsonResult& result)
      : points_(input), result_(result) {
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const auto& p : points_) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector2d center = 0.5 * (lo + hi);
    const double size = std::max((hi - lo).maxCoeff(), 1e-12) * 20;
    n_ = static_cast<int>(points_.size());
    points_.push_back(center + Eigen::Vector2d(-size, -size));
    points_.push_back(center + Eigen::Vector2d(size, -size));
    points_.push_back(center + Eigen::Vector2d(0, size));
    add(n_, n_ + 1, n_ + 2);
  }

  int size() const { return n_; }

  // The original search: every live triangle, in creation order.
  std::vector<int> full_scan_cavity(int p) {
    std::vector<int> cavity;
    for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
      if (!triangles_[t].alive) continue;
      ++result_.incircle_tests;
      if (inside(t, p)) cavity.push_back(t);
    }
    return cavity;
  }

  // Walk + breadth-first search; false when it cannot vouch for the result.
  bool searched_cavity(int p, std::vector<int>& cavity) {
    cavity.clear();
    if (!valid_mesh_) return false;
    int t = static_cast<int>(triangles_.size()) - 1;
    const Eigen::Vector2d& point = points_[p];
    const long long limit = 4 * static_cast<long long>(triangles_.size()) + 64;
    for (long long step = 0;; ++step) {
      if (step > limit || t < 0) return false;
      const Triangle& triangle = triangles_[t];
      int next = -2;
      for (int j = 0; j < 3 && next == -2; ++j) {
        const int k = static_cast<int>((j + step) % 3);
        const Eigen::Vector2d& a = points_[triangle.v[k]];
        const Eigen::Vector2d& b = points_[triangle.v[(k + 1) % 3]];
        if (cross(b - a, point - a) < 0) next = triangle.neighbour[k];
      }
      if (next == -2) break;
      t = next;
    }
    // Grow from the triangle holding p through every triangle whose circle
    // passes within `reach` of p (power of p <= reach), keeping those the
    // original test removes. A removed triangle not connected to p through
    // such triangles would need p within 1e-12 r^2 of its circle and every
    // triangle between them with power <= that (Delaunay: the power of p
    // only falls along the way to p), so reach covers it with a margin of
    // 1000 for the round-off of the triangulation built so far.
    const double reach = 1e-9 * largest_radius2();
    ++stamp_;
    visited_.resize(triangles_.size(), 0);
    visited_[t] = stamp_;
    ++result_.incircle_tests;
    if (!inside(t, p)) return false;
    std::vector<int>& explored = explored_;
    explored.assign(1, t);
    const size_t explore_limit = 4096;
    for (size_t head = 0; head < explored.size(); ++head) {
      if (inside(explored[head], p)) cavity.push_back(explored[head]);
      for (int neighbour : triangles_[explored[head]].neighbour) {
        if (neighbour < 0 || visited_[neighbour] == stamp_) continue;
        visited_[neighbour] = stamp_;
        ++result_.incircle_tests;
        const Triangle& triangle = triangles_[neighbour];
        const double power = (points_[p] - triangle.circumcenter).squaredNorm() - triangle.radius2;
        if (inside(neighbour, p) || !(power > reach)) explored.push_back(neighbour);
      }
      if (explored.size() > explore_limit + 8 * cavity.size()) return false;  // reach too wide: scan instead
    }
    std::sort(cavity.begin(), cavity.end());
    bool star = false;
    searched_boundary_ = cavity_boundary(p, cavity, star);
    return star;
  }

  // The cavity's boundary as the original code found it: directed edges in
  // sorted order (the order the new triangles are created in), each with the
  // triangle outside it. `star`: one loop, seen CCW from p.
  struct BoundaryEdge {
    int a, b, outside;
    bool operator<(const BoundaryEdge& other) const { return a < other.a || (a == other.a && b < other.b); }
  };
  using Boundary = std::vector<BoundaryEdge>;
  Boundary cavity_boundary(int p, const std::vector<int>& cavity, bool& star) const {
    Boundary edges, boundary;
    for (int t : cavity)
      for (int k = 0; k < 3; ++k) edges.push_back({triangles_[t].v[k], triangles_[t].v[(k + 1) % 3], triangles_[t].neighbour[k]});
    std::sort(edges.begin(), edges.end());
    bool repeated = false;  // a directed edge twice: only after overlapping fans
    for (size_t e = 1; e < edges.size(); ++e) repeated |= !(edges[e - 1] < edges[e]);
    if (!repeated) {
      // Each directed edge once: an edge stays exactly when its reverse is not there.
      for (const BoundaryEdge& edge : edges)
        if (!std::binary_search(edges.begin(), edges.end(), BoundaryEdge{edge.b, edge.a, -1})) boundary.push_back(edge);
    } else {
      // The original bookkeeping, whose result then depends on the order.
      std::map<std::pair<int, int>, int> kept;
      for (int t : cavity) {
        const Triangle& triangle = triangles_[t];
        for (int k = 0; k < 3; ++k) {
          const int a = triangle.v[k], b = triangle.v[(k + 1) % 3];
          auto reverse = kept.find({b, a});
          if (reverse != kept.end())
            kept.erase(reverse);
          else
            kept[{a, b}] = triangle.neighbour[k];
        }
      }
      for (const auto& [edge, outside] : kept) boundary.push_back({edge.first, edge.second, outside});
    }
    star = !boundary.empty();
    for (size_t e = 0; e < boundary.size(); ++e)
      if (!(cross(points_[boundary[e].b] - points_[boundary[e].a], points_[p] - points_[boundary[e].a]) > 0) ||
          (e > 0 && boundary[e - 1].a == boundary[e].a))
        star = false;
    if (star) {  // one loop through every boundary edge
      const int first = boundary.front().a;
      int v = first;
      size_t length = 0;
      do {
        const int at = starting_at(boundary, v);
        if (at < 0) break;
        v = boundary[at].b;
        ++length;
      } while (v != first && length <= boundary.size());
      star = (v == first && length == boundary.size());
    }
    return boundary;
  }
  // Index of the boundary edge starting at v, -1 if none.
  static int starting_at(const Boundary& boundary, int v) {
    const auto it = std::lower_bound(boundary.begin(), boundary.end(), BoundaryEdge{v, std::numeric_limits<int>::min(), -1});
    return it != boundary.end() && it->a == v ? static_cast<int>(it - boundary.begin()) : -1;
  }

  // Replaces `cavity` by the fan of its boundary edges around p, exactly as
  // the original code did, and keeps the neighbours while every cavity is
  // one CCW loop (else the walk search is off for good).
  // `searched`: the cavity is the one searched_cavity just vouched for.
  void insert(int p, const std::vector<int>& cavity, bool searched) {
    bool star = searched;
    Boundary boundary = searched ? std::move(searched_boundary_) : cavity_boundary(p, cavity, star);
    star = star && valid_mesh_;
    for (int t : cavity) {
      triangles_[t].alive = false;
      count_radius(triangles_[t].radius2, -1);
      ++dead_;
    }
    const int first_created = static_cast<int>(triangles_.size());
    std::vector<std::pair<int, int>> ending;  // (end vertex, new triangle), sorted
    for (const BoundaryEdge& edge : boundary) {
      const int t = add(edge.a, edge.b, p);
      if (!star) continue;
      triangles_[t].neighbour[0] = edge.outside;  // v = (a, b, p): edge 0 is (a, b)
      if (edge.outside >= 0)
        for (int k = 0; k < 3; ++k)
          if (triangles_[edge.outside].v[k] == edge.b && triangles_[edge.outside].v[(k + 1) % 3] == edge.a)
            triangles_[edge.outside].neighbour[k] = t;
      ending.emplace_back(edge.b, t);
    }
    if (star) {
      std::sort(ending.begin(), ending.end());
      for (size_t e = 0; e < boundary.size(); ++e) {
        Triangle& created = triangles_[first_created + e];
        // edge (b, p) ~ (p, b) of the triangle starting at b; edge (p, a) ~ (a, p) of the one ending at a
        created.neighbour[1] = first_created + starting_at(boundary, boundary[e].b);
        created.neighbour[2] = std::lower_bound(ending.begin(), ending.end(), std::make_pair(boundary[e].a, -1))->second;
      }
    }
    if (!star) valid_mesh_ = false;
    if (dead_ > triangles_.size() / 2 + 1024) compact();
  }

  std::vector<std::array<int, 3>> triangles() const {
    std::vector<std::array<int, 3>> out;
    for (const auto& t : triangles_)
      if (t.alive && t.v[0] < n_ && t.v[1] < n_ && t.v[2] < n_) out.push_back(t.v);
    return out;
  }

 private:
  int add(int a, int b, int c) {
    if (cross(points_[b] - points_[a], points_[c] - points_[a]) < 0) std::swap(b, c);
    const Eigen::Vector2d pa = points_[a], ba = points_[b] - pa, ca = points_[c] - pa;
    const double d = 2 * cross(ba, ca);
    const Eigen::Vector2d offset((ca.y() * ba.squaredNorm() - ba.y() * ca.squaredNorm()) / d,
                                 (ba.x() * ca.squaredNorm() - ca.x() * ba.squaredNorm()) / d);
    triangles_.push_back({{a, b, c}, {-1, -1, -1}, pa + offset, offset.squaredNorm(), true});
    count_radius(triangles_.back().radius2, +1);
    return static_cast<int>(triangles_.size()) - 1;
  }
  // The in-circle test of the original code, verbatim.
  bool inside(int t, int p) const {
    return (points_[p] - triangles_[t].circumcenter).squaredNorm() < triangles_[t].radius2 * (1 + 1e-12);
  }
  // Drops the dead triangles, keeping the creation order (and so the result).
  void compact() {
    std::vector<int> new_index(triangles_.size(), -1);
    int count = 0;
    for (size_t t = 0; t < triangles_.size(); ++t)
      if (triangles_[t].alive) {
        new_index[t] = count;
        triangles_[count++] = triangles_[t];
      }
    triangles_.resize(count);
    triangles_.shrink_to_fit();
    for (Triangle& triangle : triangles_)
      for (int& neighbour : triangle.neighbour)
        if (neighbour >= 0) neighbour = new_index[neighbour];
    visited_.assign(triangles_.size(), 0);
    dead_ = 0;
  }

  // Alive triangles by the binary exponent of radius2 (an upper bound of
  // the largest one within a factor 2).
  void count_radius(double radius2, int change) {
    int exponent = 0;
    std::frexp(radius2, &exponent);
    const int bucket = std::isfinite(radius2) ? std::clamp(exponent + 1100, 0, 2199) : 2199;
    radius_buckets_[bucket] += change;
    if (change > 0) top_bucket_ = std::max(top_bucket_, bucket);
    while (top_bucket_ > 0 && radius_buckets_[top_bucket_] == 0) --top_bucket_;
  }
  double largest_radius2() const {
    return top_bucket_ == 2199 ? std::numeric_limits<double>::infinity() : std::ldexp(1.0, top_bucket_ - 1100);
  }

  std::vector<Eigen::Vector2d> points_;
  BowyerWatsonResult& result_;
  int n_ = 0;
  std::vector<Triangle> triangles_;  // creation order; dead ones until the next compact()
  size_t dead_ = 0;
  std::vector<int> visited_;
  int stamp_ = 0;
  Boundary searched_boundary_;
  std::vector<int> explored_;
  std::array<int, 2200> radius_buckets_{};
  int top_bucket_ = 0;
  bool valid_mesh_ = true;  // neighbours are maintained (every cavity so far was one CCW loop)
};

}  // namespace

BowyerWatsonResult bowyer_watson_delaunay(const std::vector<Eigen::Vector2d>& points,
                                          const BowyerWatsonOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  BowyerWatsonResult result;
  Triangulation triangulation(points, result);
  std::vector<int> searched;
  for (int p = 0; p < triangulation.size(); ++p) {
    ++result.insertions;
    const bool found = !options.full_scan && triangulation.searched_cavity(p, searched);
    if (!options.full_scan && !found) ++result.full_scan_insertions;
    if (options.full_scan || !found || options.check_against_full_scan) {
      const std::vector<int> scanned = triangulation.full_scan_cavity(p);
      if (found && scanned != searched) ++result.cavity_mismatches;
      triangulation.insert(p, scanned, false);
    } else {
      triangulation.insert(p, searched, true);
    }
  }
  result.triangles = triangulation.triangles();
  if (result.cavity_mismatches > 0) {
    result.success = false;
    result.message = std::to_string(result.cavity_mismatches) + " cavities differ from the full scan's";
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
