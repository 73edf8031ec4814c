#include "core/bestfit/bestfit_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "core/input_error.h"
#include "core/plan_loops.h"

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
  // A whole number in [lo, hi] (read as a double first, so 1e300 is refused, not wrapped).
  int whole(const json& value, const std::string& element, long long lo, long long hi) const {
    const double x = number(value, element);
    if (x != std::floor(x) || x < static_cast<double>(lo) || x > static_cast<double>(hi))
      fail(element, "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi),
           "give a whole number in that range");
    return static_cast<int>(x);
  }
  std::string text(const json& value, const std::string& element, const std::string& choices) const {
    if (!value.is_string()) fail(element, "must be a string", "write one of " + choices);
    return value.get<std::string>();
  }
  bool boolean(const json& value, const std::string& element) const {
    if (!value.is_boolean()) fail(element, "must be true or false", "write true or false (no quotes)");
    return value.get<bool>();
  }
  const json& array(const json& value, const std::string& element, const std::string& shape) const {
    if (!value.is_array()) fail(element, "must be an array", "write it as " + shape);
    return value;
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

void check_plan_domain(const PlanDomain& domain, const Reader& in) {
  std::vector<std::vector<Eigen::Vector2d>> loops = {domain.outer};
  std::vector<std::string> names = {"bestfit.domain.outer"};
  for (size_t h = 0; h < domain.holes.size(); ++h) {
    loops.push_back(domain.holes[h]);
    names.push_back("bestfit.domain.holes[" + std::to_string(h) + "]");
  }
  check_plan_loops(loops, names, true, in.source);
}

// [x0, y0, x1, y1] with x0 < x1 and y0 < y1, or InputError naming `element` (r: an array of 4).
Eigen::Vector4d rectangle_corners(const json& r, const Reader& in, const std::string& element = "bestfit.domain.rectangle") {
  Eigen::Vector4d corners;
  for (int k = 0; k < 4; ++k) corners(k) = in.number(r[k], element + "[" + std::to_string(k) + "]");
  if (!(corners(0) < corners(2)) || !(corners(1) < corners(3)))
    in.fail(element, "needs x0 < x1 and y0 < y1", "write [x0, y0, x1, y1] with the low corner first");
  return corners;
}

PlanDomain read_plan_shape(const json& domain, const Reader& in) {
  PlanDomain plan_domain;
  if (domain.contains("rectangle")) {
    const json& r = domain["rectangle"];
    if (!r.is_array() || r.size() != 4) in.fail("bestfit.domain.rectangle", "must be [x0, y0, x1, y1]", "fix it");
    const Eigen::Vector4d corners = rectangle_corners(r, in);
    const double x0 = corners(0), y0 = corners(1), x1 = corners(2), y1 = corners(3);
    plan_domain.outer = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  } else if (domain.contains("disk")) {
    const json& d = domain["disk"];
    if (!d.is_array() || d.size() != 3) in.fail("bestfit.domain.disk", "must be [cx, cy, radius]", "fix it");
    const double radius = in.number(d[2], "bestfit.domain.disk[2]");
    if (!(radius > 0)) in.fail("bestfit.domain.disk[2]", "the radius must be > 0", "give a positive radius");
    plan_domain.outer =
        circle_polygon({in.number(d[0], "bestfit.domain.disk[0]"), in.number(d[1], "bestfit.domain.disk[1]")}, radius, 128);
  } else if (domain.contains("outer")) {
    plan_domain.outer = in.polyline(domain["outer"], "bestfit.domain.outer");
  } else {
    in.fail("bestfit.domain", "has no shape", "give \"rectangle\", \"disk\" or \"outer\"");
  }
  if (domain.contains("holes")) {
    const json& holes = in.array(domain["holes"], "bestfit.domain.holes", "[[[x, y], ...], ...]");
    for (size_t k = 0; k < holes.size(); ++k)
      plan_domain.holes.push_back(in.polyline(holes[k], "bestfit.domain.holes[" + std::to_string(k) + "]"));
  }
  // A loop written closed (its first point repeated at the end) is the same loop.
  auto drop_closing_point = [](std::vector<Eigen::Vector2d>& loop) {
    if (loop.size() > 3 && loop.front() == loop.back()) loop.pop_back();
  };
  drop_closing_point(plan_domain.outer);
  for (auto& hole : plan_domain.holes) drop_closing_point(hole);
  check_plan_domain(plan_domain, in);
  return plan_domain;
}

// Refuses a spacing whose form diagram would not fit in memory (or take
// hours in the best fit) rather than start it.
void check_generated_size(const PlanDomain& plan_domain, double spacing, const Reader& in) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  for (const Eigen::Vector2d& corner : plan_domain.outer) {
    lo = lo.cwiseMin(corner);
    hi = hi.cwiseMax(corner);
  }
  const double estimated_vertices = (hi - lo).prod() / (spacing * spacing * std::sqrt(3.0) / 2);
  if (estimated_vertices <= kMaxGeneratedVertices) return;
  // 4 digits, rounded up, so that the suggestion itself is accepted.
  const double smallest_spacing = 1.001 * spacing * std::sqrt(estimated_vertices / kMaxGeneratedVertices);
  std::ostringstream problem, fix;
  problem << "= " << spacing << " would generate about " << static_cast<long long>(estimated_vertices)
          << " form-diagram vertices (at most " << static_cast<long long>(kMaxGeneratedVertices) << " are supported)";
  fix << std::setprecision(4) << "use a spacing of at least " << smallest_spacing
      << " (or give the form diagram in the file: \"vertices\" and \"faces\")";
  in.fail("bestfit.domain.spacing", problem.str(), fix.str());
}

DomainRefinement read_refinement(const json& domain, const Reader& in) {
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
  if (domain.contains("boundary_samples")) {
    const std::string samples =
        in.text(domain["boundary_samples"], "bestfit.domain.boundary_samples", "\"spacing\" or \"corners\"");
    if (samples != "spacing" && samples != "corners")
      in.fail("bestfit.domain.boundary_samples", "must be \"spacing\" or \"corners\"",
              "give \"corners\" to keep the polygons' corners as the only boundary samples");
    refinement.split_boundary_sides = samples == "spacing";
  }
  return refinement;
}

}  // namespace

const json& bestfit_block(const Scene& scene, const std::string& source) {
  if (!scene.extra.contains("bestfit") || !scene.extra["bestfit"].is_object())
    Reader{source}.fail("bestfit", "is missing",
                        "add a \"bestfit\": {\"target\": ..., \"supports\": ...} block (docs/bestfit.md)");
  return scene.extra["bestfit"];
}

json bestfit_block_with_mesh_target(const Scene& scene, const std::string& mesh_path) {
  const std::string path = std::filesystem::absolute(mesh_path).lexically_normal().string();
  Eigen::MatrixX3d vertices;
  Eigen::MatrixX3i triangles;
  read_height_field_mesh(path, vertices, triangles);
  if (scene.extra.contains("bestfit") && scene.extra["bestfit"].is_object()) {
    json block = scene.extra["bestfit"];
    block["target"] = {{"mesh", path}};
    return block;
  }
  const Eigen::Vector3d lo = vertices.rows() ? Eigen::Vector3d(vertices.colwise().minCoeff()) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d hi = vertices.rows() ? Eigen::Vector3d(vertices.colwise().maxCoeff()) : Eigen::Vector3d::Zero();
  const double side = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  if (!(std::min(hi.x() - lo.x(), hi.y() - lo.y()) > 0))
    throw InputError(path, "", "covers no area in plan (x, y)", "give a height-field mesh over a plan domain, z up");
  return {{"target", {{"mesh", path}}},
          {"domain", {{"rectangle", {lo.x(), lo.y(), hi.x(), hi.y()}}, {"spacing", side / 15}}},
          {"supports", {{"boundary", "all"}}}};
}

TargetSpec read_target_spec(const json& block, const std::string& source) {
  const Reader in{source};
  const std::filesystem::path folder = std::filesystem::path(source).parent_path();
  if (!block.contains("target") || !block["target"].is_object())
    in.fail("bestfit.target", "is missing", "add \"target\": {\"formula\": \"...\"} or {\"mesh\": ...} or {\"image\": ...}");
  const json& target = block["target"];
  auto resolve = [&](const std::string& path) {
    const std::filesystem::path p(path);
    return (p.is_absolute() ? p : folder / p).string();
  };
  TargetSpec spec;
  if (target.contains("formula")) {
    if (!target["formula"].is_string()) in.fail("bestfit.target.formula", "must be a string", "write H(x, y)");
    spec.target = make_formula_target(target["formula"].get<std::string>(), in.source);
    return spec;
  }
  if (target.contains("mesh")) {
    if (!target["mesh"].is_string()) in.fail("bestfit.target.mesh", "must be a path", "name an OBJ, PLY or OFF file");
    const std::string path = resolve(target["mesh"].get<std::string>());
    read_height_field_mesh(path, spec.surface.vertices, spec.surface.triangles);
    spec.target = make_mesh_target(spec.surface.vertices, spec.surface.triangles, path);
    return spec;
  }
  if (target.contains("image")) {
    if (!target["image"].is_string()) in.fail("bestfit.target.image", "must be a path", "name a PNG file");
    if (!target.contains("extent") || !target["extent"].is_array() || target["extent"].size() != 4)
      in.fail("bestfit.target.extent", "is missing", "give the plan rectangle [x0, y0, x1, y1] of the image");
    const Eigen::Vector4d extent = rectangle_corners(target["extent"], in, "bestfit.target.extent");
    const double scale = target.contains("height_scale") ? in.number(target["height_scale"], "bestfit.target.height_scale") : 1.0;
    const double offset =
        target.contains("height_offset") ? in.number(target["height_offset"], "bestfit.target.height_offset") : 0.0;
    spec.target = make_image_target(resolve(target["image"].get<std::string>()), extent, scale, offset);
    return spec;
  }
  in.fail("bestfit.target", "names no kind of target", "give \"formula\", \"mesh\" or \"image\"");
}

DomainSpec read_domain_spec(const json& block, const std::string& source, const SupportsSpec& supports,
                            std::optional<double> spacing_override) {
  const Reader in{source};
  if (!block.contains("domain") || !block["domain"].is_object())
    in.fail("bestfit.domain", "is missing (and the scene has no form diagram)",
            "give \"vertices\" and \"faces\", or \"domain\": {\"rectangle\": [x0, y0, x1, y1], ...}");
  const json& domain = block["domain"];
  DomainSpec spec;
  if (domain.contains("rectangle") && domain.contains("cells")) {
    const json& r = domain["rectangle"];
    const json& cells = domain["cells"];
    if (!r.is_array() || r.size() != 4 || !cells.is_array() || cells.size() != 2)
      in.fail("bestfit.domain", "needs \"rectangle\": [x0, y0, x1, y1] and \"cells\": [nx, ny]", "fix the arrays");
    spec.structured_grid = true;
    spec.rectangle = rectangle_corners(r, in);
    spec.cells_x = in.whole(cells[0], "bestfit.domain.cells[0]", 1, 1000);
    spec.cells_y = in.whole(cells[1], "bestfit.domain.cells[1]", 1, 1000);
    spec.plan.outer = {{spec.rectangle(0), spec.rectangle(1)}, {spec.rectangle(2), spec.rectangle(1)},
                       {spec.rectangle(2), spec.rectangle(3)}, {spec.rectangle(0), spec.rectangle(3)}};
    return spec;
  }
  spec.plan = read_plan_shape(domain, in);
  if (spacing_override)
    spec.spacing = *spacing_override;
  else if (domain.contains("spacing"))
    spec.spacing = in.number(domain["spacing"], "bestfit.domain.spacing");
  if (!(spec.spacing > 0)) in.fail("bestfit.domain.spacing", "must be given and > 0", "give the form-diagram edge length");
  check_generated_size(spec.plan, spec.spacing, in);
  spec.refinement = read_refinement(domain, in);
  spec.refinement.points = supports.points;
  return spec;
}

PlanDomain read_domain_shape(const json& block, const std::string& source) {
  const Reader in{source};
  if (!block.contains("domain") || !block["domain"].is_object())
    in.fail("bestfit.domain", "is missing", "give \"domain\": {\"rectangle\": [x0, y0, x1, y1]} (or \"disk\", \"outer\")");
  return read_plan_shape(block["domain"], in);
}

bool read_start_from_force_densities(const json& block, const std::string& source) {
  if (!block.contains("start")) return false;
  const json& start = block["start"];
  if (start == "force_densities") return true;
  if (start == "least_squares") return false;
  Reader{source}.fail("bestfit.start", "must be \"least_squares\" or \"force_densities\"",
                      "write \"start\": \"force_densities\" to start from the scene's force densities");
}

SupportsSpec read_supports_spec(const json& block, const std::string& source) {
  const Reader in{source};
  SupportsSpec spec;
  SupportSelection& selection = spec.selection;
  if (!block.contains("supports")) return spec;
  const json& s = block["supports"];
  if (!s.is_object()) in.fail("bestfit.supports", "must be an object", "see docs/bestfit.md");
  if (s.contains("boundary")) {
    const std::string which = in.text(s["boundary"], "bestfit.supports.boundary", "\"all\", \"outer\", \"holes\", \"none\"");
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
    for (size_t k = 0; k < in.array(s["segments"], "bestfit.supports.segments", "[...]").size(); ++k)
      selection.boundary_polylines.push_back(in.polyline(s["segments"][k], "bestfit.supports.segments[" + std::to_string(k) + "]"));
  if (s.contains("points"))
    for (size_t k = 0; k < in.array(s["points"], "bestfit.supports.points", "[...]").size(); ++k) {
      spec.points.push_back(in.point(s["points"][k], "bestfit.supports.points[" + std::to_string(k) + "]"));
      selection.interior_polylines.push_back({spec.points.back()});
    }
  if (s.contains("curves"))
    for (size_t k = 0; k < in.array(s["curves"], "bestfit.supports.curves", "[...]").size(); ++k) {
      spec.curves.push_back(in.polyline(s["curves"][k], "bestfit.supports.curves[" + std::to_string(k) + "]"));
      selection.interior_polylines.push_back(spec.curves.back());
    }
  if (s.contains("indices"))
    for (size_t k = 0; k < in.array(s["indices"], "bestfit.supports.indices", "[i, j, ...]").size(); ++k)
      selection.indices.push_back(
          in.whole(s["indices"][k], "bestfit.supports.indices[" + std::to_string(k) + "]", 0, 2147483647));
  return spec;
}

FormDiagram build_lattice_form_diagram(const DomainSpec& domain) {
  if (domain.structured_grid)
    return rectangle_grid(domain.rectangle(0), domain.rectangle(1), domain.rectangle(2), domain.rectangle(3),
                          domain.cells_x, domain.cells_y);
  return triangulate_domain(domain.plan, domain.spacing, domain.refinement);
}

BestFitOptions read_fit_options(const json& block, const std::string& source, const SceneBestFitOverrides& overrides) {
  const Reader in{source};
  BestFitOptions options;
  auto number_or = [&](const char* key, double fallback) {
    return block.contains(key) ? in.number(block[key], std::string("bestfit.") + key) : fallback;
  };
  options.load_density = number_or("load_density", 1.0);
  if (!(options.load_density > 0)) in.fail("bestfit.load_density", "must be > 0", "give density x thickness");
  options.reciprocal.beta = number_or("beta", options.reciprocal.beta);
  options.reciprocal.tolerance_deg = number_or("tolerance_deg", options.reciprocal.tolerance_deg);
  options.final_tolerance_deg = number_or("final_tolerance_deg", options.final_tolerance_deg);
  if (!(options.reciprocal.tolerance_deg > 0) || !(options.final_tolerance_deg > 0))
    in.fail("bestfit.tolerance_deg", "and final_tolerance_deg must be > 0", "give an angle in degrees, e.g. 1e-6");
  options.moving_plan.plan_weight = number_or("plan_weight", options.moving_plan.plan_weight);
  if (!(options.moving_plan.plan_weight >= 0)) in.fail("bestfit.plan_weight", "must be >= 0", "give mu of the plan term (1)");
  auto whole_or = [&](const char* key, int fallback, int lo, int hi) {
    return block.contains(key) ? in.whole(block[key], std::string("bestfit.") + key, lo, hi) : fallback;
  };
  options.max_iterations = whole_or("max_iterations", options.max_iterations, 0, 10000000);
  options.active_set.gauss_newton_polish =
      whole_or("gauss_newton_polish", options.active_set.gauss_newton_polish, 0, 1000000);
  options.active_set.polish_cycles = whole_or("polish_cycles", options.active_set.polish_cycles, 0, 1000);
  options.active_set.release_every = whole_or("release_every", options.active_set.release_every, 0, 10000000);
  options.active_set.lbfgs_memory = whole_or("lbfgs_memory", options.active_set.lbfgs_memory, 1, 1000);
  options.active_set.max_bends_per_step =
      whole_or("max_bends_per_step", options.active_set.max_bends_per_step, 0, 1000000);
  options.max_hausdorff_normalized = number_or("max_hausdorff_normalized", 0.0);
  options.max_relative_residual = number_or("max_relative_residual", options.max_relative_residual);
  if (!(options.max_relative_residual > 0) || options.max_relative_residual >= 1)
    in.fail("bestfit.max_relative_residual", "must be in (0, 1)", "give a fraction of the load, e.g. 1e-6");
  options.stop.window = whole_or("stop_window", options.stop.window, 0, 10000000);
  options.stop.relative_gain = number_or("stop_gain", options.stop.relative_gain);
  options.stop.hausdorff_every = whole_or("stop_hausdorff_every", options.stop.hausdorff_every, 0, 10000000);
  options.stop.hausdorff_gain = number_or("stop_hausdorff_gain", options.stop.hausdorff_gain);
  if (!(options.stop.relative_gain >= 0) || !(options.stop.hausdorff_gain >= 0))
    in.fail("bestfit.stop_gain", "and stop_hausdorff_gain must be >= 0", "give a fraction, e.g. 1e-3");
  options.stop.runaway_factor = number_or("stop_runaway_factor", options.stop.runaway_factor);
  if (!(options.stop.runaway_factor == 0 || options.stop.runaway_factor >= 1))
    in.fail("bestfit.stop_runaway_factor", "must be 0 (no such test) or >= 1", "give a factor, e.g. 10");
  options.ceres.rounds = whole_or("ceres_rounds", options.ceres.rounds, 1, 1000);
  options.ceres.initial_barrier = number_or("ceres_initial_barrier", options.ceres.initial_barrier);
  options.ceres.barrier_reduction = number_or("ceres_barrier_reduction", options.ceres.barrier_reduction);
  options.ceres.start_fraction = number_or("ceres_start_fraction", options.ceres.start_fraction);
  options.ceres.lbfgs_rank = whole_or("ceres_lbfgs_rank", options.ceres.lbfgs_rank, 1, 1000);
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
  if (block.contains("allow_approximate"))
    options.allow_approximate = in.boolean(block["allow_approximate"], "bestfit.allow_approximate");
  if (block.contains("release_all_at_stall"))
    options.active_set.release_all_at_stall =
        in.boolean(block["release_all_at_stall"], "bestfit.release_all_at_stall");
  if (block.contains("follow_loads"))
    options.moving_plan.follow_loads = in.boolean(block["follow_loads"], "bestfit.follow_loads");
  if (block.contains("hold_supports"))
    options.reciprocal.hold_supports = in.boolean(block["hold_supports"], "bestfit.hold_supports");
  auto text_or = [&](const char* key, const char* fallback, const char* choices) {
    return block.contains(key) ? in.text(block[key], std::string("bestfit.") + key, choices) : std::string(fallback);
  };
  const std::string method = text_or("method", "auto", descent_method_choices());
  const std::string measure = text_or("measure", "surface", "\"surface\", \"plan\"");
  const std::string area = text_or("area", "voronoi", "\"voronoi\", \"barycentric\"");
  const std::optional<DescentMethod> method_read = parse_descent_method(method);
  if (!overrides.method && !method_read)
    in.fail("bestfit.method",
            "must be \"auto\", \"gauss-newton\", \"lbfgs\", \"ceres\", \"gradient-descent\" or \"moving-plan\"",
            "pick one");
  if (!overrides.measure && measure != "surface" && measure != "plan")
    in.fail("bestfit.measure", "must be \"surface\" or \"plan\"", "pick one");
  if (area != "voronoi" && area != "barycentric") in.fail("bestfit.area", "must be \"voronoi\" or \"barycentric\"", "pick one");
  options.method = overrides.method ? *overrides.method : *method_read;
  options.area_measure = overrides.measure ? *overrides.measure
                         : measure == "plan" ? AreaMeasure::Plan
                                             : AreaMeasure::Surface;
  options.area_kind = area == "voronoi" ? DualArea::Voronoi : DualArea::Barycentric;
  if (overrides.max_iterations) options.max_iterations = *overrides.max_iterations;
  if (overrides.max_hausdorff_normalized) options.max_hausdorff_normalized = *overrides.max_hausdorff_normalized;
  if (overrides.hausdorff_divisions) options.hausdorff_divisions = *overrides.hausdorff_divisions;
  if (overrides.allow_approximate) options.allow_approximate = *overrides.allow_approximate;
  options.progress = overrides.progress;
  options.last_pass_admits = overrides.last_pass_admits;
  return options;
}

}  // namespace voussoir
