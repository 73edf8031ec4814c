#pragma once
// The one Lawson edge-flip engine of weighted plan triangulations (Liu et al.
// 2013, Sec. 3.2, "Constructing the regular triangulation", step 1): an
// interior edge that is not locally regular (its lifted far apex lies below the
// plane of its lifted triangle, the sign of the Hodge star of Liu Eq. 4) and
// whose quadrilateral is strictly convex is flipped and the edges around it are
// queued again, until none is left or the flip budget runs out. Boundary edges
// are never flipped, so the plan boundary is kept.
//
// The local test and the visiting order are options, so that each caller keeps
// its results bit for bit:
//   locally_regular_triangulation (hidden-vertex removal, Step 2, on top):
//     LawsonLocalTest::lifted_rows(), LawsonOrder::edge_stack;
//   flip_to_locally_regular (the processing loops' fast path):
//     LawsonLocalTest::quad_side(tolerance), LawsonOrder::triangle_stack.
// The flip, the link update, the queue, the budget and the final scan are
// shared. Both tests are tolerance-based (none is exact); they differ in how
// the determinant is formed and normalised, which decides near-co-circular
// quadrilaterals.

#include <Eigen/Core>
#include <array>
#include <vector>

namespace voussoir {

// The local test of an interior edge i -> j with left apex k and right apex l.
struct LawsonLocalTest {
  enum class Form {
    // Rows (p_a - p_l, |p_a - p_l|^2 - w_a + w_l) for a = i, j, k; non-regular when
    // det > tolerance x |r_i| |r_j| |r_k|. Convex when each new corner turns left
    // by more than convex_tolerance x |u| |v| (u, v its two sides).
    lifted_rows,
    // Lifted points (x, y, |p|^2 - w) minus the one of l; non-regular when
    // det > tolerance x (largest squared side from l)^2. Convex when both new
    // triangles have orientation > convex_tolerance x |i - j|^2.
    quad_side,
  };
  Form form = Form::lifted_rows;
  double tolerance = 1e-12;
  double convex_tolerance = 1e-12;

  static LawsonLocalTest lifted_rows(double tolerance = 1e-12) { return {Form::lifted_rows, tolerance, 1e-12}; }
  static LawsonLocalTest quad_side(double tolerance = 1e-12) { return {Form::quad_side, tolerance, 1e-14}; }
};

enum class LawsonOrder {
  // A stack of edges; a flip queues the four outer edges of its quadrilateral.
  edge_stack,
  // A stack of triangles, first visit from the lower-numbered side only; a flip
  // queues the two triangles and their four neighbours.
  triangle_stack,
};

struct LawsonRun {
  bool budget_ran_out = false;
  bool any_blocked = false;  // a non-regular edge with a non-convex quadrilateral was met
};

// Triangles with halfedges: halfedge 3t + c runs from corner c to corner c + 1
// of triangle t; twin -1 on the boundary. Triangles can be removed (alive 0)
// by a caller that re-triangulates (hidden-vertex removal).
class LawsonFlipMesh {
 public:
  // V #V by 2 plan positions; w #V weights; F #F by 3 CCW triangles. The
  // adjacency is built from F, or taken from neighbor (#F by 3: the triangle
  // across the edge opposite corner c, -1 on the boundary). V and w must
  // outlive the mesh.
  LawsonFlipMesh(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const Eigen::MatrixX3i& F,
                 const LawsonLocalTest& test);
  LawsonFlipMesh(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const Eigen::MatrixX3i& F,
                 const Eigen::MatrixX3i& neighbor, const LawsonLocalTest& test);

  int from(int h) const { return corners_[h / 3][h % 3]; }
  int to(int h) const { return corners_[h / 3][(h % 3 + 1) % 3]; }
  int apex(int h) const { return corners_[h / 3][(h % 3 + 2) % 3]; }
  int twin(int h) const { return twin_[h]; }
  static int next(int h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }
  static int previous(int h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }
  int halfedge_count() const { return static_cast<int>(twin_.size()); }
  bool alive(int t) const { return alive_[t] != 0; }

  // Interior halfedge h is not locally regular (false on the boundary).
  bool non_regular(int h) const;
  // The quadrilateral of interior halfedge h is strictly convex (h can flip).
  bool convex_quad(int h) const;
  // (i, j, k) + (j, i, l) -> (k, i, l) + (l, j, k), links updated; queues nothing.
  void flip(int h);

  // Edge stack: queue the edge of h (once per edge; boundary and dead ones are skipped).
  void push_edge(int h);
  void push_all_edges();
  // Flips in the given order until the queue is empty or flips reaches max_flips.
  // The edge stack persists between runs; the triangle stack starts from every triangle.
  LawsonRun run(LawsonOrder order, long long max_flips, long long& flips);

  // Interior non-regular edges as (from, to), triangle by triangle, corner by corner.
  std::vector<Eigen::Vector2i> non_regular_edges() const;
  std::vector<bool> used_vertices() const;  // #V flags: a corner of a live triangle
  Eigen::MatrixX3i triangles() const;       // the live triangles, in slot order
  Eigen::MatrixX3i neighbors() const;       // #F by 3 adjacency in the format of the constructor

 protected:
  void link(int a, int b) {
    twin_[a] = b;
    if (b >= 0) twin_[b] = a;
  }
  double orient(int a, int b, int c) const;
  bool strictly_left(int a, int b, int c) const;  // by more than convex_tolerance x |b - a| |c - a|

  const Eigen::MatrixX2d& V_;
  const Eigen::VectorXd& w_;
  LawsonLocalTest test_;
  std::vector<double> lifted_;  // (x, y, |p|^2 - w) per vertex for Form::quad_side
  std::vector<std::array<int, 3>> corners_;
  std::vector<char> alive_;
  std::vector<int> twin_;

 private:
  void lift();
  LawsonRun run_edge_stack(long long max_flips, long long& flips);
  LawsonRun run_triangle_stack(long long max_flips, long long& flips);

  std::vector<char> in_stack_;  // edge stack membership, by canonical halfedge
  std::vector<int> stack_;
};

}  // namespace voussoir
