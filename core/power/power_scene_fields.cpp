#include "core/power/power_scene_fields.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "core/power/boundary_conditions.h"

namespace voussoir {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<int> read_loop(const nlohmann::json& value, int num_vertices, const std::string& source,
                           const std::string& element) {
  if (!value.is_array() || value.size() < 3)
    throw InputError(source, element, "a boundary loop must be an array of at least 3 vertex indices",
                     "list the loop's vertices in order");
  std::vector<int> loop;
  for (size_t k = 0; k < value.size(); ++k) {
    if (!value[k].is_number_integer() || value[k].get<long long>() < 0 || value[k].get<long long>() >= num_vertices)
      throw InputError(source, element + "[" + std::to_string(k) + "]", "not a vertex index in [0, " +
                       std::to_string(num_vertices) + ")", "use 0-based indices into \"vertices\"");
    loop.push_back(value[k].get<int>());
  }
  if (loop.size() > 3 && loop.front() == loop.back()) loop.pop_back();  // tolerate a repeated closing vertex
  return loop;
}

}  // namespace

PlanDomain read_plan_domain(const Scene& scene, const std::string& source) {
  PlanDomain domain;
  if (!scene.extra.contains("boundary")) return domain;
  const nlohmann::json& boundary = scene.extra["boundary"];
  if (!boundary.is_object())
    throw InputError(source, "boundary", "must be an object {\"outer\": [...], \"holes\": [[...], ...]}",
                     "see docs/power-diagrams.md");
  if (boundary.contains("outer")) domain.outer = read_loop(boundary["outer"], scene.num_vertices(), source, "boundary.outer");
  if (boundary.contains("holes")) {
    if (!boundary["holes"].is_array())
      throw InputError(source, "boundary.holes", "must be an array of vertex loops", "see docs/power-diagrams.md");
    for (size_t h = 0; h < boundary["holes"].size(); ++h)
      domain.holes.push_back(read_loop(boundary["holes"][h], scene.num_vertices(), source,
                                       "boundary.holes[" + std::to_string(h) + "]"));
  }
  return domain;
}

bool loop_is_convex(const Eigen::MatrixX2d& V, const std::vector<int>& loop) {
  double area = 0;
  const size_t n = loop.size();
  for (size_t k = 0; k < n; ++k) area += cross2(V.row(loop[k]).transpose(), V.row(loop[(k + 1) % n]).transpose());
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d in = (V.row(loop[k]) - V.row(loop[(k + n - 1) % n])).transpose();
    const Eigen::Vector2d out = (V.row(loop[(k + 1) % n]) - V.row(loop[k])).transpose();
    if (cross2(in, out) * (area > 0 ? 1 : -1) < -1e-12 * in.norm() * out.norm()) return false;
  }
  return true;
}

// Segment tuples given in the scene set the weights of their vertices
// (w = |p|^2 - 2 (a x + b y + h)); a vertex shared by two tuples must get
// the same weight from both (the paper's shared offset at a supported vertex).
void apply_segment_tuples(const Scene& scene, const Eigen::MatrixX2d& V, Eigen::VectorXd& w, const std::string& source) {
  if (!scene.extra.contains("segments")) return;
  const nlohmann::json& segments = scene.extra["segments"];
  if (!segments.is_array())
    throw InputError(source, "segments", "must be an array of {\"vertices\": [...], \"a\", \"b\", \"h\"}",
                     "see docs/power-diagrams.md");
  std::vector<int> set_by(static_cast<size_t>(V.rows()), -1);
  const double scale = std::max(1.0, V.cwiseAbs().maxCoeff() * V.cwiseAbs().maxCoeff());
  for (size_t k = 0; k < segments.size(); ++k) {
    const nlohmann::json& segment = segments[k];
    const std::string element = "segments[" + std::to_string(k) + "]";
    if (!segment.is_object() || !segment.contains("vertices"))
      throw InputError(source, element, "a segment needs \"vertices\"", "see docs/power-diagrams.md");
    if (!segment.contains("a") || !segment.contains("b") || !segment.contains("h")) continue;
    // Tuples written by from-weights are derived from the weights ("fitted": true): not imposed again, so that
    // editing the weights afterwards is not undone by stale tuples.
    if (segment.contains("fitted") && segment["fitted"].is_boolean() && segment["fitted"].get<bool>()) continue;
    if (!segment["a"].is_number() || !segment["b"].is_number() || !segment["h"].is_number())
      throw InputError(source, element, "\"a\", \"b\", \"h\" must be numbers", "");
    const double a = segment["a"].get<double>(), b = segment["b"].get<double>(), h = segment["h"].get<double>();
    if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(h))
      throw InputError(source, element, "\"a\", \"b\", \"h\" must be finite", "");
    const nlohmann::json& vertices = segment["vertices"];
    if (!vertices.is_array()) throw InputError(source, element + ".vertices", "must be an array", "");
    for (size_t m = 0; m < vertices.size(); ++m) {
      if (!vertices[m].is_number_integer() || vertices[m].get<long long>() < 0 ||
          vertices[m].get<long long>() >= V.rows())
        throw InputError(source, element + ".vertices[" + std::to_string(m) + "]", "not a vertex index", "");
      const int v = vertices[m].get<int>();
      const double weight = weight_on_segment_plane(V.row(v).transpose(), a, b, h);
      if (set_by[static_cast<size_t>(v)] >= 0 && std::abs(w(v) - weight) > 1e-9 * scale)
        throw InputError(source, element, "vertex " + std::to_string(v) + " is on segments " +
                         std::to_string(set_by[static_cast<size_t>(v)]) + " and " + std::to_string(k) +
                         " whose planes give it different weights",
                         "make both planes pass through its lifted point: a x + b y + h equal for both at that vertex");
      w(v) = weight;
      set_by[static_cast<size_t>(v)] = static_cast<int>(k);
    }
  }
}

}  // namespace voussoir
