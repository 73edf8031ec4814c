#include "core/bestfit/hausdorff_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "core/parallel_jobs.h"

namespace voussoir {
namespace {

// Below this many triangles on both sides together d_H stays on one thread
// (a thread costs about 50 us; the Table 1 fits' figures take 0.16-1.3 s).
constexpr double kTrianglesForThread = 20000;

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
  }

  long triangle_tests() const { return triangle_tests_; }

  double distance(const Eigen::Vector3d& p) {
    // The last query's nearest triangle first: samples come triangle by
    // triangle, so it is close and its distance prunes most boxes at once.
    double best = std::numeric_limits<double>::infinity();
    if (last_ >= 0) best = std::min(best, triangle_distance(p, last_));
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
          const double d = triangle_distance(p, t);
          if (d < best) best = d, last_ = t;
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

  double triangle_distance(const Eigen::Vector3d& p, int t) {
    ++triangle_tests_;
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
  int last_ = -1;
  long triangle_tests_ = 0;
};

double one_sided(const TriangleMesh& from, const TriangleMesh& to, double spacing, HausdorffWork* work) {
  NearestTriangle nearest(to);
  double worst = 0;
  long samples = 0;
  for (Eigen::Index t = 0; t < from.triangles.rows(); ++t) {
    const Eigen::Vector3d a = from.vertices.row(from.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = from.vertices.row(from.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = from.vertices.row(from.triangles(t, 2)).transpose();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int k = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 0; i <= k; ++i)
      for (int j = 0; i + j <= k; ++j) {
        const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / k) + (c - a) * (static_cast<double>(j) / k);
        worst = std::max(worst, nearest.distance(p));
        ++samples;
      }
  }
  if (work) work->samples += samples, work->triangle_tests += nearest.triangle_tests();
  return worst;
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
                          int divisions) {
  if (first.triangles.rows() == 0 || second.triangles.rows() == 0) return std::numeric_limits<double>::infinity();
  if (!(spacing > 0)) spacing = std::max(bounding_box_diagonal(first), bounding_box_diagonal(second)) / divisions;
  // The two directions on the machine's two cores (the same samples, so the
  // same distance): the figures of a 5,180-vertex fit took 4.4 % of it.
  double there = 0, back = 0;
  HausdorffWork work_there, work_back;
  ParallelJobsOptions parallel;
  parallel.min_cost_for_thread = kTrianglesForThread;
  run_parallel_jobs({[&] { there = one_sided(first, second, spacing, &work_there); },
                     [&] { back = one_sided(second, first, spacing, &work_back); }},
                    {static_cast<double>(first.triangles.rows()), static_cast<double>(second.triangles.rows())},
                    parallel);
  if (work) {
    work->samples += work_there.samples + work_back.samples;
    work->triangle_tests += work_there.triangle_tests + work_back.triangle_tests;
  }
  return std::max(there, back);
}

}  // namespace voussoir
