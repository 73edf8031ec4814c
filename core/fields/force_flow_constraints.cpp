#include "core/fields/force_flow_constraints.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/fields/anticlastic_parts.h"
#include "core/input_error.h"
#include "core/parallel_jobs.h"

namespace voussoir {
namespace {

// One hard direction asked of a triangle.
struct HardRequest {
  int triangle;
  double angle;
  bool open_edge;  // from an open edge (else a feature)
  bool operator<(const HardRequest& other) const { return triangle < other.triangle; }
};

// Signed distance from a to b modulo `period`, in [-period/2, period/2).
double symmetric_difference(double a, double b, double period) {
  double d = std::fmod(b - a, period);
  if (d < -period / 2) d += period;
  if (d >= period / 2) d -= period;
  return d;
}

double edge_angle(const PlanTriangleMesh& mesh, int a, int b) {
  const Eigen::Vector2d d = mesh.vertices.row(b) - mesh.vertices.row(a);
  return std::atan2(d.y(), d.x());
}

std::string position_of(const PlanTriangleMesh& mesh, int t) {
  const Eigen::Vector2d c = (mesh.vertices.row(mesh.triangles(t, 0)) + mesh.vertices.row(mesh.triangles(t, 1)) +
                             mesh.vertices.row(mesh.triangles(t, 2))) / 3;
  char text[96];
  std::snprintf(text, sizeof text, "triangle %d at (%.6g, %.6g)", t, c.x(), c.y());
  return text;
}

// Heuristics 1 and 4: the triangle beside each boundary edge of `kind`
// (open or supported), along the edge.
void boundary_edge_requests(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                            const std::vector<ConstraintChain>& chains, ConstraintKind kind,
                            std::vector<HardRequest>& requests) {
  for (const ConstraintChain& chain : chains) {
    if (chain.kind != kind || !chain.boundary) continue;
    const size_t n = chain.vertices.size();
    for (size_t k = 0; k + 1 < n + (chain.closed ? 1 : 0); ++k) {
      const int a = chain.vertices[k], b = chain.vertices[(k + 1) % n];
      const int e = find_edge(edges, a, b);
      if (e < 0) continue;
      const int t = edges.faces(e, 0) >= 0 ? edges.faces(e, 0) : edges.faces(e, 1);
      if (t >= 0 && (edges.faces(e, 0) < 0 || edges.faces(e, 1) < 0)) requests.push_back({t, edge_angle(mesh, a, b), true});
    }
  }
}

// Heuristic 3: both triangles beside each feature edge, along the chain's
// tangent (over `reach` edges either side, which smooths the zig-zag of a
// detected feature that M's edges only approximate).
void feature_requests(const PlanTriangleMesh& mesh, const MeshEdges& edges, const ConstraintChain& chain, int reach,
                      std::vector<HardRequest>& requests) {
  const int n = static_cast<int>(chain.vertices.size());
  const int segments = chain.closed ? n : n - 1;
  for (int k = 0; k < segments; ++k) {
    const int e = find_edge(edges, chain.vertices[k], chain.vertices[(k + 1) % n]);
    if (e < 0) continue;
    int from = k - reach, to = k + 1 + reach;
    if (chain.closed) from = ((from % n) + n) % n, to %= n;
    else from = std::max(from, 0), to = std::min(to, n - 1);
    if (from == to) from = k, to = (k + 1) % n;
    const double angle = edge_angle(mesh, chain.vertices[from], chain.vertices[to]);
    for (int side = 0; side < 2; ++side)
      if (edges.faces(e, side) >= 0) requests.push_back({edges.faces(e, side), angle, false});
  }
}

// The corner of triangle t that is neither a nor b.
int opposite_corner(const PlanTriangleMesh& mesh, int t, int a, int b) {
  for (int k = 0; k < 3; ++k) {
    const int v = mesh.triangles(t, k);
    if (v != a && v != b) return v;
  }
  return a;
}

// One hard angle per triangle from its requests (see the header).
void resolve_requests(const PlanTriangleMesh& mesh, std::vector<HardRequest>& requests, const ForceFlowOptions& options,
                      ForceFlowConstraints& result) {
  std::stable_sort(requests.begin(), requests.end());
  const int N = options.symmetry;
  const double period = 2 * M_PI / N, tolerance = options.agreement_degrees * M_PI / 180;
  for (size_t i = 0; i < requests.size();) {
    size_t j = i;
    while (j < requests.size() && requests[j].triangle == requests[i].triangle) ++j;
    double x = 0, y = 0;
    bool any_open = false, any_feature = false;
    for (size_t k = i; k < j; ++k) {
      x += std::cos(N * requests[k].angle), y += std::sin(N * requests[k].angle);
      (requests[k].open_edge ? any_open : any_feature) = true;
    }
    const double mean = std::atan2(y, x) / N;
    double worst = 0;
    size_t worst_k = i;
    for (size_t k = i; k < j; ++k) {
      const double off = std::abs(symmetric_difference(mean, requests[k].angle, period));
      if (off > worst) worst = off, worst_k = k;
    }
    const int t = requests[i].triangle;
    if (worst > tolerance) {
      if (!any_feature) {
        ++result.corners_left_free;
        i = j;
        continue;
      }
      const double between = std::abs(symmetric_difference(requests[i].angle, requests[worst_k].angle, M_PI)) * 180 / M_PI;
      char angle[32];
      std::snprintf(angle, sizeof angle, "%.1f", between);
      throw InputError(options.source, position_of(mesh, t),
                       std::string(any_open ? "a sharp feature meets an open edge" : "two sharp features cross") +
                           " at " + angle + " degrees, and a " + std::to_string(N) +
                           "-RoSy field cannot follow both",
                       "make them meet at a multiple of " + std::to_string(360 / N) +
                           " degrees, or drop one of them (features, supports)");
    }
    result.constraints.hard_triangles.push_back(t);
    result.constraints.hard_angles.push_back(mean);
    if (any_open) ++result.open_edge_triangles;
    if (any_feature) ++result.feature_triangles;
    i = j;
  }
}

// The dihedral angles (radians) of the lifted triangle pairs of `edge_list`,
// with both triangles scaled by `scale` about the edge's midpoint.
std::vector<double> dihedral_angles(const PlanTriangleMesh& mesh, const MeshEdges& edges, const HeightTarget& target,
                                    const std::vector<int>& edge_list, double scale) {
  const Eigen::Index n = static_cast<Eigen::Index>(edge_list.size());
  Eigen::MatrixXd points(4 * n, 2);  // per edge: its two ends, then the far corners of its two triangles
  for (Eigen::Index k = 0; k < n; ++k) {
    const int e = edge_list[k], a = edges.vertices(e, 0), b = edges.vertices(e, 1);
    const Eigen::RowVector2d mid = 0.5 * (mesh.vertices.row(a) + mesh.vertices.row(b));
    const int corners[4] = {a, b, opposite_corner(mesh, edges.faces(e, 0), a, b),
                            opposite_corner(mesh, edges.faces(e, 1), a, b)};
    for (int c = 0; c < 4; ++c) points.row(4 * k + c) = mid + scale * (mesh.vertices.row(corners[c]) - mid);
  }
  const Eigen::VectorXd z = target.heights(points);
  std::vector<double> angles(edge_list.size());
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Vector3d p[4];
    for (int c = 0; c < 4; ++c) p[c] << points.row(4 * k + c).transpose(), z[4 * k + c];
    Eigen::Vector3d nf = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    Eigen::Vector3d ng = (p[3] - p[0]).cross(p[1] - p[0]).normalized();
    if (nf.z() < 0) nf = -nf;  // upward, whichever way round the edge runs in each triangle
    if (ng.z() < 0) ng = -ng;
    angles[k] = std::acos(std::clamp(nf.dot(ng), -1.0, 1.0));
  }
  return angles;
}

// Interior edges of M whose lifted triangles meet at more than
// angle_degrees, with their angles (radians).
void edges_above_dihedral(const PlanTriangleMesh& mesh, const MeshEdges& edges, const HeightTarget& target,
                          double angle_degrees, std::vector<int>& above, std::vector<double>& angles) {
  const Eigen::Index T = mesh.triangles.rows();
  const Eigen::VectorXd z = target.heights(Eigen::MatrixXd(mesh.vertices));
  Eigen::MatrixX3d normals(T, 3);
  for (Eigen::Index t = 0; t < T; ++t) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] << mesh.vertices.row(mesh.triangles(t, k)).transpose(), z[mesh.triangles(t, k)];
    normals.row(t) = (p[1] - p[0]).cross(p[2] - p[0]).normalized().transpose();
  }
  const double threshold = std::cos(angle_degrees * M_PI / 180);
  for (Eigen::Index e = 0; e < edges.faces.rows(); ++e) {
    const int f = edges.faces(e, 0), g = edges.faces(e, 1);
    if (f < 0 || g < 0) continue;
    const double cosine = normals.row(f).dot(normals.row(g));
    if (cosine >= threshold) continue;
    above.push_back(static_cast<int>(e));
    angles.push_back(std::acos(std::clamp(cosine, -1.0, 1.0)));
  }
}

}  // namespace

FieldHeuristics parse_field_heuristics(const std::string& text, const std::string& source, const std::string& element) {
  if (text == "none") return FieldHeuristics::None;
  if (text == "open-edges") return FieldHeuristics::OpenEdges;
  if (text == "all") return FieldHeuristics::All;
  throw InputError(source, element, "is \"" + text + "\"", "use \"none\", \"open-edges\" or \"all\"");
}

const char* to_string(FieldHeuristics heuristics) {
  switch (heuristics) {
    case FieldHeuristics::None: return "none";
    case FieldHeuristics::OpenEdges: return "open-edges";
    case FieldHeuristics::All: return "all";
  }
  return "all";
}

std::vector<ConstraintChain> sharp_feature_chains(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                                                  const HeightTarget& target, double angle_degrees,
                                                  double scale_growth) {
  const Eigen::Index V = mesh.vertices.rows();
  std::vector<int> candidates, sharp;
  std::vector<double> near;
  edges_above_dihedral(mesh, edges, target, angle_degrees, candidates, near);
  if (scale_growth > 0) {
    // A crease keeps its angle when the two triangles are scaled about the
    // edge; a smooth bend's angle grows with them (about curvature x span).
    const std::vector<double> far = dihedral_angles(mesh, edges, target, candidates, 2);
    for (size_t k = 0; k < candidates.size(); ++k)
      if (far[k] < scale_growth * near[k]) sharp.push_back(candidates[k]);
  } else {
    sharp = candidates;
  }
  std::vector<std::vector<int>> incident(V);  // feature edges at each vertex
  for (int e : sharp) {
    incident[edges.vertices(e, 0)].push_back(e);
    incident[edges.vertices(e, 1)].push_back(e);
  }
  std::vector<char> used(edges.faces.rows(), 0);
  std::vector<ConstraintChain> chains;
  auto walk = [&](int start, int first_edge) {
    ConstraintChain chain;
    chain.kind = ConstraintKind::Feature;
    chain.boundary = false;
    chain.vertices.push_back(start);
    int v = start, e = first_edge;
    while (e >= 0 && !used[e]) {
      used[e] = 1;
      v = edges.vertices(e, 0) == v ? edges.vertices(e, 1) : edges.vertices(e, 0);
      if (v == start) {
        chain.closed = true;
        break;
      }
      chain.vertices.push_back(v);
      e = -1;
      if (incident[v].size() == 2)
        for (int next : incident[v])
          if (!used[next]) e = next;
    }
    chains.push_back(std::move(chain));
  };
  for (Eigen::Index v = 0; v < V; ++v)
    if (incident[v].size() != 2)
      for (int e : incident[v])
        if (!used[e]) walk(static_cast<int>(v), e);
  for (Eigen::Index v = 0; v < V; ++v)  // what is left are closed loops
    for (int e : incident[v])
      if (!used[e]) walk(static_cast<int>(v), e);
  return chains;
}

ForceFlowConstraints force_flow_constraints(const PlanTriangleMesh& mesh, const MeshEdges& edges,
                                            const std::vector<ConstraintChain>& chains, const HeightTarget& target,
                                            const ForceFlowOptions& options,
                                            const std::function<void(const FieldConstraints&)>& beside_curvature) {
  const auto start = std::chrono::steady_clock::now();
  if (options.symmetry < 1)
    throw InputError(options.source, "symmetry", "is " + std::to_string(options.symmetry), "use N = 4 or 2");
  if (!(options.omega >= 0))
    throw InputError(options.source, "omega", "is " + std::to_string(options.omega), "use a weight >= 0 (Panozzo: 0.05)");
  if (!(options.supported_edge_weight >= 0) || !std::isfinite(options.supported_edge_weight))
    throw InputError(options.source, "supported_edge_weight", "is " + std::to_string(options.supported_edge_weight),
                     "use a finite weight >= 0 (0: supports do not constrain the field)");
  if (!(options.anticlastic_ratio >= 0 && options.anticlastic_ratio <= 1))
    throw InputError(options.source, "anticlastic_ratio", "is " + std::to_string(options.anticlastic_ratio),
                     "use a ratio from 0 to 1 (0: every anticlastic triangle is constrained)");
  if (!(options.anticlastic_part_ratio >= 0 && options.anticlastic_part_ratio <= 1))
    throw InputError(options.source, "anticlastic_part_ratio", "is " + std::to_string(options.anticlastic_part_ratio),
                     "use a ratio from 0 to 1 (0: every anticlastic part is constrained)");
  if (!(options.anticlastic_part_min_share >= 0 && options.anticlastic_part_min_share <= 1))
    throw InputError(options.source, "anticlastic_part_min_share", "is " + std::to_string(options.anticlastic_part_min_share),
                     "use a share of M's triangles from 0 to 1 (0.001: parts under 0.1 % are not judged; 1: none is)");
  ForceFlowConstraints result;
  if (options.heuristics == FieldHeuristics::None) return result;

  std::vector<HardRequest> requests;
  boundary_edge_requests(mesh, edges, chains, ConstraintKind::OpenEdge, requests);
  if (options.heuristics == FieldHeuristics::All) {
    for (const ConstraintChain& chain : chains)
      if (chain.kind == ConstraintKind::Feature) feature_requests(mesh, edges, chain, 0, requests);
    if (options.detect_features) {
      result.detected_features = sharp_feature_chains(mesh, edges, target, options.feature_angle_degrees,
                                                      options.feature_scale_growth);
      for (const ConstraintChain& chain : result.detected_features) feature_requests(mesh, edges, chain, 2, requests);
    }
  }
  resolve_requests(mesh, requests, options, result);
  if (options.heuristics != FieldHeuristics::All) {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  std::vector<char> hard(mesh.triangles.rows(), 0);
  for (int t : result.constraints.hard_triangles) hard[t] = 1;
  if (options.supported_edge_weight > 0) {
    std::vector<HardRequest> supported;
    boundary_edge_requests(mesh, edges, chains, ConstraintKind::SupportedEdge, supported);
    for (const HardRequest& request : supported)
      if (!hard[request.triangle]) {
        result.constraints.soft_triangles.push_back(request.triangle);
        result.constraints.soft_angles.push_back(request.angle);
        result.constraints.soft_weights.push_back(options.supported_edge_weight);
        ++result.supported_edge_triangles;
      }
  }
  if (beside_curvature) {
    // The curvature first, so that its error is the one thrown; the job
    // beside it reads the hard constraints, which stay as they are.
    const double cost = static_cast<double>(mesh.triangles.rows());
    run_parallel_jobs({[&] { result.curvature = curvature_directions(mesh, target, options.curvature); },
                       [&] { beside_curvature(result.constraints); }},
                      {2 * cost, cost});
  } else {
    result.curvature = curvature_directions(mesh, target, options.curvature);
  }
  const CurvatureDirections& c = result.curvature;
  const double largest = c.k_max.size() ? std::max(c.k_max.cwiseAbs().maxCoeff(), c.k_min.cwiseAbs().maxCoeff()) : 0;
  const AnticlasticParts parts = anticlastic_parts(edges, c, options.anticlastic_threshold * largest * largest);
  // Specks of a triangle or two where K is round-off about the threshold are
  // too small to judge: they stay constrained, as every part is at P = 0.
  const double smallest_judged = options.anticlastic_part_min_share * static_cast<double>(mesh.triangles.rows());
  std::vector<char> part_kept(parts.parts.size());
  for (size_t p = 0; p < parts.parts.size(); ++p) {
    part_kept[p] = parts.parts[p].largest_ratio > options.anticlastic_part_ratio ||
                   parts.parts[p].triangles < smallest_judged;
    if (!part_kept[p]) ++result.anticlastic_parts_left_free;
  }
  result.anticlastic_parts = static_cast<int>(parts.parts.size());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    if (!hard[t] && parts.part_of_triangle[t] >= 0 && part_kept[parts.part_of_triangle[t]] &&
        c.k_max[t] > options.anticlastic_ratio * -c.k_min[t]) {
      result.constraints.soft_triangles.push_back(static_cast<int>(t));
      result.constraints.soft_angles.push_back(c.min_direction[t]);
      result.constraints.soft_weights.push_back(options.omega);
      ++result.anticlastic_triangles;
    }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
