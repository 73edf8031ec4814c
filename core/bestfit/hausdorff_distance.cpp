#include "core/bestfit/hausdorff_distance.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "core/parallel_jobs.h"

namespace voussoir {
namespace {

// Below this much work (samples to measure, or triangles to build a hierarchy
// of) d_H stays on one thread: a thread costs about 50 us, 20,000 samples
// about 10 ms.
constexpr double kWorkForThread = 20000;

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

// Nearest triangle of a mesh by a bounding-volume hierarchy of 3D boxes
// (median splits along the longest axis, at most kLeafSize triangles a leaf),
// searched depth first, nearer child first, a box skipped when it is farther
// than the best distance so far. The bound is in 3D: a plan grid bounds only
// the plan distance, and a surface far from the other in height (the state a
// failed fit reached) then made every query visit every triangle.
// What one thread's queries keep: the last nearest triangle, and the count.
struct NearestQuery {
  int last = -1;
  long triangle_tests = 0;
};

class NearestTriangle {
 public:
  explicit NearestTriangle(const TriangleMesh& mesh) : mesh_(mesh) {
    const Eigen::Index count = mesh.triangles.rows();
    order_.resize(static_cast<size_t>(count));
    centroids_.resize(static_cast<size_t>(count));
    for (Eigen::Index t = 0; t < count; ++t) {
      order_[static_cast<size_t>(t)] = static_cast<int>(t);
      centroids_[static_cast<size_t>(t)] = (corner(t, 0) + corner(t, 1) + corner(t, 2)) / 3;
    }
    if (count > 0) build(0, static_cast<int>(count));
    std::vector<Eigen::Vector3d>().swap(centroids_);  // only the build reads them
  }

  // Const: threads share the hierarchy, each with its own query state.
  double distance(const Eigen::Vector3d& p, NearestQuery& query) const {
    // The last query's nearest triangle first: samples come triangle by
    // triangle, so it is close and its distance prunes most boxes at once.
    double best = std::numeric_limits<double>::infinity();
    if (query.last >= 0) best = std::min(best, triangle_distance(p, query.last, query));
    // Nodes to visit with their box distances, each box measured once.
    std::pair<int, double> stack[128];
    int top = 0;
    stack[top++] = {0, box_distance(nodes_[0], p)};
    while (top > 0) {
      const auto [index, lower_bound] = stack[--top];
      if (lower_bound >= best) continue;
      const Node& node = nodes_[static_cast<size_t>(index)];
      if (node.left < 0) {
        for (int k = node.begin; k < node.end; ++k) {
          const int t = order_[static_cast<size_t>(k)];
          const double d = triangle_distance(p, t, query);
          if (d < best) best = d, query.last = t;
        }
        continue;
      }
      const std::pair<int, double> left{node.left, box_distance(nodes_[static_cast<size_t>(node.left)], p)};
      const std::pair<int, double> right{node.right, box_distance(nodes_[static_cast<size_t>(node.right)], p)};
      const bool swap = right.second < left.second;
      stack[top++] = swap ? left : right;  // the nearer child is popped first
      stack[top++] = swap ? right : left;
    }
    return best;
  }

 private:
  static constexpr int kLeafSize = 4;
  struct Node {
    Eigen::Vector3d lower, upper;
    int begin = 0, end = 0;   // triangles order_[begin, end)
    int left = -1, right = -1;  // children (-1: a leaf)
  };

  Eigen::Vector3d corner(Eigen::Index t, int k) const { return mesh_.vertices.row(mesh_.triangles(t, k)).transpose(); }

  double triangle_distance(const Eigen::Vector3d& p, int t, NearestQuery& query) const {
    ++query.triangle_tests;
    return (p - closest_on_triangle(p, corner(t, 0), corner(t, 1), corner(t, 2))).norm();
  }

  static double box_distance(const Node& node, const Eigen::Vector3d& p) {
    const Eigen::Vector3d gap = (node.lower - p).cwiseMax(p - node.upper).cwiseMax(0.0);
    return gap.norm();
  }

  // Builds the node of triangles order_[begin, end) and its subtree; returns its index.
  int build(int begin, int end) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Node node;
    node.begin = begin, node.end = end;
    node.lower.setConstant(std::numeric_limits<double>::infinity());
    node.upper.setConstant(-std::numeric_limits<double>::infinity());
    Eigen::Vector3d centre_lower = node.lower, centre_upper = node.upper;
    for (int k = begin; k < end; ++k) {
      const int t = order_[static_cast<size_t>(k)];
      for (int c = 0; c < 3; ++c) node.lower = node.lower.cwiseMin(corner(t, c)), node.upper = node.upper.cwiseMax(corner(t, c));
      centre_lower = centre_lower.cwiseMin(centroids_[static_cast<size_t>(t)]);
      centre_upper = centre_upper.cwiseMax(centroids_[static_cast<size_t>(t)]);
    }
    if (end - begin > kLeafSize) {
      int axis = 0;
      (centre_upper - centre_lower).maxCoeff(&axis);
      const int middle = begin + (end - begin) / 2;
      std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                       [&](int a, int b) { return centroids_[static_cast<size_t>(a)](axis) < centroids_[static_cast<size_t>(b)](axis); });
      node.left = build(begin, middle);
      node.right = build(middle, end);
    }
    nodes_[static_cast<size_t>(index)] = node;
    return index;
  }

  const TriangleMesh& mesh_;
  std::vector<int> order_;
  std::vector<Eigen::Vector3d> centroids_;
  std::vector<Node> nodes_;
};

// Divisions of triangle t's sample lattice: its longest side over the spacing.
int sample_divisions(const TriangleMesh& from, Eigen::Index t, double spacing) {
  const Eigen::Vector3d a = from.vertices.row(from.triangles(t, 0)).transpose();
  const Eigen::Vector3d b = from.vertices.row(from.triangles(t, 1)).transpose();
  const Eigen::Vector3d c = from.vertices.row(from.triangles(t, 2)).transpose();
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  return std::max(1, static_cast<int>(std::ceil(longest / spacing)));
}

// The farthest sample of triangles [begin, end) of `from` from `to`.
struct Piece {
  const TriangleMesh* from;
  const NearestTriangle* to;
  Eigen::Index begin = 0, end = 0;
  double samples = 0;  // its cost
  double worst = 0;
  Eigen::Vector3d worst_sample = Eigen::Vector3d::Zero();
  HausdorffWork work;
};

void one_sided(Piece& piece, double spacing) {
  if (piece.begin == piece.end) return;
  const TriangleMesh& from = *piece.from;
  NearestQuery query;
  double worst = 0;
  long samples = 0;
  for (Eigen::Index t = piece.begin; t < piece.end; ++t) {
    const Eigen::Vector3d a = from.vertices.row(from.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = from.vertices.row(from.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = from.vertices.row(from.triangles(t, 2)).transpose();
    const int k = sample_divisions(from, t, spacing);
    for (int i = 0; i <= k; ++i)
      for (int j = 0; i + j <= k; ++j) {
        const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / k) + (c - a) * (static_cast<double>(j) / k);
        const double d = piece.to->distance(p, query);
        if (d > worst) worst = d, piece.worst_sample = p;
        ++samples;
      }
  }
  piece.worst = worst;
  piece.work.samples = samples;
  piece.work.triangle_tests = query.triangle_tests;
}

// One direction's triangles cut in two at half its samples, so that the two
// threads get about the same work (a target sampled 4 x 4 on Gamma_+ has
// about five times the samples of the surface it is compared with).
void add_halves(const TriangleMesh& from, const NearestTriangle& to, double spacing, std::vector<Piece>& pieces) {
  const Eigen::Index count = from.triangles.rows();
  std::vector<double> cumulative(static_cast<size_t>(count) + 1, 0.0);
  for (Eigen::Index t = 0; t < count; ++t) {
    const double k = sample_divisions(from, t, spacing);
    cumulative[static_cast<size_t>(t) + 1] = cumulative[static_cast<size_t>(t)] + (k + 1) * (k + 2) / 2;
  }
  const auto middle = static_cast<Eigen::Index>(
      std::lower_bound(cumulative.begin(), cumulative.end(), cumulative.back() / 2) - cumulative.begin());
  pieces.push_back({&from, &to, 0, middle, cumulative[static_cast<size_t>(middle)], 0, {}, {}});
  pieces.push_back({&from, &to, middle, count, cumulative.back() - cumulative[static_cast<size_t>(middle)], 0, {}, {}});
}

}  // namespace

TriangleMesh triangle_mesh(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces) {
  TriangleMesh mesh;
  mesh.vertices = vertices;
  std::vector<Eigen::Vector3i> corners;
  for (const auto& face : faces)
    for (size_t k = 1; k + 1 < face.size(); ++k) corners.emplace_back(face[0], face[k], face[k + 1]);
  mesh.triangles.resize(static_cast<Eigen::Index>(corners.size()), 3);
  for (size_t t = 0; t < corners.size(); ++t) mesh.triangles.row(static_cast<Eigen::Index>(t)) = corners[t].transpose();
  return mesh;
}

double bounding_box_diagonal(const TriangleMesh& mesh) {
  if (mesh.vertices.rows() == 0) return 0;
  return (mesh.vertices.colwise().maxCoeff() - mesh.vertices.colwise().minCoeff()).norm();
}

double hausdorff_distance(const TriangleMesh& first, const TriangleMesh& second, double spacing, HausdorffWork* work,
                          int divisions, HausdorffWorst* worst_at) {
  if (first.triangles.rows() == 0 || second.triangles.rows() == 0) return std::numeric_limits<double>::infinity();
  if (!(spacing > 0)) spacing = std::max(bounding_box_diagonal(first), bounding_box_diagonal(second)) / divisions;
  // Both directions, each in two halves, on the machine's two cores: the
  // same samples, so the same distance (the figures of a 5,180-vertex fit
  // took 4.4 % of it, 1.4 s). The two hierarchies first, one a thread; the
  // halves of a direction share its hierarchy.
  ParallelJobsOptions parallel;
  parallel.min_cost_for_thread = kWorkForThread;
  std::unique_ptr<NearestTriangle> to_second, to_first;
  run_parallel_jobs({[&] { to_second = std::make_unique<NearestTriangle>(second); },
                     [&] { to_first = std::make_unique<NearestTriangle>(first); }},
                    {static_cast<double>(second.triangles.rows()), static_cast<double>(first.triangles.rows())},
                    parallel);
  std::vector<Piece> pieces;
  add_halves(first, *to_second, spacing, pieces);
  add_halves(second, *to_first, spacing, pieces);
  std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.samples > b.samples; });
  std::vector<std::function<void()>> jobs;
  std::vector<double> costs;
  for (Piece& piece : pieces) {
    jobs.push_back([&piece, spacing] { one_sided(piece, spacing); });
    costs.push_back(piece.samples);
  }
  run_parallel_jobs(jobs, costs, parallel);
  double worst = 0;
  for (const Piece& piece : pieces) {
    if (piece.worst > worst && worst_at) *worst_at = {piece.worst_sample, piece.from == &first};
    worst = std::max(worst, piece.worst);
    if (work) work->samples += piece.work.samples, work->triangle_tests += piece.work.triangle_tests;
  }
  return worst;
}

}  // namespace voussoir
