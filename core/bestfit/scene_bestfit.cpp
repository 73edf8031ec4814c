#include "core/bestfit/scene_bestfit.h"

#include <filesystem>
#include <iomanip>
#include <sstream>

#include "core/bestfit/form_diagram_grid.h"

#include <cmath>
#include "core/bestfit/support_selection.h"
#include "core/input_error.h"
#include "core/network.h"

namespace voussoir {
namespace {

using json = nlohmann::json;

struct Reader {
  std::string source;
  [[noreturn]] void fail(const std::string& element, const std::string& problem, const std::string& fix) const {
    throw InputError(source, element, problem, fix);
  }
  double number(const json& value, const std::string& element) const {
    if (!value.is_number()) fail(element, "must be a number", "write a number");
    return value.get<double>();
  }
  Eigen::Vector2d point(const json& value, const std::string& element) const {
    if (!value.is_array() || value.size() != 2) fail(element, "must be a point [x, y]", "write [x, y]");
    return {number(value[0], element + "[0]"), number(value[1], element + "[1]")};
  }
  std::vector<Eigen::Vector2d> polyline(const json& value, const std::string& element) const {
    if (!value.is_array() || value.empty()) fail(element, "must be a list of points [[x, y], ...]", "write [[x, y], ...]");
    std::vector<Eigen::Vector2d> points;
    for (size_t k = 0; k < value.size(); ++k) points.push_back(point(value[k], element + "[" + std::to_string(k) + "]"));
    return points;
  }
};

std::unique_ptr<HeightTarget> read_target(const json& block, const Reader& in, const std::filesystem::path& folder,
                                          TriangleMesh& surface) {
  if (!block.contains("target") || !block["target"].is_object())
    in.fail("bestfit.target", "is missing", "add \"target\": {\"formula\": \"...\"} or {\"mesh\": ...} or {\"image\": ...}");
  const json& target = block["target"];
  auto resolve = [&](const std::string& path) {
    const std::filesystem::path p(path);
    return (p.is_absolute() ? p : folder / p).string();
  };
  if (target.contains("formula")) {
    if (!target["formula"].is_string()) in.fail("bestfit.target.formula", "must be a string", "write H(x, y)");
    return make_formula_target(target["formula"].get<std::string>(), in.source);
  }
  if (target.contains("mesh")) {
    if (!target["mesh"].is_string()) in.fail("bestfit.target.mesh", "must be a path", "name an OBJ, PLY or OFF file");
    const std::string path = resolve(target["mesh"].get<std::string>());
    read_height_field_mesh(path, surface.vertices, surface.triangles);
    return make_mesh_target(surface.vertices, surface.triangles, path);
  }
  if (target.contains("image")) {
    if (!target["image"].is_string()) in.fail("bestfit.target.image", "must be a path", "name a PNG file");
    if (!target.contains("extent") || !target["extent"].is_array() || target["extent"].size() != 4)
      in.fail("bestfit.target.extent", "is missing", "give the plan rectangle [x0, y0, x1, y1] of the image");
    Eigen::Vector4d extent;
    for (int k = 0; k < 4; ++k) extent(k) = in.number(target["extent"][k], "bestfit.target.extent");
    const double scale = target.contains("height_scale") ? in.number(target["height_scale"], "bestfit.target.height_scale") : 1.0;
    const double offset =
        target.contains("height_offset") ? in.number(target["height_offset"], "bestfit.target.height_offset") : 0.0;
    return make_image_target(resolve(target["image"].get<std::string>()), extent, scale, offset);
  }
  in.fail("bestfit.target", "names no kind of target", "give \"formula\", \"mesh\" or \"image\"");
}

FormDiagram read_domain(const json& block, const Reader& in, std::optional<double> spacing_override,
                        const BowyerWatsonOptions& delaunay = {}, BowyerWatsonResult* delaunay_counters = nullptr) {
  if (!block.contains("domain") || !block["domain"].is_object())
    in.fail("bestfit.domain", "is missing (and the scene has no form diagram)",
            "give \"vertices\" and \"faces\", or \"domain\": {\"rectangle\": [x0, y0, x1, y1], ...}");
  const json& domain = block["domain"];
  if (domain.contains("rectangle") && domain.contains("cells")) {
    const json& r = domain["rectangle"];
    const json& cells = domain["cells"];
    if (!r.is_array() || r.size() != 4 || !cells.is_array() || cells.size() != 2)
      in.fail("bestfit.domain", "needs \"rectangle\": [x0, y0, x1, y1] and \"cells\": [nx, ny]", "fix the arrays");
    return rectangle_grid(in.number(r[0], "rectangle"), in.number(r[1], "rectangle"), in.number(r[2], "rectangle"),
                          in.number(r[3], "rectangle"), cells[0].get<int>(), cells[1].get<int>());
  }
  PlanDomain plan_domain;
  if (domain.contains("rectangle")) {
    const json& r = domain["rectangle"];
    if (!r.is_array() || r.size() != 4) in.fail("bestfit.domain.rectangle", "must be [x0, y0, x1, y1]", "fix it");
    const double x0 = in.number(r[0], "rectangle"), y0 = in.number(r[1], "rectangle");
    const double x1 = in.number(r[2], "rectangle"), y1 = in.number(r[3], "rectangle");
    plan_domain.outer = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  } else if (domain.contains("disk")) {
    const json& d = domain["disk"];
    if (!d.is_array() || d.size() != 3) in.fail("bestfit.domain.disk", "must be [cx, cy, radius]", "fix it");
    plan_domain.outer = circle_polygon({in.number(d[0], "disk"), in.number(d[1], "disk")}, in.number(d[2], "disk"), 128);
  } else if (domain.contains("outer")) {
    plan_domain.outer = in.polyline(domain["outer"], "bestfit.domain.outer");
  } else {
    in.fail("bestfit.domain", "has no shape", "give \"rectangle\", \"disk\" or \"outer\"");
  }
  if (domain.contains("holes"))
    for (size_t k = 0; k < domain["holes"].size(); ++k)
      plan_domain.holes.push_back(in.polyline(domain["holes"][k], "bestfit.domain.holes[" + std::to_string(k) + "]"));
  double spacing = 0;
  if (spacing_override)
    spacing = *spacing_override;
  else if (domain.contains("spacing"))
    spacing = in.number(domain["spacing"], "bestfit.domain.spacing");
  if (!(spacing > 0)) in.fail("bestfit.domain.spacing", "must be given and > 0", "give the form-diagram edge length");
  // Refuse a spacing whose form diagram would not fit in memory (or take
  // hours in the best fit) rather than start it. The Delaunay step itself is
  // O(n log n)-ish (core/bestfit/bowyer_watson.h; docs/bestfit.md has times).
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  for (const Eigen::Vector2d& corner : plan_domain.outer) {
    lo = lo.cwiseMin(corner);
    hi = hi.cwiseMax(corner);
  }
  const double estimated_vertices = (hi - lo).prod() / (spacing * spacing * std::sqrt(3.0) / 2);
  if (estimated_vertices > kMaxGeneratedVertices) {
    // 4 digits, rounded up, so that the suggestion itself is accepted.
    const double smallest_spacing = 1.001 * spacing * std::sqrt(estimated_vertices / kMaxGeneratedVertices);
    std::ostringstream problem, fix;
    problem << "= " << spacing << " would generate about " << static_cast<long long>(estimated_vertices)
            << " form-diagram vertices (at most " << static_cast<long long>(kMaxGeneratedVertices) << " are supported)";
    fix << std::setprecision(4) << "use a spacing of at least " << smallest_spacing
        << " (or give the form diagram in the file: \"vertices\" and \"faces\")";
    in.fail("bestfit.domain.spacing", problem.str(), fix.str());
  }
  // A vertex at every point support (pillar), graded rings around it when
  // point_refinement < 1, and the smoothing passes (form_diagram_grid.h).
  DomainRefinement refinement;
  if (domain.contains("point_refinement"))
    refinement.finest_ratio = in.number(domain["point_refinement"], "bestfit.domain.point_refinement");
  if (!(refinement.finest_ratio > 0))
    in.fail("bestfit.domain.point_refinement", "must be > 0", "give the edge length at a pillar over the spacing (1: none)");
  if (domain.contains("point_refinement_radius"))
    refinement.radius = in.number(domain["point_refinement_radius"], "bestfit.domain.point_refinement_radius");
  if (!(refinement.radius > 0))
    in.fail("bestfit.domain.point_refinement_radius", "must be > 0", "give the graded radius in spacings");
  if (domain.contains("smoothing")) {
    const double passes = in.number(domain["smoothing"], "bestfit.domain.smoothing");
    if (!(passes >= 0 && passes <= 100 && passes == std::floor(passes)))
      in.fail("bestfit.domain.smoothing", "must be a whole number of passes from 0 to 100", "give e.g. 1 (0: none)");
    refinement.smoothing_passes = static_cast<int>(passes);
  }
  if (block.contains("supports") && block["supports"].is_object() && block["supports"].contains("points"))
    for (size_t k = 0; k < block["supports"]["points"].size(); ++k)
      refinement.points.push_back(
          in.point(block["supports"]["points"][k], "bestfit.supports.points[" + std::to_string(k) + "]"));
  return triangulate_domain(plan_domain, spacing, refinement, delaunay, delaunay_counters);
}

SupportSelection read_supports(const json& block, const Reader& in) {
  SupportSelection selection;
  if (!block.contains("supports")) return selection;
  const json& s = block["supports"];
  if (!s.is_object()) in.fail("bestfit.supports", "must be an object", "see docs/bestfit.md");
  if (s.contains("boundary")) {
    const std::string which = s["boundary"].get<std::string>();
    if (which == "all")
      selection.whole_boundary = true;
    else if (which == "outer")
      selection.outer_boundary = true;
    else if (which == "holes")
      selection.hole_boundaries = true;
    else if (which != "none")
      in.fail("bestfit.supports.boundary", "must be \"all\", \"outer\", \"holes\" or \"none\"", "pick one");
  }
  if (s.contains("tolerance")) selection.tolerance = in.number(s["tolerance"], "bestfit.supports.tolerance");
  if (s.contains("segments"))
    for (size_t k = 0; k < s["segments"].size(); ++k)
      selection.boundary_polylines.push_back(in.polyline(s["segments"][k], "bestfit.supports.segments[" + std::to_string(k) + "]"));
  if (s.contains("points"))
    for (size_t k = 0; k < s["points"].size(); ++k)
      selection.interior_polylines.push_back({in.point(s["points"][k], "bestfit.supports.points[" + std::to_string(k) + "]")});
  if (s.contains("curves"))
    for (size_t k = 0; k < s["curves"].size(); ++k)
      selection.interior_polylines.push_back(in.polyline(s["curves"][k], "bestfit.supports.curves[" + std::to_string(k) + "]"));
  if (s.contains("indices"))
    for (const auto& index : s["indices"]) selection.indices.push_back(index.get<int>());
  return selection;
}

json matrix_rows(const Eigen::MatrixXd& matrix) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) row.push_back(matrix(r, c));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

FormDiagram generate_form_diagram(const Scene& scene, const std::string& source, std::optional<double> spacing,
                                  const BowyerWatsonOptions& delaunay, BowyerWatsonResult* delaunay_counters) {
  const Reader in{source};
  if (!scene.extra.contains("bestfit") || !scene.extra["bestfit"].is_object())
    in.fail("bestfit", "is missing", "add a \"bestfit\": {\"target\": ..., \"supports\": ...} block (docs/bestfit.md)");
  return read_domain(scene.extra["bestfit"], in, spacing, delaunay, delaunay_counters);
}

BestFitResult solve_scene_bestfit(Scene& scene, const std::string& source, const SceneBestFitOverrides& overrides) {
  const Reader in{source};
  if (!scene.extra.contains("bestfit") || !scene.extra["bestfit"].is_object())
    in.fail("bestfit", "is missing", "add a \"bestfit\": {\"target\": ..., \"supports\": ...} block (docs/bestfit.md)");
  const json block = scene.extra["bestfit"];
  const std::filesystem::path folder = std::filesystem::path(source).parent_path();

  BestFitInput input;
  const std::unique_ptr<HeightTarget> target = read_target(block, in, folder, input.target_surface);
  input.target = target.get();

  std::vector<std::vector<int>> loops;
  if (scene.num_vertices() > 0) {
    if (scene.faces.empty()) in.fail("faces", "are missing", "give the form diagram's faces (CCW in plan)");
    input.plan = scene.vertices.leftCols<2>();
    input.faces = scene.faces;
    input.edges = scene.edges;
    loops = boundary_loops(input.plan, input.faces);
  } else {
    FormDiagram diagram = read_domain(block, in, overrides.spacing);
    input.plan = diagram.vertices;
    input.faces = diagram.faces;
    input.edges = edges_from_faces(diagram.faces);
    loops = diagram.boundary_loops;
  }
  input.supports = scene.supports;
  if (block.contains("supports")) {
    std::vector<int> selected = select_supports(input.plan, loops, read_supports(block, in));
    input.supports.insert(input.supports.end(), selected.begin(), selected.end());
    std::sort(input.supports.begin(), input.supports.end());
    input.supports.erase(std::unique(input.supports.begin(), input.supports.end()), input.supports.end());
  }

  BestFitOptions options;
  auto number_or = [&](const char* key, double fallback) {
    return block.contains(key) ? in.number(block[key], std::string("bestfit.") + key) : fallback;
  };
  options.load_density = number_or("load_density", 1.0);
  if (!(options.load_density > 0)) in.fail("bestfit.load_density", "must be > 0", "give density x thickness");
  options.reciprocal.beta = number_or("beta", options.reciprocal.beta);
  options.reciprocal.tolerance_deg = number_or("tolerance_deg", options.reciprocal.tolerance_deg);
  options.final_tolerance_deg = number_or("final_tolerance_deg", options.final_tolerance_deg);
  options.max_iterations = static_cast<int>(number_or("max_iterations", options.max_iterations));
  options.gauss_newton_polish = static_cast<int>(number_or("gauss_newton_polish", options.gauss_newton_polish));
  options.polish_cycles = static_cast<int>(number_or("polish_cycles", options.polish_cycles));
  if (options.gauss_newton_polish < 0) in.fail("bestfit.gauss_newton_polish", "must be >= 0", "give a step count");
  options.max_hausdorff_normalized = number_or("max_hausdorff_normalized", 0.0);
  options.ceres.rounds = static_cast<int>(number_or("ceres_rounds", options.ceres.rounds));
  options.ceres.initial_barrier = number_or("ceres_initial_barrier", options.ceres.initial_barrier);
  options.ceres.barrier_reduction = number_or("ceres_barrier_reduction", options.ceres.barrier_reduction);
  options.ceres.start_fraction = number_or("ceres_start_fraction", options.ceres.start_fraction);
  options.ceres.lbfgs_rank = static_cast<int>(number_or("ceres_lbfgs_rank", options.ceres.lbfgs_rank));
  options.ceres.initial_penalty = number_or("ceres_initial_penalty", options.ceres.initial_penalty);
  options.ceres.penalty_growth = number_or("ceres_penalty_growth", options.ceres.penalty_growth);
  if (options.ceres.rounds < 1 || !(options.ceres.initial_barrier >= 0) || !(options.ceres.barrier_reduction >= 0) ||
      !(options.ceres.barrier_reduction <= 1) || !(options.ceres.start_fraction > 0) ||
      !(options.ceres.start_fraction < 1) || options.ceres.lbfgs_rank < 1 || !(options.ceres.initial_penalty > 0) ||
      !(options.ceres.penalty_growth >= 1))
    in.fail("bestfit.ceres_*",
            "rounds and lbfgs_rank must be >= 1, the penalty > 0, its growth >= 1, the barrier >= 0, its reduction in "
            "[0, 1], the start fraction in (0, 1)",
            "give values in range");
  if (block.contains("allow_approximate")) options.allow_approximate = block["allow_approximate"].get<bool>();
  if (block.contains("hold_supports")) options.reciprocal.hold_supports = block["hold_supports"].get<bool>();
  std::string method = block.value("method", std::string("lbfgs"));
  std::string measure = block.value("measure", std::string("surface"));
  const std::string area = block.value("area", std::string("voronoi"));
  if (overrides.method) method = *overrides.method;
  if (overrides.measure) measure = *overrides.measure;
  if (overrides.max_iterations) options.max_iterations = *overrides.max_iterations;
  if (overrides.max_hausdorff_normalized) options.max_hausdorff_normalized = *overrides.max_hausdorff_normalized;
  if (overrides.allow_approximate) options.allow_approximate = *overrides.allow_approximate;
  options.progress = overrides.progress;
  if (method != "gauss-newton" && method != "lbfgs" && method != "gradient-descent" && method != "ceres")
    in.fail("bestfit.method", "must be \"gauss-newton\", \"lbfgs\", \"ceres\" or \"gradient-descent\"", "pick one");
  if (measure != "surface" && measure != "plan") in.fail("bestfit.measure", "must be \"surface\" or \"plan\"", "pick one");
  if (area != "voronoi" && area != "barycentric") in.fail("bestfit.area", "must be \"voronoi\" or \"barycentric\"", "pick one");
  options.method = method == "gauss-newton" ? DescentMethod::GaussNewton
                   : method == "lbfgs"      ? DescentMethod::ReciprocalLBFGS
                   : method == "ceres"      ? DescentMethod::CeresLineSearch
                                            : DescentMethod::GradientDescent;
  options.area_measure = measure == "plan" ? AreaMeasure::Plan : AreaMeasure::Surface;
  options.area_kind = area == "voronoi" ? DualArea::Voronoi : DualArea::Barycentric;

  const BestFitResult result = best_fit(input, options);
  std::ostringstream figures;
  figures << "hausdorff_normalized " << result.hausdorff_normalized << ", max_relative_residual "
          << result.max_relative_residual << ", reciprocal_max_angle_deg " << result.reciprocal_max_angle_deg << ", "
          << result.iterations << " iterations";
  if (!result.success) throw NumericalFailure(source + ": bestfit failed: " + result.message + " (" + figures.str() + ")");

  scene.vertices = result.vertices;
  scene.faces = input.faces;
  scene.edges = input.edges;
  scene.edges_from_file = true;
  scene.supports = input.supports;
  scene.loads = result.loads;
  scene.force_densities = result.force_densities;
  json force_diagram;
  force_diagram["vertices"] = matrix_rows(result.force_diagram);
  force_diagram["edges"] = matrix_rows(result.topology.dual_edges.cast<double>());
  for (auto& edge : force_diagram["edges"]) edge = json::array({edge[0].get<int>(), edge[1].get<int>()});
  scene.extra["force_diagram"] = force_diagram;
  scene.extra["target_heights"] = std::vector<double>(result.target_heights.data(),
                                                      result.target_heights.data() + result.target_heights.size());
  json boundary;
  const auto final_loops = boundary_loops(result.vertices.leftCols<2>(), input.faces);
  boundary["outer"] = final_loops.empty() ? json::array() : json(final_loops[0]);
  boundary["holes"] = json::array();
  for (size_t k = 1; k < final_loops.size(); ++k) boundary["holes"].push_back(final_loops[k]);
  scene.extra["boundary"] = boundary;

  json& report = scene.report;
  report = json::object();
  report["solved"] = "bestfit";
  report["target"] = input.target->description();
  report["method"] = method;
  report["vertices"] = scene.num_vertices();
  int unsupported_edges = 0;
  for (bool in_form : result.topology.in_form) unsupported_edges += in_form;
  report["edges"] = scene.num_edges();
  report["unsupported_edges"] = unsupported_edges;
  report["status"] = result.status;
  report["straight_open_edge_vertices"] = result.straight_open_edge_vertices;
  report["straight_open_edge_deviation"] = result.straight_open_edge_deviation;
  report["hausdorff_normalized"] = result.hausdorff_normalized;
  report["hausdorff"] = result.hausdorff;
  report["max_relative_residual"] = result.max_relative_residual;
  report["worst_vertex"] = result.worst_vertex;
  report["worst_deviation"] = result.worst_deviation;
  report["reciprocal_max_angle_deg"] = result.reciprocal_max_angle_deg;
  report["iterations"] = result.iterations;
  report["active_set_changes"] = result.active_set_changes;
  if (options.method == DescentMethod::CeresLineSearch) {
    report["descent_evaluations"] = result.descent_evaluations;
    report["raised_edges"] = result.raised_edges;
    report["tension_edges"] = result.tension_edges;
    report["descent_termination"] = result.descent_termination;
  }
  report["reciprocal_iterations"] = result.reciprocal_iterations;
  report["final_reciprocal_iterations"] = result.final_reciprocal_iterations;
  report["scale"] = result.scale;
  report["initial_energy"] = result.initial_energy;
  report["final_energy"] = result.final_energy;
  report["seconds"] = result.seconds;
  report["fit_seconds"] = result.fit_seconds;
  report["reciprocal_seconds"] = result.reciprocal_seconds;
  report["figures_seconds"] = result.figures_seconds;
  report["convention"] = "sum_j q_ij (z_i - z_j) = F_i at unsupported i";
  return result;
}

}  // namespace voussoir
