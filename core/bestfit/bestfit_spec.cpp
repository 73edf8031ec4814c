#include "core/bestfit/bestfit_spec.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "core/input_error.h"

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

PlanDomain read_plan_shape(const json& domain, const Reader& in) {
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
  return refinement;
}

}  // namespace

const json& bestfit_block(const Scene& scene, const std::string& source) {
  if (!scene.extra.contains("bestfit") || !scene.extra["bestfit"].is_object())
    Reader{source}.fail("bestfit", "is missing",
                        "add a \"bestfit\": {\"target\": ..., \"supports\": ...} block (docs/bestfit.md)");
  return scene.extra["bestfit"];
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
    Eigen::Vector4d extent;
    for (int k = 0; k < 4; ++k) extent(k) = in.number(target["extent"][k], "bestfit.target.extent");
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
    for (int k = 0; k < 4; ++k) spec.rectangle(k) = in.number(r[k], "rectangle");
    spec.cells_x = cells[0].get<int>();
    spec.cells_y = cells[1].get<int>();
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

SupportsSpec read_supports_spec(const json& block, const std::string& source) {
  const Reader in{source};
  SupportsSpec spec;
  SupportSelection& selection = spec.selection;
  if (!block.contains("supports")) return spec;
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
    for (size_t k = 0; k < s["points"].size(); ++k) {
      spec.points.push_back(in.point(s["points"][k], "bestfit.supports.points[" + std::to_string(k) + "]"));
      selection.interior_polylines.push_back({spec.points.back()});
    }
  if (s.contains("curves"))
    for (size_t k = 0; k < s["curves"].size(); ++k) {
      spec.curves.push_back(in.polyline(s["curves"][k], "bestfit.supports.curves[" + std::to_string(k) + "]"));
      selection.interior_polylines.push_back(spec.curves.back());
    }
  if (s.contains("indices"))
    for (const auto& index : s["indices"]) selection.indices.push_back(index.get<int>());
  return spec;
}

FormDiagram build_lattice_form_diagram(const DomainSpec& domain, const BowyerWatsonOptions& delaunay,
                                       BowyerWatsonResult* delaunay_counters) {
  if (domain.structured_grid)
    return rectangle_grid(domain.rectangle(0), domain.rectangle(1), domain.rectangle(2), domain.rectangle(3),
                          domain.cells_x, domain.cells_y);
  return triangulate_domain(domain.plan, domain.spacing, domain.refinement, delaunay, delaunay_counters);
}

BestFitOptions read_fit_options(const json& block, const std::string& source, const SceneBestFitOverrides& overrides,
                                std::string& method_name) {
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

  method_name = method;
  return options;
}

}  // namespace voussoir
