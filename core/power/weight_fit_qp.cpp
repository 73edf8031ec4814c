#include "core/power/weight_fit_qp.h"

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <map>

#include "core/input_error.h"

namespace voussoir {
namespace {

const char* kSource = "weights_from_mesh";

AffineRow to_row(double constant, const std::map<int, double>& terms) {
  AffineRow row;
  row.constant = constant;
  for (const auto& [v, c] : terms) {
    row.vertices.push_back(v);
    row.coefficients.push_back(c);
  }
  return row;
}

// star_e as an affine function of the parameters (weights, then (a_k, b_k,
// h_k) offsets of every segment k at num_vertices + 3k + {0,1,2}): star =
// star0 + J w (Liu Eq. 5) on interior edges; on an open segment edge the Eq. 5
// boundary term (weighted circumcentre to the bisector's foot) plus the foot
// to (a_k, b_k) along e_perp: star = (c_left - c_right).e_perp / |e|^2.
class EdgeStarRows {
 public:
  EdgeStarRows(const Eigen::MatrixX2d& plan, const Eigen::MatrixX3i& F, const TriangleEdgeTopology& topology,
               const BoundaryConditions& conditions)
      : plan_(plan),
        topology_(topology),
        conditions_(conditions),
        star0_(hodge_star_cotan(plan, F, Eigen::VectorXd::Zero(plan.rows()), topology)),
        jacobian_(hodge_star_weight_jacobian(plan, F, topology)) {}

  // Adds factor x star_e to (constant, terms).
  void add(int e, double factor, double& constant, std::map<int, double>& terms) const {
    const int num_vertices = static_cast<int>(plan_.rows());
    constant += factor * star0_(e);
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(jacobian_, e); it; ++it)
      terms[static_cast<int>(it.col())] += factor * it.value();
    const int segment = conditions_.edge_segment[e];
    if (segment < 0) return;
    const Eigen::Vector2d p_i = plan_.row(topology_.edges(e, 0)).transpose(),
                          p_j = plan_.row(topology_.edges(e, 1)).transpose();
    const Eigen::Vector2d edge = p_j - p_i, perpendicular(-edge.y(), edge.x());
    const double sign = topology_.edge_triangles(e, 0) >= 0 ? 1.0 : -1.0;  // triangle on the left: (a, b) is c_right
    const double scale = factor * sign / edge.squaredNorm();
    const Eigen::Vector2d start_point(conditions_.segments[segment].a, conditions_.segments[segment].b);
    constant += scale * (p_i - start_point).dot(perpendicular);  // the variables are offsets from (a0, b0)
    terms[num_vertices + 3 * segment] -= scale * perpendicular.x();
    terms[num_vertices + 3 * segment + 1] -= scale * perpendicular.y();
  }

 private:
  const Eigen::MatrixX2d& plan_;
  const TriangleEdgeTopology& topology_;
  const BoundaryConditions& conditions_;
  Eigen::VectorXd star0_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> jacobian_;
};

// The equilibrium rows, and the load and star scales they set.
void add_equilibrium_rows(const EdgeStarRows& stars, const TriangleEdgeTopology& topology,
                          const std::vector<int>& unsupported, const Eigen::VectorXd& z, const Eigen::VectorXd& loads,
                          ScaledFit& fit) {
  const int num_vertices = static_cast<int>(z.size());
  std::vector<std::vector<int>> incident(num_vertices);
  for (int e = 0; e < topology.edges.rows(); ++e) {
    incident[topology.edges(e, 0)].push_back(e);
    incident[topology.edges(e, 1)].push_back(e);
  }
  double load_scale = 0;
  std::vector<double> balancing_densities;
  for (int i : unsupported) {
    std::map<int, double> terms;
    double constant = -loads(i), height_differences = 0;
    for (int e : incident[i]) {
      const int j = topology.edges(e, 0) == i ? topology.edges(e, 1) : topology.edges(e, 0);
      const double dz = z(i) - z(j);
      height_differences += std::abs(dz);
      stars.add(e, dz, constant, terms);
    }
    fit.equilibrium_rows.push_back(to_row(constant, terms));
    load_scale = std::max(load_scale, std::abs(loads(i)));
    if (height_differences > 0) balancing_densities.push_back(std::abs(loads(i)) / height_differences);
  }
  // Units: residuals over the largest load; stars over a typical force
  // density (a uniform one that would balance a typical vertex).
  if (!(load_scale > 0)) load_scale = 1;
  double star_scale = 0;
  if (!balancing_densities.empty()) {
    std::nth_element(balancing_densities.begin(), balancing_densities.begin() + balancing_densities.size() / 2,
                     balancing_densities.end());
    star_scale = balancing_densities[balancing_densities.size() / 2];
  }
  if (!(star_scale > 0) || !std::isfinite(star_scale)) star_scale = 1;
  fit.load_scale = load_scale;
  fit.star_scale = star_scale;
}

// star_e >= margin on the constrained edges, in star-scale units.
void add_star_constraint_rows(const EdgeStarRows& stars, const std::vector<bool>& constrained, double margin,
                              ScaledFit& fit) {
  const int num_edges = static_cast<int>(constrained.size());
  fit.constraint_rows.assign(num_edges, AffineRow());
  fit.is_constraint.assign(num_edges, 0);
  fit.is_equality.assign(num_edges, 0);
  for (int e = 0; e < num_edges; ++e) {
    if (!constrained[e]) continue;
    std::map<int, double> terms;
    double constant = -margin;
    stars.add(e, 1.0, constant, terms);
    for (auto& term : terms) term.second /= fit.star_scale;
    fit.constraint_rows[e] = to_row(constant / fit.star_scale, terms);
    fit.is_constraint[e] = 1;
  }
}

// Ceres optimises scaled weights u = w / weight_unit, weight_unit = mean
// squared edge length x star scale, so that a unit change of u changes a
// star by about one star scale: Ceres' absolute tolerances then mean the
// same at every plan size and load level.
void set_units(const Eigen::MatrixX2d& plan, const TriangleEdgeTopology& topology, ScaledFit& fit) {
  const int num_edges = static_cast<int>(topology.edges.rows());
  double mean_squared_length = 0;
  for (int e = 0; e < num_edges; ++e)
    mean_squared_length += (plan.row(topology.edges(e, 1)) - plan.row(topology.edges(e, 0))).squaredNorm();
  mean_squared_length /= num_edges;
  fit.mean_squared_length = mean_squared_length;
  fit.weight_unit = mean_squared_length * fit.star_scale;
  // (a_k, b_k) is a power-diagram point: in units of mean edge length x star scale; h_k like a weight.
  fit.point_unit = std::sqrt(mean_squared_length) * fit.star_scale;
}

// The segment plane rows (equalities). The segment variables are offsets
// from the initial tuples (a0, b0, h0), and each row's value at the start is
// summed in long double: the lifted points are O(|p|^2) while weights are
// often far smaller, and a plain double sum would leave a round-off floor of
// eps |p|^2 / weight_unit.
void add_segment_plane_rows(const Eigen::MatrixX2d& plan, const Eigen::VectorXd& initial,
                            const BoundaryConditions& conditions, ScaledFit& fit) {
  const int num_vertices = static_cast<int>(plan.rows());
  const double weight_unit = fit.weight_unit;
  for (int k = 0; k < static_cast<int>(conditions.segments.size()); ++k)
    for (int v : conditions.segments[k].vertices) {
      const Eigen::Vector2d p = plan.row(v).transpose();
      const BoundarySegment& segment = conditions.segments[k];
      const long double start_value =
          0.5L * ((long double)p.x() * p.x() + (long double)p.y() * p.y() - (long double)initial(v)) -
          (long double)segment.a * p.x() - (long double)segment.b * p.y() - (long double)segment.h;
      AffineRow row;
      // g = start_value / weight_unit - (w - w0) / (2 weight_unit) - (x da + y db + dh) / weight_unit
      row.constant = static_cast<double>(start_value / weight_unit + 0.5L * (long double)initial(v) / weight_unit);
      row.vertices = {v, num_vertices + 3 * k, num_vertices + 3 * k + 1, num_vertices + 3 * k + 2};
      row.coefficients = {-0.5 / weight_unit, -p.x() / weight_unit, -p.y() / weight_unit, -1.0 / weight_unit};
      fit.constraint_rows.push_back(row);
      fit.is_constraint.push_back(1);
      fit.is_equality.push_back(1);
    }
}

}  // namespace

FitVertices classify_fit_vertices(const Eigen::MatrixX3i& F, const std::vector<bool>& supported, int fixed_vertex) {
  const int num_vertices = static_cast<int>(supported.size());
  FitVertices fit;
  fit.in_triangle.assign(num_vertices, false);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) fit.in_triangle[F(f, c)] = true;
  for (int v = 0; v < num_vertices; ++v) {
    if (!fit.in_triangle[v]) {
      fit.excluded.push_back(v);
      continue;
    }
    if (!supported[v]) fit.unsupported.push_back(v);
  }
  if (!fit.in_triangle[fixed_vertex])
    throw InputError(kSource, "fixed_vertex", "the fixed vertex is in no triangle", "fix a vertex of the mesh");
  if (fit.unsupported.empty())
    throw InputError(kSource, "supports", "every vertex is supported: there is nothing to fit",
                     "leave the interior vertices unsupported");
  return fit;
}

// Gauge: the fixed vertex, the vertex farthest from it and the one farthest
// from the line through both (so the three are not collinear).
std::vector<int> gauge_vertices(const Eigen::MatrixX2d& plan, const std::vector<bool>& in_triangle, int v0) {
  const int num_vertices = static_cast<int>(plan.rows());
  int v1 = -1, v2 = -1;
  double best = -1;
  for (int v = 0; v < num_vertices; ++v)
    if (in_triangle[v] && (plan.row(v) - plan.row(v0)).squaredNorm() > best)
      best = (plan.row(v) - plan.row(v0)).squaredNorm(), v1 = v;
  best = -1;
  const Eigen::RowVector2d axis = plan.row(v1) - plan.row(v0);
  for (int v = 0; v < num_vertices; ++v) {
    if (!in_triangle[v]) continue;
    const Eigen::RowVector2d d = plan.row(v) - plan.row(v0);
    const double area = std::abs(axis.x() * d.y() - axis.y() * d.x());
    if (area > best) best = area, v2 = v;
  }
  if (!(best > 1e-12 * axis.squaredNorm()))
    throw InputError(kSource, "vertices", "the plan positions are collinear", "give a 2D mesh");
  return {v0, v1, v2};
}

ScaledFit scaled_fit(const Eigen::MatrixX2d& plan, const Eigen::VectorXd& z, const Eigen::MatrixX3i& F,
                     const TriangleEdgeTopology& topology, const BoundaryConditions& conditions,
                     const std::vector<int>& unsupported, const std::vector<bool>& constrained,
                     const Eigen::VectorXd& loads, const Eigen::VectorXd& initial, double star_margin) {
  const int num_vertices = static_cast<int>(plan.rows());
  ScaledFit fit;
  fit.num_parameters = num_vertices + 3 * static_cast<int>(conditions.segments.size());
  const EdgeStarRows stars(plan, F, topology, conditions);
  add_equilibrium_rows(stars, topology, unsupported, z, loads, fit);
  add_star_constraint_rows(stars, constrained, star_margin * fit.star_scale, fit);
  set_units(plan, topology, fit);
  add_segment_plane_rows(plan, initial, conditions, fit);
  for (std::vector<AffineRow>* rows : {&fit.equilibrium_rows, &fit.constraint_rows})
    for (AffineRow& row : *rows)
      for (size_t k = 0; k < row.coefficients.size(); ++k)
        row.coefficients[k] *= fit.unit_of(row.vertices[k], num_vertices);
  return fit;
}

}  // namespace voussoir
