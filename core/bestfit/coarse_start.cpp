#include "core/bestfit/coarse_start.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "core/bestfit/parallel_projector.h"

namespace voussoir {
namespace {

constexpr double kLeastShare = 0.01;

// The coarse triangles (polygons fanned from their first corner) bucketed on
// a uniform grid of about one cell per triangle, so that a point is located
// by testing the few triangles of its cell.
class TriangleLocator {
 public:
  TriangleLocator(const Eigen::MatrixX2d& plan, const std::vector<std::vector<int>>& faces) : plan_(plan) {
    for (const auto& face : faces)
      for (size_t k = 1; k + 1 < face.size(); ++k) triangles_.push_back({face[0], face[k], face[k + 1]});
    lower_ = plan.colwise().minCoeff().transpose();
    const Eigen::Vector2d extent = plan.colwise().maxCoeff().transpose() - lower_;
    const double area = std::max(extent.x() * extent.y(), 1e-300);
    cell_ = std::max(std::sqrt(area / std::max<size_t>(triangles_.size(), 1)), 1e-300);
    nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_)));
    cells_.resize(static_cast<size_t>(nx_) * ny_);
    for (size_t t = 0; t < triangles_.size(); ++t) {
      Eigen::Vector2d low = plan_.row(triangles_[t][0]).transpose(), high = low;
      for (int c : triangles_[t]) {
        low = low.cwiseMin(plan_.row(c).transpose());
        high = high.cwiseMax(plan_.row(c).transpose());
      }
      for (int i = column(low.x()); i <= column(high.x()); ++i)
        for (int j = row(low.y()); j <= row(high.y()); ++j) cells_[static_cast<size_t>(j) * nx_ + i].push_back(t);
    }
  }

  // Barycentric weights of the triangle holding `point` (false: none does).
  bool locate(const Eigen::Vector2d& point, std::array<int, 3>& corners, Eigen::Vector3d& weights) const {
    if (point.x() < lower_.x() - cell_ || point.y() < lower_.y() - cell_) return false;
    const int i = column(point.x()), j = row(point.y());
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return false;
    for (size_t t : cells_[static_cast<size_t>(j) * nx_ + i]) {
      const Eigen::Vector2d a = plan_.row(triangles_[t][0]), b = plan_.row(triangles_[t][1]),
                            c = plan_.row(triangles_[t][2]);
      const double area = cross(b - a, c - a);
      if (area == 0) continue;
      weights << cross(b - point, c - point) / area, cross(c - point, a - point) / area,
          cross(a - point, b - point) / area;
      if (weights.minCoeff() >= -1e-9) {
        corners = triangles_[t];
        return true;
      }
    }
    return false;
  }

 private:
  static double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - lower_.x()) / cell_)), 0, nx_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - lower_.y()) / cell_)), 0, ny_ - 1); }

  const Eigen::MatrixX2d& plan_;
  std::vector<std::array<int, 3>> triangles_;
  Eigen::Vector2d lower_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<size_t>> cells_;
};

// The coarse Gamma* at each coarse vertex: the affine least-squares fit of
// the dual vertices on the faces within two rings of it (and their chains),
// evaluated at the vertex. At an interior vertex of a regular lattice that is
// close to the faces' mean; at a boundary vertex, whose faces all lie on one
// side, the mean would be the value half a cell inwards (Bumps at spacing
// 0.06 from 0.12: 37 of the 45 fine edges the mean's read left in tension
// were within three spacings of the boundary, down to -0.37 of the largest w).
Eigen::MatrixX2d field_at_vertices(const DiagramOnPlan& coarse, const Eigen::MatrixX2d& dual,
                                   const Eigen::MatrixX2d& sites) {
  const auto num_vertices = coarse.plan.rows();
  std::vector<std::vector<int>> duals_at(static_cast<size_t>(num_vertices));  // dual vertices around each vertex
  for (size_t f = 0; f < coarse.faces.size(); ++f)
    for (int v : coarse.faces[f]) duals_at[static_cast<size_t>(v)].push_back(static_cast<int>(f));
  for (int c = 0; c < coarse.topology.num_chains; ++c)
    for (int e : coarse.topology.chain_edges[static_cast<size_t>(c)])
      for (int end = 0; end < 2; ++end) duals_at[static_cast<size_t>(coarse.edges(e, end))].push_back(coarse.topology.num_faces + c);
  Eigen::MatrixX2d values = Eigen::MatrixX2d::Zero(num_vertices, 2);
  std::vector<int> stamp(static_cast<size_t>(dual.rows()), -1);
  for (Eigen::Index v = 0; v < num_vertices; ++v) {
    std::vector<int> near;  // the dual vertices of the faces touching v's faces
    for (int d : duals_at[static_cast<size_t>(v)]) {
      if (d >= coarse.topology.num_faces) continue;
      for (int u : coarse.faces[static_cast<size_t>(d)])
        for (int n : duals_at[static_cast<size_t>(u)])
          if (stamp[static_cast<size_t>(n)] != v) stamp[static_cast<size_t>(n)] = static_cast<int>(v), near.push_back(n);
    }
    if (near.empty()) continue;
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Matrix<double, 3, 2> right = Eigen::Matrix<double, 3, 2>::Zero();
    Eigen::RowVector2d mean = Eigen::RowVector2d::Zero();
    for (int n : near) {
      const Eigen::Vector3d basis(1, sites(n, 0) - coarse.plan(v, 0), sites(n, 1) - coarse.plan(v, 1));
      normal += basis * basis.transpose();
      right += basis * dual.row(n);
      mean += dual.row(n);
    }
    const Eigen::LDLT<Eigen::Matrix3d> solve(normal);
    const Eigen::Matrix<double, 3, 2> fit = solve.solve(right);
    // Collinear sites (fewer than three around a corner): their mean.
    values.row(v) = solve.info() == Eigen::Success && fit.allFinite() && std::abs(normal.determinant()) > 1e-12 * std::pow(normal.trace(), 3)
                        ? Eigen::RowVector2d(fit.row(0))
                        : Eigen::RowVector2d(mean / static_cast<double>(near.size()));
  }
  return values;
}

}  // namespace

Eigen::MatrixX2d dual_vertex_sites(const DiagramOnPlan& diagram) {
  const ForceDiagramTopology& topology = diagram.topology;
  Eigen::MatrixX2d sites = Eigen::MatrixX2d::Zero(topology.num_dual_vertices(), 2);
  for (int f = 0; f < topology.num_faces; ++f) {
    for (int v : diagram.faces[static_cast<size_t>(f)]) sites.row(f) += diagram.plan.row(v);
    sites.row(f) /= static_cast<double>(diagram.faces[static_cast<size_t>(f)].size());
  }
  for (int c = 0; c < topology.num_chains; ++c) {
    const auto& chain = topology.chain_edges[static_cast<size_t>(c)];
    for (int e : chain)
      sites.row(topology.num_faces + c) += 0.5 * (diagram.plan.row(diagram.edges(e, 0)) + diagram.plan.row(diagram.edges(e, 1)));
    if (!chain.empty()) sites.row(topology.num_faces + c) /= static_cast<double>(chain.size());
  }
  return sites;
}

Eigen::MatrixX2d interpolate_coarse_force_diagram(const DiagramOnPlan& coarse, const Eigen::MatrixX2d& coarse_dual,
                                                  const DiagramOnPlan& fine) {
  const Eigen::MatrixX2d at_vertices = field_at_vertices(coarse, coarse_dual, dual_vertex_sites(coarse));
  const TriangleLocator locator(coarse.plan, coarse.faces);
  const Eigen::MatrixX2d sites = dual_vertex_sites(fine);
  Eigen::MatrixX2d field(sites.rows(), 2);
  std::array<int, 3> corners{};
  Eigen::Vector3d weights;
  for (Eigen::Index d = 0; d < sites.rows(); ++d) {
    const Eigen::Vector2d site = sites.row(d).transpose();
    if (locator.locate(site, corners, weights)) {
      field.row(d) = weights(0) * at_vertices.row(corners[0]) + weights(1) * at_vertices.row(corners[1]) +
                     weights(2) * at_vertices.row(corners[2]);
      continue;
    }
    Eigen::Index nearest = 0;
    (coarse.plan.rowwise() - site.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
    field.row(d) = at_vertices.row(nearest);
  }
  return field;
}

Eigen::MatrixX2d force_diagram_from_coarse(const DiagramOnPlan& coarse, const Eigen::MatrixX2d& coarse_dual,
                                           const DiagramOnPlan& fine, int zero_force_rounds, int* held_edges) {
  const Eigen::MatrixX2d read = interpolate_coarse_force_diagram(coarse, coarse_dual, fine);
  std::vector<bool> held(static_cast<size_t>(fine.edges.rows()), false);
  Eigen::MatrixX2d dual = ParallelProjector(fine.topology, fine.plan, fine.edges).project(read);
  int count = 0;
  for (int round = 0; round < zero_force_rounds; ++round) {
    const Eigen::VectorXd w = reciprocal_force_densities(fine.topology, fine.plan, dual, fine.edges);
    int added = 0;
    for (Eigen::Index e = 0; e < w.size(); ++e)
      if (fine.topology.in_form[e] && !held[e] && w(e) < 0) held[e] = true, ++added;
    if (added == 0) break;
    count += added;
    // A held row of the full field is w_e = 0 itself (w = B V* has no offset).
    dual = ParallelProjector(fine.topology, fine.plan, fine.edges, held).project(read);
  }
  if (held_edges) *held_edges = count;
  return dual;
}

CoarseBlend compressive_blend(const DiagramOnPlan& fine, const Eigen::MatrixX2d& read,
                              const Eigen::MatrixX2d& compressive) {
  CoarseBlend blend;
  const Eigen::VectorXd w = reciprocal_force_densities(fine.topology, fine.plan, read, fine.edges);
  const Eigen::VectorXd w0 = reciprocal_force_densities(fine.topology, fine.plan, compressive, fine.edges);
  for (Eigen::Index e = 0; e < w.size(); ++e) {
    if (!fine.topology.in_form[e] || w(e) >= 0) continue;
    ++blend.tension_edges;
    if (!(w0(e) > 0)) {
      blend.message = "edge " + std::to_string(e) + " is in tension in the coarse read and in the least-squares diagram";
      return blend;
    }
    blend.share = std::max(blend.share, -w(e) / w0(e));
  }
  // At least kLeastShare of the compressive diagram's size: edges the read
  // left at zero force do not start there (a vertex whose edges all carry
  // nothing has no stiffness).
  blend.share = std::max(1.01 * blend.share, kLeastShare * w.cwiseAbs().maxCoeff() / w0.cwiseAbs().maxCoeff());
  blend.dual = read + blend.share * compressive;
  const Eigen::VectorXd sum = w + blend.share * w0;
  for (Eigen::Index e = 0; e < sum.size(); ++e)
    if (fine.topology.in_form[e] && sum(e) < 0) {
      blend.message = "edge " + std::to_string(e) + " is in tension in the least-squares diagram";
      return blend;
    }
  blend.success = blend.dual.allFinite() && sum.maxCoeff() > 0;
  if (!blend.success) blend.message = "the coarse read carries no force";
  return blend;
}

}  // namespace voussoir
