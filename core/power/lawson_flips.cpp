#include "core/power/lawson_flips.h"

#include <algorithm>
#include <Eigen/Geometry>

#include "core/cross2.h"

namespace voussoir {

LawsonFlipMesh::LawsonFlipMesh(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const Eigen::MatrixX3i& F,
                               const LawsonLocalTest& test)
    : V_(V), w_(w), test_(test) {
  const int num_triangles = static_cast<int>(F.rows());
  const long long n = V.rows();
  corners_.resize(static_cast<size_t>(num_triangles));
  for (int f = 0; f < num_triangles; ++f) corners_[f] = {F(f, 0), F(f, 1), F(f, 2)};
  alive_.assign(corners_.size(), 1);
  twin_.assign(3 * corners_.size(), -1);
  // The twin of a -> b is the first b -> a, found through per-vertex lists of outgoing halfedges.
  std::vector<int> start(static_cast<size_t>(n) + 1, 0);
  for (int h = 0; h < halfedge_count(); ++h) ++start[static_cast<size_t>(from(h)) + 1];
  for (long long v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<int> fill(start.begin(), start.end() - 1), outgoing(twin_.size());
  for (int h = 0; h < halfedge_count(); ++h) outgoing[static_cast<size_t>(fill[from(h)]++)] = h;
  for (int h = 0; h < halfedge_count(); ++h) {
    const int a = from(h), b = to(h);
    for (int k = start[b]; k < start[b + 1]; ++k)
      if (to(outgoing[static_cast<size_t>(k)]) == a) {
        twin_[h] = outgoing[static_cast<size_t>(k)];
        break;
      }
  }
  in_stack_.assign(twin_.size(), 0);
  lift();
}

LawsonFlipMesh::LawsonFlipMesh(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const Eigen::MatrixX3i& F,
                               const Eigen::MatrixX3i& neighbor, const LawsonLocalTest& test)
    : V_(V), w_(w), test_(test) {
  const int num_triangles = static_cast<int>(F.rows());
  corners_.resize(static_cast<size_t>(num_triangles));
  for (int f = 0; f < num_triangles; ++f) corners_[f] = {F(f, 0), F(f, 1), F(f, 2)};
  alive_.assign(corners_.size(), 1);
  twin_.assign(3 * corners_.size(), -1);
  // The edge opposite corner c is halfedge 3 f + c + 1; across it, the first corner of g facing f.
  for (int f = 0; f < num_triangles; ++f)
    for (int c = 0; c < 3; ++c) {
      const int g = neighbor(f, c);
      if (g < 0) continue;
      for (int d = 0; d < 3; ++d)
        if (neighbor(g, d) == f) {
          twin_[3 * f + (c + 1) % 3] = 3 * g + (d + 1) % 3;
          break;
        }
    }
  in_stack_.assign(twin_.size(), 0);
  lift();
}

void LawsonFlipMesh::lift() {
  if (test_.form != LawsonLocalTest::Form::quad_side) return;
  const Eigen::Index n = V_.rows();
  lifted_.resize(3 * static_cast<size_t>(n));
  for (Eigen::Index v = 0; v < n; ++v) {
    lifted_[3 * v] = V_(v, 0);
    lifted_[3 * v + 1] = V_(v, 1);
    lifted_[3 * v + 2] = V_.row(v).squaredNorm() - w_(v);
  }
}

double LawsonFlipMesh::orient(int a, int b, int c) const {
  const Eigen::Vector2d u = V_.row(b) - V_.row(a), v = V_.row(c) - V_.row(a);
  return cross2(u, v);
}

bool LawsonFlipMesh::strictly_left(int a, int b, int c) const {
  const Eigen::Vector2d u = V_.row(b) - V_.row(a), v = V_.row(c) - V_.row(a);
  return cross2(u, v) > test_.convex_tolerance * u.norm() * v.norm();
}

bool LawsonFlipMesh::non_regular(int h) const {
  const int g = twin_[h];
  if (g < 0) return false;
  const int i = from(h), j = to(h), k = apex(h), l = apex(g);
  if (test_.form == LawsonLocalTest::Form::lifted_rows) {
    const Eigen::Vector2d p_l = V_.row(l).transpose();
    auto row = [&](int a) {
      const Eigen::Vector2d d = V_.row(a).transpose() - p_l;
      return Eigen::Vector3d(d.x(), d.y(), d.squaredNorm() - w_(a) + w_(l));
    };
    const Eigen::Vector3d r_i = row(i), r_j = row(j), r_k = row(k);
    const double determinant = r_i.dot(r_j.cross(r_k));
    return determinant > test_.tolerance * r_i.norm() * r_j.norm() * r_k.norm();
  }
  const double* p_i = &lifted_[3 * static_cast<size_t>(i)];
  const double* p_j = &lifted_[3 * static_cast<size_t>(j)];
  const double* p_k = &lifted_[3 * static_cast<size_t>(k)];
  const double* p_l = &lifted_[3 * static_cast<size_t>(l)];
  const double ux = p_i[0] - p_l[0], uy = p_i[1] - p_l[1], lu = p_i[2] - p_l[2];
  const double vx = p_j[0] - p_l[0], vy = p_j[1] - p_l[1], lv = p_j[2] - p_l[2];
  const double tx = p_k[0] - p_l[0], ty = p_k[1] - p_l[1], lt = p_k[2] - p_l[2];
  const double det = ux * (vy * lt - lv * ty) - uy * (vx * lt - lv * tx) + lu * (vx * ty - vy * tx);
  const double size = std::max({ux * ux + uy * uy, vx * vx + vy * vy, tx * tx + ty * ty});
  return det > test_.tolerance * size * size;
}

bool LawsonFlipMesh::convex_quad(int h) const {
  const int i = from(h), j = to(h), k = apex(h), l = apex(twin_[h]);
  if (test_.form == LawsonLocalTest::Form::lifted_rows) return strictly_left(k, l, j) && strictly_left(l, k, i);
  const double scale = (V_.row(i) - V_.row(j)).squaredNorm();
  return orient(k, i, l) > test_.convex_tolerance * scale && orient(l, j, k) > test_.convex_tolerance * scale;
}

void LawsonFlipMesh::flip(int h) {
  const int g = twin_[h];
  const int t1 = h / 3, t2 = g / 3;
  const int i = from(h), j = to(h), k = apex(h), l = apex(g);
  const int twin_jk = twin_[next(h)], twin_ki = twin_[previous(h)];
  const int twin_il = twin_[next(g)], twin_lj = twin_[previous(g)];
  corners_[t1] = {k, i, l};
  corners_[t2] = {l, j, k};
  link(3 * t1 + 0, twin_ki);
  link(3 * t1 + 1, twin_il);
  link(3 * t1 + 2, 3 * t2 + 2);
  link(3 * t2 + 0, twin_lj);
  link(3 * t2 + 1, twin_jk);
}

void LawsonFlipMesh::push_edge(int h) {
  if (h < 0 || !alive_[h / 3] || twin_[h] < 0) return;
  if (twin_[h] < h) h = twin_[h];  // one entry per edge
  if (in_stack_[h]) return;
  in_stack_[h] = 1;
  stack_.push_back(h);
}

void LawsonFlipMesh::push_all_edges() {
  for (int h = 0; h < halfedge_count(); ++h) push_edge(h);
}

LawsonRun LawsonFlipMesh::run(LawsonOrder order, long long max_flips, long long& flips) {
  return order == LawsonOrder::edge_stack ? run_edge_stack(max_flips, flips) : run_triangle_stack(max_flips, flips);
}

LawsonRun LawsonFlipMesh::run_edge_stack(long long max_flips, long long& flips) {
  LawsonRun run;
  while (!stack_.empty()) {
    const int h = stack_.back();
    stack_.pop_back();
    in_stack_[h] = 0;
    if (!alive_[h / 3] || twin_[h] < 0 || !non_regular(h)) continue;
    if (!convex_quad(h)) {
      run.any_blocked = true;
      continue;
    }
    if (flips >= max_flips) {
      run.budget_ran_out = true;
      return run;
    }
    const int t1 = h / 3, t2 = twin_[h] / 3;
    flip(h);
    ++flips;
    for (int halfedge : {3 * t1 + 0, 3 * t1 + 1, 3 * t2 + 0, 3 * t2 + 1}) push_edge(halfedge);
  }
  return run;
}

LawsonRun LawsonFlipMesh::run_triangle_stack(long long max_flips, long long& flips) {
  LawsonRun run;
  const int num_triangles = static_cast<int>(corners_.size());
  std::vector<int> stack(static_cast<size_t>(num_triangles));
  std::vector<char> queued(static_cast<size_t>(num_triangles), 1);
  // First visit: each interior edge from its lower-numbered triangle only;
  // a triangle queued again after a flip checks all three.
  std::vector<char> full_check(static_cast<size_t>(num_triangles), 0);
  for (int f = 0; f < num_triangles; ++f) stack[f] = num_triangles - 1 - f;
  auto push = [&](int halfedge) {  // the triangle of halfedge
    if (halfedge < 0) return;
    const int f = halfedge / 3;
    full_check[f] = 1;
    if (!queued[f]) {
      queued[f] = 1;
      stack.push_back(f);
    }
  };
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    queued[f] = 0;
    if (!alive_[f]) continue;
    for (int c = 0; c < 3; ++c) {
      const int h = 3 * f + (c + 1) % 3;  // the edge opposite corner c
      const int g = twin_[h];
      if (g < 0 || (!full_check[f] && g / 3 < f) || !non_regular(h)) continue;
      if (!convex_quad(h)) {
        run.any_blocked = true;  // re-checked at the end: a later flip may resolve it
        continue;
      }
      if (flips >= max_flips) {
        run.budget_ran_out = true;
        return run;
      }
      const int outer_jk = twin_[next(h)], outer_ki = twin_[previous(h)];
      const int outer_il = twin_[next(g)], outer_lj = twin_[previous(g)];
      flip(h);
      ++flips;
      for (int halfedge : {h, g, outer_jk, outer_ki, outer_lj, outer_il}) push(halfedge);
      break;  // f changed; it is queued again
    }
  }
  return run;
}

std::vector<Eigen::Vector2i> LawsonFlipMesh::non_regular_edges() const {
  std::vector<Eigen::Vector2i> edges;
  for (int f = 0; f < static_cast<int>(corners_.size()); ++f) {
    if (!alive_[f]) continue;
    for (int c = 0; c < 3; ++c) {
      const int h = 3 * f + (c + 1) % 3;
      if (twin_[h] > h && non_regular(h)) edges.emplace_back(from(h), to(h));
    }
  }
  return edges;
}

std::vector<bool> LawsonFlipMesh::used_vertices() const {
  std::vector<bool> used(static_cast<size_t>(V_.rows()), false);
  for (size_t t = 0; t < corners_.size(); ++t)
    if (alive_[t])
      for (int c : corners_[t]) used[static_cast<size_t>(c)] = true;
  return used;
}

Eigen::MatrixX3i LawsonFlipMesh::triangles() const {
  const Eigen::Index count = std::count(alive_.begin(), alive_.end(), 1);
  Eigen::MatrixX3i F(count, 3);
  Eigen::Index f = 0;
  for (size_t t = 0; t < corners_.size(); ++t)
    if (alive_[t]) F.row(f++) << corners_[t][0], corners_[t][1], corners_[t][2];
  return F;
}

Eigen::MatrixX3i LawsonFlipMesh::neighbors() const {
  Eigen::MatrixX3i neighbor(static_cast<Eigen::Index>(corners_.size()), 3);
  for (int f = 0; f < static_cast<int>(corners_.size()); ++f)
    for (int c = 0; c < 3; ++c) {
      const int g = twin_[3 * f + (c + 1) % 3];
      neighbor(f, c) = g < 0 ? -1 : g / 3;
    }
  return neighbor;
}

}  // namespace voussoir
