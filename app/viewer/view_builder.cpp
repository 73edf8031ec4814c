#include "app/viewer/view_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "app/viewer/block_view.h"
#include "app/viewer/surface_guides.h"
#include "core/input_error.h"

namespace voussoir::viewer {
namespace {

const glm::vec4 kStone{0.86f, 0.82f, 0.74f, 1.0f};
const glm::vec4 kSupport{0.84f, 0.19f, 0.15f, 1.0f};
const glm::vec4 kGhost{0.35f, 0.55f, 0.95f, 0.28f};
const glm::vec4 kTarget{0.55f, 0.68f, 0.92f, 1.0f};
const glm::vec4 kDomain{0.25f, 0.25f, 0.28f, 1.0f};
const glm::vec4 kPowerEdge{0.45f, 0.45f, 0.48f, 1.0f};
const glm::vec4 kCircle{0.93f, 0.55f, 0.12f, 0.9f};
const glm::vec4 kField{0.30f, 0.62f, 0.80f, 0.75f};
const glm::vec4 kPositiveSingularity{0.85f, 0.15f, 0.15f, 1.0f};
const glm::vec4 kNegativeSingularity{0.15f, 0.35f, 0.85f, 1.0f};
const glm::vec4 kVertex{0.15f, 0.15f, 0.17f, 1.0f};
const glm::vec4 kHighlight{1.0f, 0.12f, 0.55f, 1.0f};
const glm::vec4 kHidden{0.45f, 0.10f, 0.80f, 1.0f};

glm::vec3 to_vec3(const Eigen::MatrixX3d& v, int i) { return {float(v(i, 0)), float(v(i, 1)), float(v(i, 2))}; }
glm::vec3 plan_point(const Eigen::MatrixX3d& v, int i) { return {float(v(i, 0)), float(v(i, 1)), 0.f}; }

std::vector<glm::vec3> points_2d(const Eigen::MatrixX2d& points) {
  std::vector<glm::vec3> out(points.rows());
  for (int i = 0; i < points.rows(); ++i) out[i] = {float(points(i, 0)), float(points(i, 1)), 0.f};
  return out;
}

std::vector<glm::uvec3> triangles_of(const SceneGeometry& geometry) {
  std::vector<glm::uvec3> triangles(geometry.triangles.rows());
  for (int t = 0; t < geometry.triangles.rows(); ++t)
    triangles[t] = {unsigned(geometry.triangles(t, 0)), unsigned(geometry.triangles(t, 1)),
                    unsigned(geometry.triangles(t, 2))};
  return triangles;
}

std::vector<glm::ivec2> edges_of(const Eigen::MatrixX2i& edges, std::vector<int>* kept = nullptr) {
  std::vector<glm::ivec2> out;
  for (int e = 0; e < edges.rows(); ++e) {
    if (edges(e, 0) < 0 || edges(e, 1) < 0) continue;
    out.push_back({edges(e, 0), edges(e, 1)});
    if (kept) kept->push_back(e);
  }
  return out;
}

void bounds_of(const std::vector<glm::vec3>& points, ViewContents& view, bool extend) {
  for (const glm::vec3& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    if (!extend) { view.lo = view.hi = p; extend = true; continue; }
    view.lo = glm::min(view.lo, p);
    view.hi = glm::max(view.hi, p);
  }
}

float mean_edge_length(const CurveNetwork& network) {
  double sum = 0;
  int count = 0;
  for (const auto& e : network.edges) {
    const float length = glm::length(network.nodes[e.x] - network.nodes[e.y]);
    if (std::isfinite(length)) { sum += length; ++count; }
  }
  return count ? float(sum / count) : 0.f;
}

// Colour and width of every edge by its force density, computed once per
// build and shared by the networks that show the edges or their duals.
struct EdgeStyle {
  std::vector<glm::vec4> colors;  // #E
  std::vector<float> widths;      // #E
};

glm::vec4 to_vec4(const std::array<float, 4>& c) { return {c[0], c[1], c[2], c[3]}; }

// Widths follow the colour scale, so the widest edges are the top colour.
EdgeStyle style_edges(const SceneGeometry& geometry, const Eigen::VectorXd& values, const ColorMapping& mapping,
                     float max_width, float scale) {
  EdgeStyle style;
  style.colors.resize(geometry.num_edges());
  style.widths.resize(geometry.num_edges());
  for (int e = 0; e < geometry.num_edges(); ++e) {
    const double t = mapping.normalise(values[e]);
    style.colors[e] = geometry.has_force_densities ? to_vec4(mapped_color(mapping, values[e])) : kDomain;
    style.widths[e] = scale * (geometry.has_force_densities ? 1.0f + (max_width - 1.0f) * float(t) : 1.5f);
  }
  return style;
}

// Every force-density view (surface, form, force) carries the same legend.
void set_edge_legend(const SceneGeometry& geometry, const ColorOptions& options, const ColorMapping& mapping,
                     ViewContents& view) {
  if (!geometry.has_force_densities || view.empty()) return;
  view.legend_label = color_quantity_legend(options.quantity, mapping.scale);
  view.legend = mapping;
}

void color_edges(const EdgeStyle& style, const std::vector<int>& edge_ids, CurveNetwork& network) {
  std::vector<glm::vec4> colors(edge_ids.size());
  std::vector<float> widths(edge_ids.size());
  for (size_t k = 0; k < edge_ids.size(); ++k) {
    colors[k] = style.colors[edge_ids[k]];
    widths[k] = style.widths[edge_ids[k]];
  }
  network.add_edge_color_quantity(std::move(colors)).add_edge_width_quantity(std::move(widths));
  network.source_edges = edge_ids;
}

// The direction field as small crosses (or dashes for a line field), at
// most one per cell of a grid of about 40 cells across, so that thousands of
// samples of the dense plan mesh read as a field and not as a grey blur.
void register_direction_field(const SceneGeometry& geometry, float pixel_scale, ViewContents& form) {
  const Eigen::Index count = geometry.field_points.rows();
  if (count == 0 || geometry.field_angles.size() != count) return;
  const Eigen::Vector2d lo = geometry.field_points.colwise().minCoeff().transpose();
  const Eigen::Vector2d hi = geometry.field_points.colwise().maxCoeff().transpose();
  const double cell = std::max((hi - lo).maxCoeff(), 1e-300) / 28.0;
  const int columns = static_cast<int>((hi.x() - lo.x()) / cell) + 1;
  std::vector<char> taken(static_cast<size_t>(columns) * (static_cast<int>((hi.y() - lo.y()) / cell) + 1), 0);
  const int arms = std::max(1, geometry.field_symmetry / 2);
  std::vector<glm::vec3> nodes;
  std::vector<glm::ivec2> segments;
  for (Eigen::Index k = 0; k < count; ++k) {
    const Eigen::Vector2d p = geometry.field_points.row(k).transpose();
    const size_t slot = static_cast<size_t>((p.y() - lo.y()) / cell) * columns + static_cast<size_t>((p.x() - lo.x()) / cell);
    if (slot >= taken.size() || taken[slot]) continue;
    taken[slot] = 1;
    for (int arm = 0; arm < arms; ++arm) {
      const double angle = geometry.field_angles(k) + arm * 2 * 3.14159265358979323846 / geometry.field_symmetry;
      const Eigen::Vector2d half = 0.35 * cell * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const int first = static_cast<int>(nodes.size());
      nodes.push_back({float(p.x() - half.x()), float(p.y() - half.y()), 0.f});
      nodes.push_back({float(p.x() + half.x()), float(p.y() + half.y()), 0.f});
      segments.push_back({first, first + 1});
    }
  }
  form.register_curve_network("direction field", std::move(nodes), std::move(segments))
      .set_uniform(kField, 1.0f * pixel_scale);
  std::vector<glm::vec3> positive, negative;
  for (Eigen::Index k = 0; k < geometry.singular_points.rows(); ++k)
    (geometry.singular_indices(k) > 0 ? positive : negative)
        .push_back({float(geometry.singular_points(k, 0)), float(geometry.singular_points(k, 1)), 0.f});
  form.register_circle_set("singularities (+)", std::move(positive), 4.5f * pixel_scale, 0.0f)
      .set_uniform_color(kPositiveSingularity);
  form.register_circle_set("singularities (-)", std::move(negative), 4.5f * pixel_scale, 0.0f)
      .set_uniform_color(kNegativeSingularity);
}

// The command that fits this scene, with its file's name when known.
std::string bestfit_command(const SceneGeometry& geometry) {
  const std::filesystem::path source(geometry.source.empty() ? "SCENE.json" : geometry.source);
  return "voussoir bestfit " + source.filename().string() + " -o " + source.stem().string() + "_fit.json";
}

// An unsolved best-fit input (no vertices yet): the target surface H over
// the diagram best-fit starts from, the domain's boundary and the supports,
// each view saying what to run.
void register_bestfit_preview(const SceneGeometry& geometry, float px, std::vector<ViewContents>& views) {
  const BestFitPreview& preview = *geometry.bestfit_preview;
  const Eigen::MatrixX2d& plan = preview.start.plan;
  const std::string advice =
      "Not fitted yet: press Run best-fit in the Pipeline panel,\nor run " + bestfit_command(geometry);
  std::vector<glm::vec3> target(plan.rows()), flat(plan.rows());
  for (Eigen::Index i = 0; i < plan.rows(); ++i) {
    target[i] = {float(plan(i, 0)), float(plan(i, 1)), float(preview.target_heights[i])};
    flat[i] = {float(plan(i, 0)), float(plan(i, 1)), 0.f};
  }
  std::vector<glm::uvec3> triangles;
  for (const auto& face : preview.start.faces)
    for (size_t k = 1; k + 1 < face.size(); ++k)
      triangles.push_back({unsigned(face[0]), unsigned(face[k]), unsigned(face[k + 1])});
  std::vector<glm::vec3> supports_3d, supports_plan;
  for (int v : preview.start.supports) {
    supports_3d.push_back(target[v]);
    supports_plan.push_back(flat[v]);
  }
  std::vector<glm::ivec2> boundary;
  for (const auto& loop : preview.start.boundary_loops)
    for (size_t k = 0; k < loop.size(); ++k) boundary.push_back({loop[k], loop[(k + 1) % loop.size()]});

  for (int v : {kSurfaceView, kFormView}) {  // what the scene itself registered is empty
    const ViewKind kind = views[v].kind;
    views[v] = ViewContents();
    views[v].kind = kind;
  }
  ViewContents& surface = views[kSurfaceView];
  surface.title = "Target surface (to fit)";
  surface.note = advice;
  bounds_of(target, surface, false);
  surface.register_surface_mesh("target surface", target, std::move(triangles)).set_uniform_color(kTarget);
  surface.register_circle_set("supports", std::move(supports_3d), 5.0f * px, 0.0f).set_uniform_color(kSupport);

  ViewContents& form = views[kFormView];
  form.title = "Plan domain and supports";
  bounds_of(flat, form, false);
  form.register_curve_network("domain boundary", flat, std::move(boundary)).set_uniform(kDomain, 1.5f * px);
  form.register_circle_set("form supports", std::move(supports_plan), 5.0f * px, 0.0f).set_uniform_color(kSupport);

  views[kForceView].empty_message = "No force diagram yet: it comes with the fit.\n" + advice;
}

// What an empty 3D or form view says.
std::string no_vertices_message(const SceneGeometry& geometry) {
  if (!geometry.bestfit_preview_error.empty())
    return "The scene's \"bestfit\" block cannot be read:\n" + geometry.bestfit_preview_error;
  return "Nothing to show: the scene has no vertices.\nOpen a form diagram (docs/scene-format.md) or a\nbest-fit "
         "input with a \"bestfit\" block (docs/bestfit.md).";
}

// Rings around the hidden vertices (empty power cells), in plan or on the surface.
void register_hidden_vertices(const SceneGeometry& geometry, bool plan, float pixel_scale, const std::string& name,
                              ViewContents& view) {
  if (geometry.hidden_vertices.empty()) return;
  std::vector<glm::vec3> centers;
  for (int v : geometry.hidden_vertices) centers.push_back(plan ? plan_point(geometry.vertices, v) : to_vec3(geometry.vertices, v));
  view.register_circle_set(name, std::move(centers), 7.0f * pixel_scale, 2.0f * pixel_scale)
      .set_uniform_color(kHidden);
}

std::vector<glm::vec3> supports_of(const SceneGeometry& geometry, bool plan) {
  std::vector<glm::vec3> out;
  for (int i = 0; i < geometry.num_vertices(); ++i)
    if (geometry.supported[i]) out.push_back(plan ? plan_point(geometry.vertices, i) : to_vec3(geometry.vertices, i));
  return out;
}
}  // namespace

Eigen::VectorXd edge_color_values(const SceneGeometry& geometry, ColorQuantity quantity) {
  Eigen::VectorXd values = geometry.force_densities;
  if (quantity == ColorQuantity::ForceDensity) return values;
  const int columns = quantity == ColorQuantity::HorizontalForce ? 2 : 3;
  for (int e = 0; e < geometry.num_edges(); ++e) {
    const int i = geometry.edges(e, 0), j = geometry.edges(e, 1);
    if (i < 0 || j < 0) continue;
    values[e] *= (geometry.vertices.row(j).head(columns) - geometry.vertices.row(i).head(columns)).norm();
  }
  return values;
}

Eigen::VectorXd vertex_mean_of_edges(const SceneGeometry& geometry, const Eigen::VectorXd& values) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(geometry.num_vertices()), count = sum;
  for (int e = 0; e < geometry.num_edges(); ++e)
    for (int k = 0; k < 2; ++k) {
      sum[geometry.edges(e, k)] += values[e];
      count[geometry.edges(e, k)] += 1;
    }
  return sum.cwiseQuotient(count.cwiseMax(1.0));
}

ColorMapping edge_color_mapping(const SceneGeometry& geometry, const ColorOptions& options) {
  const Eigen::VectorXd values = edge_color_values(geometry, options.quantity);
  try {
    return make_color_mapping(values, options.scale, options.range);
  } catch (const std::invalid_argument& error) {
    ColorMapping mapping = make_color_mapping(values, options.scale);
    mapping.note = std::string(error.what()) + ": the data's range is shown";
    return mapping;
  }
}

namespace {

// What the surface, form and force views share: the vertices in 3D and in
// plan, the edges and their colouring.
struct EdgeDrawing {
  std::vector<glm::vec3> positions, plan;
  std::vector<int> edge_ids;
  std::vector<glm::ivec2> edges;
  Eigen::VectorXd color_values;
  ColorMapping mapping;
  EdgeStyle edge_style;
  float px = 1;
};

EdgeDrawing edge_drawing(const SceneGeometry& geometry, const DisplayOptions& options) {
  EdgeDrawing d;
  const int n = geometry.num_vertices();
  d.px = options.pixel_scale;
  d.positions.resize(n);
  d.plan.resize(n);
  for (int i = 0; i < n; ++i) {
    d.positions[i] = to_vec3(geometry.vertices, i);
    d.plan[i] = plan_point(geometry.vertices, i);
  }
  d.edges = edges_of(geometry.edges, &d.edge_ids);
  d.color_values = edge_color_values(geometry, options.colors.quantity);
  d.mapping = edge_color_mapping(geometry, options.colors);
  d.edge_style = style_edges(geometry, d.color_values, d.mapping, options.max_edge_width, options.pixel_scale);
  return d;
}

void build_surface_view(const SceneGeometry& geometry, const DisplayOptions& options, const EdgeDrawing& d,
                        ViewContents& surface) {
  const int n = geometry.num_vertices();
  surface.kind = ViewKind::Surface3D;
  surface.title = "3D surface";
  bounds_of(d.positions, surface, false);
  if (geometry.triangles.rows() > 0) {
    SurfaceMesh& mesh = surface.register_surface_mesh("surface", d.positions, triangles_of(geometry));
    if (options.surface_colored_by_force_density && geometry.has_force_densities) {
      const Eigen::VectorXd mean = vertex_mean_of_edges(geometry, d.color_values);
      std::vector<glm::vec4> colors(n);
      for (int i = 0; i < n; ++i) colors[i] = to_vec4(mapped_color(d.mapping, mean[i]));
      mesh.add_vertex_color_quantity(std::move(colors));
    } else {
      mesh.set_uniform_color(kStone);
    }
  }
  if (options.show_target_ghost && geometry.target_heights.size() == n && geometry.triangles.rows() > 0) {
    std::vector<glm::vec3> target(n);
    for (int i = 0; i < n; ++i) target[i] = {d.plan[i].x, d.plan[i].y, float(geometry.target_heights[i])};
    bounds_of(target, surface, true);
    SurfaceMesh& ghost = surface.register_surface_mesh("target surface", std::move(target), triangles_of(geometry));
    ghost.set_uniform_color(kGhost);
    ghost.depth_write = false;
  }
  if (!d.edges.empty()) {
    CurveNetwork& network = surface.register_curve_network("thrust network", d.positions, d.edges);
    color_edges(d.edge_style, d.edge_ids, network);
  }
  surface.register_circle_set("supports", supports_of(geometry, false), 5.0f * d.px, 0.0f).set_uniform_color(kSupport);
  register_hidden_vertices(geometry, false, d.px, "hidden vertices", surface);
  if (n == 0) surface.empty_message = no_vertices_message(geometry);
}

// A power diagram integrated from a force diagram, scaled and moved onto the
// plan: scaling the stress potential by s and adding a linear function to it
// maps its power diagram by the same similarity (Liu et al. 2013 Eq. 9: a
// power vertex is the gradient of the potential on its face), so what is drawn
// is the power diagram of the same thrust network at another horizontal scale,
// fitted into the plan's bounding box (the force diagram is often several
// times larger than the plan). Returns s (1, unmoved, for a point).
double power_diagram_onto_plan(const Eigen::MatrixX2d& power_vertices, const Eigen::MatrixX2d& plan,
                               std::vector<glm::vec3>& positions) {
  positions = points_2d(power_vertices);
  Eigen::Array2d lo = Eigen::Array2d::Constant(HUGE_VAL), hi = -lo;
  for (int i = 0; i < power_vertices.rows(); ++i)
    if (power_vertices.row(i).allFinite()) {
      lo = lo.min(power_vertices.row(i).transpose().array());
      hi = hi.max(power_vertices.row(i).transpose().array());
    }
  if (plan.rows() == 0 || !(hi > lo).all()) return 1.0;
  const Eigen::Array2d plan_lo = plan.colwise().minCoeff().transpose().array();
  const Eigen::Array2d plan_hi = plan.colwise().maxCoeff().transpose().array();
  const double scale = ((plan_hi - plan_lo) / (hi - lo)).minCoeff();
  if (!(scale > 0) || !std::isfinite(scale)) return 1.0;
  const Eigen::Array2d shift = 0.5 * (plan_lo + plan_hi) - scale * 0.5 * (lo + hi);
  for (int i = 0; i < power_vertices.rows(); ++i)
    positions[i] = {float(scale * power_vertices(i, 0) + shift[0]), float(scale * power_vertices(i, 1) + shift[1]), 0.f};
  return scale;
}

// The form diagram with the power diagram and power circles.
void build_form_view(const SceneGeometry& geometry, const DisplayOptions& options, const EdgeDrawing& d,
                     ViewContents& form) {
  const int n = geometry.num_vertices();
  const float px = d.px;
  form.kind = ViewKind::Form;
  const bool has_power_diagram = geometry.power_vertices.rows() > 0 && geometry.power_edges.rows() > 0;
  form.title = geometry.has_weights() || has_power_diagram ? "Form + power diagram" : "Form diagram";
  bounds_of(d.plan, form, false);
  std::vector<glm::vec3> power_positions;
  if (geometry.power_from_force_diagram) {
    const double scale = power_diagram_onto_plan(geometry.power_vertices, geometry.vertices.leftCols(2), power_positions);
    char shown[64];
    std::snprintf(shown, sizeof shown, " (from the force diagram, x%.3g onto the plan)", scale);
    form.title += shown;
  } else {
    power_positions = points_2d(geometry.power_vertices);
  }
  if (has_power_diagram && options.show_power_diagram) {
    std::vector<glm::ivec2> power_edges = edges_of(geometry.power_edges);
    CurveNetwork& power = form.register_curve_network("power diagram", std::move(power_positions),
                                                      std::move(power_edges));
    power.set_uniform(kPowerEdge, 1.0f * px);
    // Where form edges are a few pixels long the cells overlap the form diagram
    // into grey; zooming in shows them again.
    power.hide_below_edge_pixels = 6;
  }
  if (options.show_field) register_direction_field(geometry, px, form);
  if (!d.edges.empty()) {
    CurveNetwork& network = form.register_curve_network("form diagram", d.plan, d.edges);
    color_edges(d.edge_style, d.edge_ids, network);
  }
  if (geometry.has_weights() && options.show_power_circles) {
    std::vector<float> radii(n);
    for (int i = 0; i < n; ++i) radii[i] = float(std::sqrt(std::max(0.0, geometry.weights[i])));
    CircleSet& circles = form.register_circle_set("power circles", d.plan, 0.0f, 1.5f * px);
    circles.add_radius_quantity(std::move(radii)).set_uniform_color(kCircle);
    circles.hide_below_edge_pixels = 5;
  }
  if (options.show_vertices) {
    CircleSet& dots = form.register_circle_set("vertices", d.plan, 2.0f * px, 0.0f);
    dots.set_uniform_color(kVertex);
    dots.hide_below_edge_pixels = 8;
  }
  form.register_circle_set("form supports", supports_of(geometry, true), 5.0f * px, 0.0f).set_uniform_color(kSupport);
  register_hidden_vertices(geometry, true, px, "form hidden vertices", form);
  if (n == 0) form.empty_message = no_vertices_message(geometry);
}

// The reciprocal (force) diagram, or why there is none.
void build_force_view(const SceneGeometry& geometry, const DisplayOptions& options, const EdgeDrawing& d,
                      ViewContents& force) {
  const int n = geometry.num_vertices();
  force.kind = ViewKind::Force;
  force.title = "Force diagram";
  if (geometry.has_force_diagram()) {
    if (geometry.force_diagram_source == ForceDiagramSource::PowerDiagram) force.title += " (power diagram rotated 90 deg)";
    else if (geometry.force_diagram_source == ForceDiagramSource::Reciprocal) force.title += " (reciprocal of q)";
    std::vector<int> dual_ids;
    const std::vector<glm::ivec2> dual_edges = edges_of(geometry.force_edges, &dual_ids);
    const std::vector<glm::vec3> nodes = points_2d(geometry.force_vertices);
    bounds_of(nodes, force, false);
    CurveNetwork& network = force.register_curve_network("force diagram", nodes, dual_edges);
    color_edges(d.edge_style, dual_ids, network);
    force.typical_edge_length = mean_edge_length(network);
    if (options.show_vertices && nodes.size() <= 20000)
    {
      CircleSet& dots = force.register_circle_set("dual vertices", nodes, 1.5f * d.px, 0.0f);
      dots.set_uniform_color(kVertex);
      dots.hide_below_edge_pixels = 8;
    }
  } else {
    force.empty_message = n == 0 ? no_vertices_message(geometry)
                          : !geometry.force_diagram_absent.empty()
                              ? "No force diagram: " + geometry.force_diagram_absent +
                                    ".\nvoussoir horizontal finds a plan that has one."
                              : "No force diagram: the scene has neither power weights\nnor a \"force_diagram\". "
                                "voussoir from-weights and\nvoussoir bestfit write one.";
  }
}

}  // namespace

std::vector<ViewContents> build_views(const SceneGeometry& geometry, const DisplayOptions& options) {
  std::vector<ViewContents> views(kNumViews);
  const EdgeDrawing drawing = edge_drawing(geometry, options);
  build_surface_view(geometry, options, drawing, views[kSurfaceView]);
  build_form_view(geometry, options, drawing, views[kFormView]);
  for (auto& view : views)
    for (const auto& network : view.networks)
      if (network.name == "thrust network" || network.name == "form diagram" || network.name == "force diagram")
        view.typical_edge_length = mean_edge_length(network);
  build_force_view(geometry, options, drawing, views[kForceView]);
  if (geometry.num_vertices() == 0 && geometry.bestfit_preview) register_bestfit_preview(geometry, drawing.px, views);
  for (int v : {kSurfaceView, kFormView, kForceView}) set_edge_legend(geometry, options.colors, drawing.mapping, views[v]);
  add_surface_guides(geometry, options, views[kSurfaceView]);
  build_blocks_view(geometry, options, views[kBlocksView]);
  return views;
}

std::vector<EmptyView> empty_views(const SceneGeometry& geometry, const std::vector<ViewKind>& kinds) {
  DisplayOptions options;
  options.show_vertices = false;
  const std::vector<ViewContents> views = build_views(geometry, options);
  std::vector<EmptyView> empty;
  for (ViewKind kind : kinds) {
    const auto view = std::find_if(views.begin(), views.end(), [&](const ViewContents& v) { return v.kind == kind; });
    if (view == views.end() || !view->empty()) continue;
    std::string advice = view->empty_message;
    std::replace(advice.begin(), advice.end(), '\n', ' ');
    empty.push_back({kind, view->title, advice});
  }
  return empty;
}

std::vector<EmptyView> require_something_to_draw(const SceneGeometry& geometry, const std::vector<ViewKind>& kinds,
                                                 const std::string& element) {
  std::vector<EmptyView> empty = empty_views(geometry, kinds);
  if (!kinds.empty() && empty.size() == kinds.size())
    throw InputError(geometry.source.empty() ? "scene" : geometry.source, element, "nothing to draw",
                     empty.front().advice);
  return empty;
}

std::vector<ViewContents> build_hover_overlays(const SceneGeometry& geometry, const Hover& hover,
                                               const DisplayOptions& options) {
  std::vector<ViewContents> overlays(kNumViews);
  overlays[kSurfaceView].kind = ViewKind::Surface3D;
  overlays[kForceView].kind = ViewKind::Force;
  overlays[kBlocksView].kind = ViewKind::Blocks;
  if (hover.kind == Hover::None || hover.index < 0) return overlays;
  if (hover.kind == Hover::Block) {
    add_block_hover(geometry, hover.index, options, overlays);
    for (auto& overlay : overlays)
      for (auto& mesh : overlay.meshes) mesh.depth_write = false;
    return overlays;
  }
  const int n = geometry.num_vertices();
  std::vector<glm::vec3> positions(n), plan(n);
  for (int i = 0; i < n; ++i) {
    positions[i] = to_vec3(geometry.vertices, i);
    plan[i] = plan_point(geometry.vertices, i);
  }
  const std::vector<glm::vec3> force_nodes = points_2d(geometry.force_vertices);
  auto dual_edge_of = [&](int e, std::vector<glm::ivec2>& out) {
    if (geometry.has_force_diagram() && e < geometry.force_edges.rows() && geometry.force_edges(e, 0) >= 0)
      out.push_back({geometry.force_edges(e, 0), geometry.force_edges(e, 1)});
  };
  if (hover.kind == Hover::Edge && hover.index < geometry.num_edges()) {
    const glm::ivec2 edge{geometry.edges(hover.index, 0), geometry.edges(hover.index, 1)};
    overlays[kSurfaceView].register_curve_network("hover", positions, {edge}).set_uniform(kHighlight, 6.0f);
    overlays[kFormView].register_curve_network("hover", plan, {edge}).set_uniform(kHighlight, 6.0f);
    std::vector<glm::ivec2> dual;
    dual_edge_of(hover.index, dual);
    if (!dual.empty()) overlays[kForceView].register_curve_network("hover", force_nodes, dual).set_uniform(kHighlight, 6.0f);
  } else if (hover.kind == Hover::Vertex && hover.index < n) {
    overlays[kSurfaceView].register_circle_set("hover", {positions[hover.index]}, 7.0f, 0.0f).set_uniform_color(kHighlight);
    overlays[kFormView].register_circle_set("hover", {plan[hover.index]}, 7.0f, 0.0f).set_uniform_color(kHighlight);
    std::vector<glm::ivec2> cell;  // the dual cell: duals of the incident edges
    for (int e = 0; e < geometry.num_edges(); ++e)
      if (geometry.edges(e, 0) == hover.index || geometry.edges(e, 1) == hover.index) dual_edge_of(e, cell);
    if (!cell.empty()) overlays[kForceView].register_curve_network("hover", force_nodes, cell).set_uniform(kHighlight, 4.0f);
  } else if (hover.kind == Hover::Face && hover.index < geometry.num_faces()) {
    std::vector<glm::uvec3> triangles;
    for (int t = 0; t < geometry.triangles.rows(); ++t)
      if (geometry.triangle_face[t] == hover.index)
        triangles.push_back({unsigned(geometry.triangles(t, 0)), unsigned(geometry.triangles(t, 1)),
                             unsigned(geometry.triangles(t, 2))});
    glm::vec4 fill = kHighlight;
    fill.a = 0.55f;
    overlays[kSurfaceView].register_surface_mesh("hover", positions, triangles).set_uniform_color(fill).shaded = false;
    overlays[kFormView].register_surface_mesh("hover", plan, triangles).set_uniform_color(fill).shaded = false;
    if (geometry.has_force_diagram() && hover.index < geometry.force_vertices.rows())
      overlays[kForceView].register_circle_set("hover", {force_nodes[hover.index]}, 6.0f, 0.0f).set_uniform_color(kHighlight);
  }
  for (auto& overlay : overlays)
    for (auto& mesh : overlay.meshes) mesh.depth_write = false;
  return overlays;
}

}  // namespace voussoir::viewer
