#include "core/remeshing/quad_mesh_quality.h"

#include "core/remeshing/cross_field_sampler.h"
#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voussoir {

namespace {

double degrees(double radians) { return radians * 180 / M_PI; }

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

void measure_angles(const FieldAlignedQuads& q, const CrossFieldSampler& field,
                    const std::vector<Eigen::Vector2d>& singularities, double exclusion, QuadMeshQuality& out) {
  std::vector<double> deviations;
  for (Eigen::Index e = 0; e < q.edges.rows(); ++e) {
    if (q.edge_kinds[e] == EdgeKind::SupportedEdge) continue;  // need not follow the field
    const Eigen::Vector2d a = q.vertices.row(q.edges(e, 0)), b = q.vertices.row(q.edges(e, 1));
    const Eigen::Vector2d mid = 0.5 * (a + b);
    bool near = false;
    for (const auto& s : singularities) near = near || (mid - s).norm() < exclusion;
    const int t = field.locate(mid);
    if (near || t < 0) continue;
    const double phi = std::atan2(b.y() - a.y(), b.x() - a.x());
    deviations.push_back(std::abs(std::remainder(phi - field.angle(mid, t), M_PI / 2)));
  }
  out.measured_edges = static_cast<int>(deviations.size());
  if (deviations.empty()) return;
  double sum = 0;
  for (double d : deviations) sum += d;
  std::sort(deviations.begin(), deviations.end());
  out.angle_mean_degrees = degrees(sum / deviations.size());
  out.angle_p95_degrees = degrees(deviations[std::min(deviations.size() - 1, size_t(0.95 * deviations.size()))]);
  out.angle_max_degrees = degrees(deviations.back());
}

double chain_distance(const FieldAlignedQuads& q, const PlanTriangleMesh& mesh,
                      const std::vector<ConstraintChain>& chains, double diagonal) {
  double worst = 0;
  for (Eigen::Index v = 0; v < q.vertices.rows(); ++v) {
    const VertexFlags& f = q.vertex_flags[v];
    if (!f.open_edge && !f.feature) continue;
    const Eigen::Vector2d p = q.vertices.row(v);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& chain : chains) {
      const bool relevant = (chain.kind == ConstraintKind::OpenEdge && f.open_edge) ||
                            (chain.kind == ConstraintKind::Feature && f.feature);
      if (!relevant) continue;
      const size_t n = chain.vertices.size();
      for (size_t k = 0; k + 1 < n + (chain.closed ? 1 : 0); ++k)
        best = std::min(best, segment_distance(p, mesh.vertices.row(chain.vertices[k]),
                                               mesh.vertices.row(chain.vertices[(k + 1) % n])));
    }
    worst = std::max(worst, best / diagonal);
  }
  return worst;
}

}  // namespace

QuadMeshQuality quad_mesh_quality(const FieldAlignedQuads& q, const PlanTriangleMesh& mesh,
                                  const std::vector<ConstraintChain>& chains, const Eigen::VectorXd& angles,
                                  const std::vector<Eigen::Vector2d>& singularities,
                                  const QuadMeshQualityOptions& options, std::optional<CrossFieldSamplerMesh> made) {
  const CrossFieldSampler field(mesh, angles, std::move(made));
  const double h = q.edge_length;
  QuadMeshQuality out;
  measure_angles(q, field, singularities, options.singularity_exclusion * h, out);

  std::vector<Eigen::Vector2d> points(static_cast<size_t>(q.vertices.rows()));
  for (Eigen::Index v = 0; v < q.vertices.rows(); ++v) points[v] = q.vertices.row(v).transpose();
  out.faces = static_cast<int>(q.faces.size());
  out.smallest_face_area = std::numeric_limits<double>::infinity();
  for (const auto& face : q.faces) {
    out.quads += face.size() == 4;
    out.smallest_face_area = std::min(out.smallest_face_area, polygon_area(points, face));
  }
  if (q.faces.empty()) out.smallest_face_area = 0;
  out.quad_share = out.faces ? double(out.quads) / out.faces : 0;

  std::vector<int> degree(points.size(), 0);
  std::vector<std::array<int, 2>> edges;
  int in_range = 0;
  for (Eigen::Index e = 0; e < q.edges.rows(); ++e) {
    ++degree[q.edges(e, 0)];
    ++degree[q.edges(e, 1)];
    edges.push_back({q.edges(e, 0), q.edges(e, 1)});
    const double length = (points[q.edges(e, 0)] - points[q.edges(e, 1)]).norm();
    in_range += length >= options.short_ratio * h && length <= options.long_ratio * h;
  }
  out.length_share_in_range = edges.empty() ? 0 : double(in_range) / edges.size();
  int valence4 = 0;
  for (size_t v = 0; v < points.size(); ++v) {
    if (q.vertex_flags[v].open_edge || q.vertex_flags[v].supported_edge) continue;
    ++out.interior_vertices;
    valence4 += degree[v] == 4;
  }
  out.valence4_share = out.interior_vertices ? double(valence4) / out.interior_vertices : 0;
  out.chain_distance = chain_distance(q, mesh, chains, field.diagonal());
  out.crossing_edges = static_cast<int>(crossing_edge_pairs(points, edges).size());
  return out;
}

GammaFaceQuads gamma_face_quads(const std::vector<std::vector<int>>& faces, const std::vector<int>& supported) {
  int largest = -1;
  for (const auto& face : faces)
    for (int v : face) largest = std::max(largest, v);
  std::vector<char> is_supported(largest + 1, 0);
  for (int v : supported)
    if (v >= 0 && v <= largest) is_supported[v] = 1;
  GammaFaceQuads out;
  for (const auto& face : faces) {
    bool opened = false;
    for (size_t k = 0; k < face.size() && !opened; ++k)
      opened = is_supported[face[k]] && is_supported[face[(k + 1) % face.size()]];
    if (opened) continue;
    ++out.faces;
    if (face.size() == 4) ++out.quads;
  }
  out.quad_share = out.faces ? static_cast<double>(out.quads) / out.faces : 0;
  return out;
}

}  // namespace voussoir
