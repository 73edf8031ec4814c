#include "core/tna/scene_horizontal.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.h"
#include "core/network.h"
#include "core/tna/relax_openings.h"

namespace voussoir {
namespace {

void check_options(const Scene& scene, const std::string& source, const HorizontalOptions& options) {
  if (!(options.alpha >= 0 && options.alpha <= 100))
    throw InputError(source, "--alpha", "is " + std::to_string(options.alpha) + ", outside [0, 100]",
                     "pass 100 to keep the form diagram's directions, 0 to take the force diagram's, or a "
                     "weight in between");
  if (!(options.tolerance_deg > 0))
    throw InputError(source, "--tolerance-deg", "must be positive", "pass an angle in degrees, e.g. 0.01");
  for (size_t k = 0; k < options.fixed.size(); ++k)
    if (options.fixed[k] < 0 || options.fixed[k] >= scene.num_vertices())
      throw InputError(source, "--fixed[" + std::to_string(k) + "]",
                       "vertex " + std::to_string(options.fixed[k]) + " is out of range (the scene has " +
                           std::to_string(scene.num_vertices()) + " vertices)",
                       "list vertex indices from 0 to " + std::to_string(scene.num_vertices() - 1));
}

// Every part of the form diagram needs a support, and every free vertex two
// or more edges that can balance: one edge, or two that are not opposite,
// can only carry zero force (COMPAS fails there with a KeyError).
void check_form_diagram(const Scene& scene, const std::string& source) {
  if (scene.faces.empty())
    throw InputError(source, "faces", "are missing", "give the form diagram's faces, counter-clockwise in plan");
  if (scene.supports.empty())
    throw InputError(source, "supports", "no vertex is supported", "list the supported vertices in \"supports\"");
  const std::vector<bool> supported = scene.supported_mask();
  const int n = scene.num_vertices();
  const std::vector<int> component = connected_components(n, scene.edges);
  std::vector<bool> component_supported(static_cast<size_t>(n), false);
  for (int v = 0; v < n; ++v)
    if (supported[v]) component_supported[component[v]] = true;
  std::vector<std::vector<int>> neighbours(static_cast<size_t>(n));
  for (Eigen::Index e = 0; e < scene.edges.rows(); ++e) {
    neighbours[scene.edges(e, 0)].push_back(scene.edges(e, 1));
    neighbours[scene.edges(e, 1)].push_back(scene.edges(e, 0));
  }
  for (int v = 0; v < n; ++v) {
    const std::string element = "vertices[" + std::to_string(v) + "]";
    if (!component_supported[component[v]])
      throw InputError(source, element, "is in a part of the form diagram with no support",
                       "support a vertex of that part, join it to a supported part, or remove it");
    if (supported[v] || neighbours[v].size() > 2) continue;
    bool balances = false;
    if (neighbours[v].size() == 2) {
      const Eigen::Vector2d p = scene.vertices.row(v).head<2>().transpose();
      const Eigen::Vector2d a = scene.vertices.row(neighbours[v][0]).head<2>().transpose() - p;
      const Eigen::Vector2d b = scene.vertices.row(neighbours[v][1]).head<2>().transpose() - p;
      balances = a.dot(b) < 0 && std::abs(a.x() * b.y() - a.y() * b.x()) <= 1e-9 * a.norm() * b.norm();
    }
    if (!balances)
      throw InputError(source, element,
                       "is a free vertex with " + std::to_string(neighbours[v].size()) +
                           (neighbours[v].size() == 2 ? " edges that are not opposite" : " edge") +
                           ": their forces cannot balance in plan, so they would carry nothing",
                       "support it, or remove it (join its two neighbours directly), or give it more edges");
  }
}

// Relaxes the plan for the openings' sag; its figures go into `report`.
Eigen::MatrixX2d relaxed_plan(const Scene& scene, const std::string& source, const SceneHorizontalOptions& options,
                              nlohmann::json& report) {
  const std::vector<bool> supported = scene.supported_mask();
  ForceDiagramTopology topology;
  try {
    topology = force_diagram_topology(scene.num_vertices(), scene.faces, scene.edges, supported);
  } catch (const InputError& error) {
    throw error.in(source);
  }
  RelaxOpeningsOptions relax;
  relax.sag = *options.relax_openings_sag;
  relax.fixed = options.horizontal.fixed;
  const RelaxOpeningsResult result =
      relax_openings(scene.vertices.leftCols<2>(), scene.edges, supported, topology, relax);
  if (result.openings == 0)
    throw InputError(source, "--relax-openings",
                     "the form diagram has no unsupported opening between two supports to relax",
                     "leave out --relax-openings, or free a boundary stretch between two supports");
  if (!result.success) throw NumericalFailure(source + ": relaxing the openings failed: " + result.message);
  report = {{"sag", relax.sag},           {"openings", result.openings},
            {"sags", result.sags},        {"force_densities", result.force_densities},
            {"chains", result.chains},    {"unsupported_loops", result.unsupported_loops},
            {"iterations", result.iterations}, {"max_sag_error", result.max_sag_error}};
  return result.plan;
}

}  // namespace

HorizontalResult solve_scene_horizontal(Scene& scene, const std::string& source, const SceneHorizontalOptions& options) {
  check_options(scene, source, options.horizontal);
  check_form_diagram(scene, source);
  const std::vector<bool> supported = scene.supported_mask();
  nlohmann::json relax_report;
  const Eigen::MatrixX2d plan = options.relax_openings_sag ? relaxed_plan(scene, source, options, relax_report)
                                                            : Eigen::MatrixX2d(scene.vertices.leftCols<2>());

  HorizontalResult result;
  try {
    result = horizontal_equilibrium(plan, scene.faces, scene.edges, supported, options.horizontal);
  } catch (const InputError& error) {
    throw error.in(source);
  }
  if (!result.success) throw NumericalFailure(source + ": horizontal equilibrium failed: " + result.message);
  for (Eigen::Index e = 0; e < result.force_densities.size(); ++e)
    if (result.force_densities(e) < 0)
      throw NumericalFailure(source + ": horizontal equilibrium failed: edges[" + std::to_string(e) +
                             "] ends in tension (q = " + std::to_string(result.force_densities(e)) +
                             "); lower --tolerance-deg");

  scene.vertices.leftCols<2>() = result.plan;
  scene.force_densities = result.force_densities;
  scene.extra["force_diagram"] = force_diagram_to_json(result.topology, result.force_diagram);
  double smallest = INFINITY, largest = 0;
  for (Eigen::Index e = 0; e < result.force_densities.size(); ++e)
    if (result.topology.in_form[e]) {
      smallest = std::min(smallest, result.force_densities(e));
      largest = std::max(largest, result.force_densities(e));
    }
  nlohmann::json& report = scene.report;
  report["solved"] = "horizontal equilibrium";
  const double alpha = options.horizontal.alpha;
  report["horizontal"] = {{"alpha", alpha},
                          {"beta", 1 - alpha / 100},
                          {"tolerance_deg", options.horizontal.tolerance_deg},
                          {"max_angle_deg", result.max_angle_deg},
                          {"iterations", result.iterations},
                          {"largest_plan_move", result.largest_plan_move},
                          {"fixed_vertices", options.horizontal.fixed},
                          {"min_force_density", std::isfinite(smallest) ? smallest : 0.0},
                          {"max_force_density", largest},
                          {"seconds", result.seconds}};
  if (options.relax_openings_sag) report["horizontal"]["relax_openings"] = relax_report;
  return result;
}

}  // namespace voussoir
