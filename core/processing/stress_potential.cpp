#include "core/processing/stress_potential.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/cross2.h"
#include "core/power/triangle_edge_topology.h"

namespace voussoir {

Eigen::VectorXd stress_potential_from_weights(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w) {
  return 0.5 * (V.rowwise().squaredNorm() - w);
}

Eigen::VectorXd weights_from_stress_potential(const Eigen::MatrixX2d& V, const Eigen::VectorXd& phi) {
  return V.rowwise().squaredNorm() - 2 * phi;
}

namespace {

class Quadratic final : public StressPotentialField {
 public:
  explicit Quadratic(const QuadraticPotential& q) : q_(q) {}
  double value(const Eigen::Vector2d& p) const override {
    return q_.a * p.x() * p.x() + q_.b * p.y() * p.y() + q_.c * p.x() * p.y() + q_.d * p.x() + q_.e * p.y() + q_.f;
  }
  Eigen::Vector2d gradient(const Eigen::Vector2d& p) const override {
    return {2 * q_.a * p.x() + q_.c * p.y() + q_.d, 2 * q_.b * p.y() + q_.c * p.x() + q_.e};
  }
  Eigen::Matrix2d hessian(const Eigen::Vector2d&) const override {
    Eigen::Matrix2d h;
    h << 2 * q_.a, q_.c, q_.c, 2 * q_.b;
    return h;
  }

 private:
  QuadraticPotential q_;
};

class PiecewiseLinear final : public StressPotentialField {
 public:
  PiecewiseLinear(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::VectorXd& values)
      : V_(V), F_(F), values_(values) {
    lo_ = V.colwise().minCoeff().transpose();
    hi_ = V.colwise().maxCoeff().transpose();
    const double extent = std::max((hi_ - lo_).maxCoeff(), 1e-300);
    cells_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(F.rows()) / 2)));
    cell_size_ = extent / cells_ * (1 + 1e-9);
    buckets_.assign(static_cast<size_t>(cells_) * cells_, {});
    gradients_.resize(F.rows(), 2);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      Eigen::Vector2d tlo = a.cwiseMin(b).cwiseMin(c), thi = a.cwiseMax(b).cwiseMax(c);
      const int x0 = cell(tlo.x(), 0), x1 = cell(thi.x(), 0), y0 = cell(tlo.y(), 1), y1 = cell(thi.y(), 1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) buckets_[static_cast<size_t>(y) * cells_ + x].push_back(static_cast<int>(f));
      // Gradient of the linear interpolant.
      const Eigen::Vector2d u = b - a, v = c - a;
      const double du = values(F(f, 1)) - values(F(f, 0)), dv = values(F(f, 2)) - values(F(f, 0));
      const double det = cross2(u, v);
      gradients_.row(f) << (du * v.y() - dv * u.y()) / det, (dv * u.x() - du * v.x()) / det;
    }
    // Continuous gradient: area-weighted vertex averages of the triangle
    // gradients, interpolated linearly (the fixed-point update Liu Eq. 14 chatters
    // on a discontinuous one).
    vertex_gradients_ = Eigen::MatrixX2d::Zero(V.rows(), 2);
    Eigen::VectorXd area_sum = Eigen::VectorXd::Zero(V.rows());
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      const double area = std::abs(cross2(b - a, c - a));
      for (int k = 0; k < 3; ++k) {
        vertex_gradients_.row(F(f, k)) += area * gradients_.row(f);
        area_sum(F(f, k)) += area;
      }
    }
    for (Eigen::Index i = 0; i < V.rows(); ++i)
      if (area_sum(i) > 0) vertex_gradients_.row(i) /= area_sum(i);
  }
  double value(const Eigen::Vector2d& p) const override {
    Eigen::Vector3d barycentric;
    const int f = locate(p, barycentric);
    const Eigen::Vector2d a = V_.row(F_(f, 0));
    return values_(F_(f, 0)) + gradients_.row(f).dot(p - a);
  }
  Eigen::Vector2d gradient(const Eigen::Vector2d& p) const override {
    Eigen::Vector3d barycentric;
    const int f = locate(p, barycentric);
    if (!smooth_gradient_) return gradients_.row(f).transpose();
    barycentric = barycentric.cwiseMax(0.0);
    barycentric /= barycentric.sum();
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) g += barycentric(k) * vertex_gradients_.row(F_(f, k)).transpose();
    return g;
  }
  bool smooth_gradient_ = false;
  Eigen::Matrix2d hessian(const Eigen::Vector2d&) const override { return Eigen::Matrix2d::Zero(); }

 private:
  int cell(double coordinate, int axis) const {
    const int index = static_cast<int>(std::floor((coordinate - lo_(axis)) / cell_size_));
    return std::clamp(index, 0, cells_ - 1);
  }
  Eigen::Vector3d barycentric_of(int f, const Eigen::Vector2d& p) const {
    const Eigen::Vector2d a = V_.row(F_(f, 0)), b = V_.row(F_(f, 1)), c = V_.row(F_(f, 2));
    const double area = cross2(b - a, c - a);
    return {cross2(b - p, c - p) / area, cross2(c - p, a - p) / area, cross2(a - p, b - p) / area};
  }
  // The containing triangle, or the one whose smallest barycentric coordinate
  // is largest among the nearest buckets' triangles.
  int locate(const Eigen::Vector2d& p, Eigen::Vector3d& barycentric) const {
    const int cx = cell(p.x(), 0), cy = cell(p.y(), 1);
    int best = -1;
    double best_score = -1e300;
    for (int ring = 0; ring < cells_; ++ring) {
      for (int y = std::max(0, cy - ring); y <= std::min(cells_ - 1, cy + ring); ++y)
        for (int x = std::max(0, cx - ring); x <= std::min(cells_ - 1, cx + ring); ++x) {
          if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring) continue;
          for (int f : buckets_[static_cast<size_t>(y) * cells_ + x]) {
            const Eigen::Vector3d b = barycentric_of(f, p);
            const double score = b.minCoeff();
            if (score > best_score) {
              best_score = score;
              best = f;
              barycentric = b;
              if (score >= -1e-12) return f;
            }
          }
        }
      if (best >= 0 && ring >= 1) break;
    }
    return best >= 0 ? best : 0;
  }

  Eigen::MatrixX2d V_;
  Eigen::MatrixX3i F_;
  Eigen::VectorXd values_;
  Eigen::MatrixX2d gradients_, vertex_gradients_;
  Eigen::Vector2d lo_, hi_;
  int cells_ = 1;
  double cell_size_ = 1;
  std::vector<std::vector<int>> buckets_;
};

// A smooth field through scattered samples: at every query a weighted
// least-squares quadratic over the samples within `radius` (weights
// (1 - d^2 / r^2)^4), so value, gradient and Hessian are consistent and smooth.
class MovingLeastSquares final : public StressPotentialField {
 public:
  // Samples sorted into square buckets of half the radius, row by row, stored as
  // contiguous (x, y, value) triples: a query scans one contiguous run per bucket row,
  // cut to the rows and columns that meet its disc.
  MovingLeastSquares(const Eigen::MatrixX2d& samples, const Eigen::VectorXd& values, double radius)
      : radius_(radius), cell_size_(0.5 * radius) {
    lo_ = samples.colwise().minCoeff().transpose();
    const Eigen::Vector2d hi = samples.colwise().maxCoeff().transpose();
    cells_x_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo_.x()) / cell_size_)));
    cells_y_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo_.y()) / cell_size_)));
    start_.assign(static_cast<size_t>(cells_x_) * cells_y_ + 1, 0);
    std::vector<int> bucket(static_cast<size_t>(samples.rows()));
    for (Eigen::Index i = 0; i < samples.rows(); ++i) {
      bucket[i] = cell_y(samples(i, 1)) * cells_x_ + cell_x(samples(i, 0));
      ++start_[static_cast<size_t>(bucket[i]) + 1];
    }
    for (size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    points_.resize(3 * static_cast<size_t>(samples.rows()));
    for (Eigen::Index i = 0; i < samples.rows(); ++i) {
      const size_t slot = 3 * static_cast<size_t>(fill[bucket[i]]++);
      points_[slot] = samples(i, 0);
      points_[slot + 1] = samples(i, 1);
      points_[slot + 2] = values(i);
    }
  }
  // f, f_x, f_y, f_xy from one fit.
  std::array<double, 4> sample(const Eigen::Vector2d& p) const {
    const Eigen::Matrix<double, 6, 1> c = fit(p);
    return {c(0), c(1), c(2), c(4)};
  }
  double value(const Eigen::Vector2d& p) const override { return fit(p)(0); }
  Eigen::Vector2d gradient(const Eigen::Vector2d& p) const override { return fit(p).segment<2>(1); }
  Eigen::Matrix2d hessian(const Eigen::Vector2d& p) const override {
    const Eigen::Matrix<double, 6, 1> c = fit(p);
    Eigen::Matrix2d h;
    h << 2 * c(3), c(4), c(4), 2 * c(5);
    return h;
  }

 private:
  int cell_x(double x) const { return std::clamp(static_cast<int>((x - lo_.x()) / cell_size_), 0, cells_x_ - 1); }
  int cell_y(double y) const { return std::clamp(static_cast<int>((y - lo_.y()) / cell_size_), 0, cells_y_ - 1); }
  // Coefficients of c0 + c1 dx + c2 dy + c3 dx^2 + c4 dx dy + c5 dy^2 around p.
  Eigen::Matrix<double, 6, 1> fit(const Eigen::Vector2d& p) const {
    for (double grow = 1; ; grow *= 1.5) {
      const double r = radius_ * grow;
      // The weighted normal equations of the basis (1, dx, dy, dx^2, dx dy, dy^2) from
      // the 15 moments sum w dx^a dy^b (a + b <= 4) and the 6 right-hand moments
      // sum w v dx^a dy^b (a + b <= 2), accumulated by hand (the fits dominate the
      // construction of the estimated Phi_0).
      double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0, m30 = 0, m21 = 0, m12 = 0, m03 = 0;
      double m40 = 0, m31 = 0, m22 = 0, m13 = 0, m04 = 0;
      double r00 = 0, r10 = 0, r01 = 0, r20 = 0, r11 = 0, r02 = 0;
      int count = 0;
      const double inverse_r = 1 / r;
      const int y0 = cell_y(p.y() - r), y1 = cell_y(p.y() + r);
      for (int y = y0; y <= y1; ++y) {
        // The part of this bucket row that meets the disc of radius r around p.
        const double row_lo = lo_.y() + y * cell_size_, row_hi = row_lo + cell_size_;
        const double gap = std::max({0.0, row_lo - p.y(), p.y() - row_hi});  // samples lie in [row_lo, row_hi]
        if (gap >= r) continue;
        const double half_width = std::sqrt(r * r - gap * gap);
        const int x0 = cell_x(p.x() - half_width), x1 = cell_x(p.x() + half_width);
        const size_t begin = start_[static_cast<size_t>(y) * cells_x_ + x0], end = start_[static_cast<size_t>(y) * cells_x_ + x1 + 1];
        for (size_t slot = 3 * begin; slot < 3 * end; slot += 3) {
          const double dx = (points_[slot] - p.x()) * inverse_r, dy = (points_[slot + 1] - p.y()) * inverse_r;
          const double xx = dx * dx, xy = dx * dy, yy = dy * dy;
          const double q = 1 - xx - yy;
          if (q <= 0) continue;
          const double q2 = q * q, weight = q2 * q2;
          const double wx = weight * dx, wy = weight * dy, wxx = weight * xx, wxy = weight * xy, wyy = weight * yy;
          m00 += weight, m10 += wx, m01 += wy, m20 += wxx, m11 += wxy, m02 += wyy;
          m30 += wxx * dx, m21 += wxx * dy, m12 += wyy * dx, m03 += wyy * dy;
          m40 += wxx * xx, m31 += wxx * xy, m22 += wxx * yy, m13 += wxy * yy, m04 += wyy * yy;
          const double value = points_[slot + 2];
          r00 += weight * value, r10 += wx * value, r01 += wy * value;
          r20 += wxx * value, r11 += wxy * value, r02 += wyy * value;
          ++count;
        }
      }
      Eigen::Matrix<double, 6, 6> normal;
      normal << m00, m10, m01, m20, m11, m02,
                m10, m20, m11, m30, m21, m12,
                m01, m11, m02, m21, m12, m03,
                m20, m30, m21, m40, m31, m22,
                m11, m21, m12, m31, m22, m13,
                m02, m12, m03, m22, m13, m04;
      Eigen::Matrix<double, 6, 1> rhs;
      rhs << r00, r10, r01, r20, r11, r02;
      if (count >= 12 || grow > 50) {
        Eigen::Matrix<double, 6, 1> c = normal.ldlt().solve(rhs);
        // Back from scaled coordinates d = (q - p) / r.
        c(1) /= r, c(2) /= r, c(3) /= r * r, c(4) /= r * r, c(5) /= r * r;
        if (c.allFinite()) return c;
        if (grow > 50) return Eigen::Matrix<double, 6, 1>::Zero();
      }
    }
  }

  double radius_, cell_size_;
  Eigen::Vector2d lo_;
  int cells_x_ = 1, cells_y_ = 1;
  std::vector<int> start_;       // bucket b's samples are [start_[b], start_[b + 1])
  std::vector<double> points_;   // x, y, value per sample in bucket order
};

// A C1 bicubic Hermite interpolant on a regular grid of nodes carrying f,
// f_x, f_y and f_xy (sampled once from a smooth field), so evaluations are
// cheap and the gradient is the exact derivative of the value. Each cell's
// patch is stored as its 4 x 4 monomial coefficients in the local (s, t), so an
// evaluation is one cell lookup and a few small dot products (no basis rebuild).
class HermiteGrid final : public StressPotentialField {
 public:
  // sample(p) returns f, f_x, f_y, f_xy at p.
  HermiteGrid(const std::function<std::array<double, 4>(const Eigen::Vector2d&)>& sample, const Eigen::Vector2d& lo,
              const Eigen::Vector2d& hi, double spacing) {
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(spacing);
    lo_ = lo - margin;
    const Eigen::Vector2d extent = hi + margin - lo_;
    nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / spacing)));
    ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / spacing)));
    hx_ = extent.x() / nx_;
    hy_ = extent.y() / ny_;
    std::vector<std::array<double, 4>> node(static_cast<size_t>(nx_ + 1) * (ny_ + 1));
    for (int j = 0; j <= ny_; ++j)
      for (int i = 0; i <= nx_; ++i) node[static_cast<size_t>(j) * (nx_ + 1) + i] = sample(lo_ + Eigen::Vector2d(i * hx_, j * hy_));
    // Monomial coefficients of the Hermite basis (value at 0, value at 1, slope at 0, slope at 1):
    // column A = basis A, row k = coefficient of s^k.
    Eigen::Matrix4d M;
    M << 1, 0, 0, 0,
         0, 0, 1, 0,
        -3, 3, -2, -1,
         2, -2, 1, 1;
    cells_.resize(static_cast<size_t>(nx_) * ny_);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        Eigen::Matrix4d G;  // G(A, B): coefficient of basis_A(s) basis_B(t)
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) {
            const std::array<double, 4>& n = node[static_cast<size_t>(j + b) * (nx_ + 1) + i + a];
            G(a, b) = n[0];
            G(2 + a, b) = hx_ * n[1];
            G(a, 2 + b) = hy_ * n[2];
            G(2 + a, 2 + b) = hx_ * hy_ * n[3];
          }
        cells_[static_cast<size_t>(j) * nx_ + i] = M * G * M.transpose();
      }
  }
  double value(const Eigen::Vector2d& p) const override {
    double s, t;
    const Eigen::Matrix4d& C = locate(p, s, t);
    const Eigen::Vector4d S(1, s, s * s, s * s * s), T(1, t, t * t, t * t * t);
    return S.dot(C * T);
  }
  Eigen::Vector2d gradient(const Eigen::Vector2d& p) const override {
    double s, t;
    const Eigen::Matrix4d& C = locate(p, s, t);
    const Eigen::Vector4d S(1, s, s * s, s * s * s), T(1, t, t * t, t * t * t);
    const Eigen::Vector4d dS(0, 1, 2 * s, 3 * s * s), dT(0, 1, 2 * t, 3 * t * t);
    return {dS.dot(C * T) / hx_, S.dot(C * dT) / hy_};
  }
  Eigen::Matrix2d hessian(const Eigen::Vector2d& p) const override {
    Eigen::Vector2d g;
    Eigen::Matrix2d h;
    gradient_and_hessian(p, g, h);
    return h;
  }
  void gradient_and_hessian(const Eigen::Vector2d& p, Eigen::Vector2d& gradient_out,
                            Eigen::Matrix2d& hessian_out) const override {
    double s, t;
    const Eigen::Matrix4d& C = locate(p, s, t);
    const Eigen::Vector4d S(1, s, s * s, s * s * s), T(1, t, t * t, t * t * t);
    const Eigen::Vector4d dS(0, 1, 2 * s, 3 * s * s), dT(0, 1, 2 * t, 3 * t * t);
    const Eigen::Vector4d ddS(0, 0, 2, 6 * s), ddT(0, 0, 2, 6 * t);
    const Eigen::Vector4d CT = C * T, CdT = C * dT;
    gradient_out << dS.dot(CT) / hx_, S.dot(CdT) / hy_;
    const double xy = dS.dot(CdT) / (hx_ * hy_);
    hessian_out << ddS.dot(CT) / (hx_ * hx_), xy, xy, S.dot(C * ddT) / (hy_ * hy_);
  }

 private:
  const Eigen::Matrix4d& locate(const Eigen::Vector2d& p, double& s, double& t) const {
    const double u = (p.x() - lo_.x()) / hx_, v = (p.y() - lo_.y()) / hy_;
    const int i = std::clamp(static_cast<int>(std::floor(u)), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>(std::floor(v)), 0, ny_ - 1);
    s = u - i;
    t = v - j;
    return cells_[static_cast<size_t>(j) * nx_ + i];
  }

  Eigen::Vector2d lo_;
  int nx_ = 1, ny_ = 1;
  double hx_ = 1, hy_ = 1;
  std::vector<Eigen::Matrix4d> cells_;
};

// Counter-clockwise ordered neighbours of every vertex; for a boundary vertex
// the ring starts at the neighbour after which the boundary lies (open ring).
struct Rings {
  std::vector<std::vector<int>> ring;
  std::vector<bool> boundary;
};

Rings vertex_rings(const Eigen::MatrixX3i& F, int n) {
  // For every vertex v the pairs (u, w) of its CCW triangles (v, u, w), in flat
  // per-vertex lists (the subdivision calls this on thousands of vertices).
  std::vector<int> start(static_cast<size_t>(n) + 1, 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) ++start[static_cast<size_t>(F(f, c)) + 1];
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<std::pair<int, int>> next(static_cast<size_t>(start[n]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) next[static_cast<size_t>(fill[F(f, c)]++)] = {F(f, (c + 1) % 3), F(f, (c + 2) % 3)};
  Rings rings;
  rings.ring.resize(static_cast<size_t>(n));
  rings.boundary.assign(static_cast<size_t>(n), false);
  for (int v = 0; v < n; ++v) {
    const auto begin = next.begin() + start[v], end = next.begin() + start[v + 1];
    if (begin == end) continue;
    auto successor = [&](int u) {
      for (auto it = begin; it != end; ++it)
        if (it->first == u) return it->second;
      return -1;
    };
    // A boundary vertex has a u that is never a successor.
    int first = begin->first;
    for (auto it = begin; it != end; ++it) {
      bool is_target = false;
      for (auto other = begin; other != end; ++other)
        if (other->second == it->first) is_target = true;
      if (!is_target) {
        first = it->first;
        rings.boundary[v] = true;
        break;
      }
    }
    int u = first;
    const size_t count = static_cast<size_t>(end - begin);
    rings.ring[v].reserve(count + 1);
    for (size_t guard = 0; guard <= count; ++guard) {
      rings.ring[v].push_back(u);
      u = successor(u);
      if (u < 0 || u == first) break;
    }
  }
  return rings;
}

using Stencil = std::vector<std::pair<int, double>>;

// Zorin's weights for valence k >= 5, s_j = (1/4 + cos(2 pi j / k) + cos(4 pi j / k) / 2) / k,
// computed once per valence (the subdivision asks for them at thousands of edges).
class ValenceWeights {
 public:
  const std::vector<double>& operator()(int k) {
    if (static_cast<int>(table_.size()) <= k) table_.resize(static_cast<size_t>(k) + 1);
    std::vector<double>& weights = table_[static_cast<size_t>(k)];
    if (weights.empty())
      for (int j = 0; j < k; ++j) weights.push_back((0.25 + std::cos(2 * M_PI * j / k) + 0.5 * std::cos(4 * M_PI * j / k)) / k);
    return weights;
  }

 private:
  std::vector<std::vector<double>> table_;
};

// Zorin's one-sided stencil around interior vertex `center` (valence k) for
// the edge towards ring[offset], without the 3/4 weight of the centre.
void irregular_stencil(const std::vector<int>& ring, int offset, double scale, ValenceWeights& valence_weights,
                       Stencil& stencil) {
  const int k = static_cast<int>(ring.size());
  auto at = [&](int j) { return ring[static_cast<size_t>(((offset + j) % k + k) % k)]; };
  if (k == 3) {
    stencil.push_back({at(0), scale * 5.0 / 12});
    stencil.push_back({at(1), -scale / 12});
    stencil.push_back({at(2), -scale / 12});
    return;
  }
  if (k == 4) {
    stencil.push_back({at(0), scale * 3.0 / 8});
    stencil.push_back({at(2), -scale / 8});
    return;
  }
  const std::vector<double>& weights = valence_weights(k);
  for (int j = 0; j < k; ++j) stencil.push_back({at(j), scale * weights[static_cast<size_t>(j)]});
}

int position_in(const std::vector<int>& ring, int v) {
  for (size_t i = 0; i < ring.size(); ++i)
    if (ring[i] == v) return static_cast<int>(i);
  return -1;
}

}  // namespace

std::unique_ptr<StressPotentialField> make_quadratic_potential(const QuadraticPotential& q) {
  return std::make_unique<Quadratic>(q);
}

QuadraticPotential parse_quadratic_potential(const std::string& text) {
  if (text == "fig6") return {1, 5, 1, 0, 0, 0};
  if (text == "fig8") return {0.5, 0.5, 0, 0, 0, 0};
  std::vector<double> c;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    size_t used = 0;
    const double value = std::stod(item, &used);
    if (used != item.size()) throw std::invalid_argument("not a number: '" + item + "'");
    c.push_back(value);
  }
  if (c.size() != 3 && c.size() != 6)
    throw std::invalid_argument("a quadratic potential is 'a,b,c' or 'a,b,c,d,e,f' (a x^2 + b y^2 + c xy + d x + e y + f)");
  c.resize(6, 0.0);
  return {c[0], c[1], c[2], c[3], c[4], c[5]};
}

void butterfly_subdivide(Eigen::MatrixX2d& V, Eigen::MatrixX3i& F, Eigen::VectorXd& values, bool move_positions) {
  const int n = static_cast<int>(V.rows());
  const Rings rings = vertex_rings(F, n);
  // One midpoint per edge of the shared topology, numbered in order of first use.
  const TriangleEdgeTopology topology = triangle_edge_topology(F, n);
  std::vector<int> midpoint(static_cast<size_t>(topology.edges.rows()), -1);
  std::vector<Eigen::Vector2d> new_positions;
  std::vector<double> new_values;
  new_positions.reserve(static_cast<size_t>(2 * F.rows()));
  new_values.reserve(static_cast<size_t>(2 * F.rows()));
  ValenceWeights valence_weights;
  Stencil stencil;  // reused by every edge (no allocation per edge)
  auto regular = [&](int v) { return !rings.boundary[v] && rings.ring[v].size() == 6; };
  auto edge_vertex = [&](int a, int b, int edge) {
    if (midpoint[static_cast<size_t>(edge)] >= 0) return midpoint[static_cast<size_t>(edge)];
    stencil.clear();
    const bool boundary_a = rings.boundary[a], boundary_b = rings.boundary[b];
    const int in_a = position_in(rings.ring[a], b), in_b = position_in(rings.ring[b], a);
    const bool boundary_edge = boundary_a && boundary_b &&
                               ((in_a == 0 || in_a == static_cast<int>(rings.ring[a].size()) - 1) &&
                                (in_b == 0 || in_b == static_cast<int>(rings.ring[b].size()) - 1));
    if (boundary_edge) {
      // 4-point rule along the boundary polyline.
      const std::vector<int>& ring_a = rings.ring[a];
      const std::vector<int>& ring_b = rings.ring[b];
      const int before_a = in_a == 0 ? ring_a.back() : ring_a.front();
      const int after_b = in_b == 0 ? ring_b.back() : ring_b.front();
      stencil = {{a, 9.0 / 16}, {b, 9.0 / 16}, {before_a, -1.0 / 16}, {after_b, -1.0 / 16}};
    } else if (!boundary_a && !boundary_b && regular(a) && regular(b)) {
      // 10-point butterfly: 1/2 (a+b) + 1/8 (c+d) - 1/16 (wings).
      const std::vector<int>& ra = rings.ring[a];
      const std::vector<int>& rb = rings.ring[b];
      auto at = [](const std::vector<int>& r, int i) { return r[static_cast<size_t>((i % 6 + 6) % 6)]; };
      stencil = {{a, 0.5}, {b, 0.5}, {at(ra, in_a + 1), 0.125}, {at(ra, in_a - 1), 0.125},
                 {at(ra, in_a + 2), -0.0625}, {at(ra, in_a - 2), -0.0625}, {at(rb, in_b + 2), -0.0625},
                 {at(rb, in_b - 2), -0.0625}};
    } else if (!boundary_a && !boundary_b) {
      // Irregular ends: Zorin's valence-k stencils, averaged when both are irregular.
      if (regular(a)) {
        stencil.push_back({b, 0.75});
        irregular_stencil(rings.ring[b], in_b, 1.0, valence_weights, stencil);
      } else if (regular(b)) {
        stencil.push_back({a, 0.75});
        irregular_stencil(rings.ring[a], in_a, 1.0, valence_weights, stencil);
      } else {
        stencil.push_back({a, 0.375});
        stencil.push_back({b, 0.375});
        irregular_stencil(rings.ring[a], in_a, 0.5, valence_weights, stencil);
        irregular_stencil(rings.ring[b], in_b, 0.5, valence_weights, stencil);
      }
    } else if (!boundary_a || !boundary_b) {
      // One end on the boundary: the interior end's stencil.
      const int inner = boundary_a ? b : a, outer = boundary_a ? a : b;
      stencil.push_back({inner, 0.75});
      irregular_stencil(rings.ring[inner], position_in(rings.ring[inner], outer), 1.0, valence_weights, stencil);
    } else {
      // Interior edge between two boundary vertices: the 8-point part without wings.
      const std::vector<int>& ra = rings.ring[a];
      if (in_a + 1 < static_cast<int>(ra.size()) && in_a - 1 >= 0)
        stencil = {{a, 0.375}, {b, 0.375}, {ra[in_a + 1], 0.125}, {ra[in_a - 1], 0.125}};
      else
        stencil = {{a, 0.5}, {b, 0.5}};
    }
    // The same stencil moves the plan position (the subdivided potential is the
    // butterfly surface through (x_i, y_i, Phi_i), as in the paper) unless
    // that would fold the plan; then the midpoint is used.
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double value = 0;
    for (const auto& [vertex, weight] : stencil) {
      position += weight * V.row(vertex).transpose();
      value += weight * values(vertex);
    }
    if (!move_positions) position = 0.5 * (V.row(a) + V.row(b)).transpose();
    const int index = n + static_cast<int>(new_positions.size());
    new_positions.push_back(position);
    new_values.push_back(value);
    midpoint[static_cast<size_t>(edge)] = index;
    return index;
  };
  Eigen::MatrixX3i refined(4 * F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    // triangle_edges(f, k) is the edge opposite corner k.
    const int ab = edge_vertex(a, b, topology.triangle_edges(f, 2));
    const int bc = edge_vertex(b, c, topology.triangle_edges(f, 0));
    const int ca = edge_vertex(c, a, topology.triangle_edges(f, 1));
    refined.row(4 * f + 0) << a, ab, ca;
    refined.row(4 * f + 1) << ab, b, bc;
    refined.row(4 * f + 2) << ca, bc, c;
    refined.row(4 * f + 3) << ab, bc, ca;
  }
  const Eigen::Index m = static_cast<Eigen::Index>(new_positions.size());
  V.conservativeResize(n + m, 2);
  values.conservativeResize(n + m);
  for (Eigen::Index i = 0; i < m; ++i) {
    V.row(n + i) = new_positions[static_cast<size_t>(i)].transpose();
    values(n + i) = new_values[static_cast<size_t>(i)];
  }
  F = refined;
}

std::unique_ptr<StressPotentialField> make_subdivided_potential(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                                const Eigen::VectorXd& phi, int levels) {
  Eigen::MatrixX2d subdivided_V = V;
  Eigen::MatrixX3i subdivided_F = F;
  Eigen::VectorXd subdivided_phi = phi;
  for (int level = 0; level < levels; ++level) butterfly_subdivide(subdivided_V, subdivided_F, subdivided_phi, true);
  // Radius: twice the mean input edge length, a few rings of the refined samples.
  double length = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) length += (V.row(F(f, 0)) - V.row(F(f, 1))).norm();
  length /= std::max<Eigen::Index>(1, F.rows());
  const MovingLeastSquares smooth(subdivided_V, subdivided_phi, 2 * length);
  // Sampled once on a grid of half the edge length: cheap, C1 evaluations.
  return std::make_unique<HermiteGrid>([&smooth](const Eigen::Vector2d& p) { return smooth.sample(p); },
                                       V.colwise().minCoeff().transpose(), V.colwise().maxCoeff().transpose(),
                                       length);
}

std::unique_ptr<StressPotentialField> make_piecewise_linear_field(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                                  const Eigen::VectorXd& values) {
  return std::make_unique<PiecewiseLinear>(V, F, values);
}

}  // namespace voussoir
