#include "app/viewer/surface_guides.h"

#include <algorithm>
#include <cmath>

#include "app/viewer/view_guides.h"

namespace voussoir::viewer {
namespace {

// Two shades darker than the 3D view's background: seen, not in the way.
const glm::vec4 kGrid{0.78f, 0.79f, 0.81f, 1.0f};
// Loads orange, reactions green: apart from the supports' red and from viridis.
const glm::vec4 kLoad{0.90f, 0.50f, 0.08f, 1.0f}, kReaction{0.10f, 0.55f, 0.38f, 1.0f};

glm::vec3 to_glm(const Eigen::Vector3d& p) { return {float(p.x()), float(p.y()), float(p.z())}; }

void register_ground_grid(const GroundGrid& grid, ViewContents& view) {
  std::vector<glm::vec3> nodes;
  std::vector<glm::ivec2> lines;
  auto line = [&](Eigen::Vector3d a, Eigen::Vector3d b) {
    nodes.push_back(to_glm(a));
    nodes.push_back(to_glm(b));
    lines.push_back({int(nodes.size()) - 2, int(nodes.size()) - 1});
  };
  for (int i = 0; i <= grid.cells_x; ++i) {
    const double x = grid.lo.x() + i * grid.spacing;
    line({x, grid.lo.y(), grid.z}, {x, grid.hi.y(), grid.z});
  }
  for (int j = 0; j <= grid.cells_y; ++j) {
    const double y = grid.lo.y() + j * grid.spacing;
    line({grid.lo.x(), y, grid.z}, {grid.hi.x(), y, grid.z});
  }
  view.register_curve_network("ground grid", std::move(nodes), std::move(lines)).set_uniform(kGrid, 1.0f);
}

// The bar with a tick at each end and at every grid line it covers.
void register_scale_bar(const ScaleBar& bar, const GroundGrid& grid, float px, ViewContents& view) {
  std::vector<glm::vec3> nodes{to_glm(bar.start), to_glm(bar.end)};
  std::vector<glm::ivec2> lines{{0, 1}};
  const int ticks = std::max(1, static_cast<int>(std::lround(bar.length / grid.spacing)));
  const double tick = 0.25 * grid.spacing;
  for (int k = 0; k <= ticks; ++k) {
    const Eigen::Vector3d at = bar.start + (bar.end - bar.start) * (double(k) / ticks);
    const double half = k == 0 || k == ticks ? tick : 0.5 * tick;
    nodes.push_back(to_glm(at - Eigen::Vector3d(0, half, 0)));
    nodes.push_back(to_glm(at + Eigen::Vector3d(0, half, 0)));
    lines.push_back({int(nodes.size()) - 2, int(nodes.size()) - 1});
  }
  view.register_curve_network("scale bar", std::move(nodes), std::move(lines)).set_uniform({0.16f, 0.17f, 0.20f, 1.0f}, 3.0f * px);
  // Beside the bar's front end (its lowest point on screen by default), so the bar never crosses it.
  view.labels.push_back({to_glm(bar.end), round_value_text(bar.length) + " (grid " + round_value_text(grid.spacing) + ")"});
}

// Shafts as lines, heads as cones of 8 sides pointing along the arrow.
void register_arrows(const Arrows& arrows, const std::string& name, glm::vec4 color, double head_cap, float px,
                     ViewContents& view) {
  if (arrows.tails.empty()) return;
  std::vector<glm::vec3> shaft_nodes, cone;
  std::vector<glm::ivec2> shafts;
  std::vector<glm::uvec3> triangles;
  const int sides = 8;
  for (size_t k = 0; k < arrows.tails.size(); ++k) {
    const Eigen::Vector3d tail = arrows.tails[k], head = arrows.heads[k];
    const double length = (head - tail).norm();
    const Eigen::Vector3d direction = (head - tail) / length;
    const double h = std::min(0.3 * length, head_cap), r = 0.35 * h;
    const Eigen::Vector3d base = head - h * direction;
    shaft_nodes.push_back(to_glm(tail));
    shaft_nodes.push_back(to_glm(base));
    shafts.push_back({int(shaft_nodes.size()) - 2, int(shaft_nodes.size()) - 1});
    const Eigen::Vector3d helper = std::abs(direction.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d u = direction.cross(helper).normalized(), v = direction.cross(u);
    const unsigned tip = unsigned(cone.size()), centre = tip + 1;
    cone.push_back(to_glm(head));
    cone.push_back(to_glm(base));
    for (int s = 0; s < sides; ++s) {
      const double angle = 2 * 3.14159265358979323846 * s / sides;
      cone.push_back(to_glm(base + r * (std::cos(angle) * u + std::sin(angle) * v)));
    }
    for (int s = 0; s < sides; ++s) {
      const unsigned a = centre + 1 + unsigned(s), b = centre + 1 + unsigned((s + 1) % sides);
      triangles.push_back({tip, a, b});
      triangles.push_back({centre, b, a});
    }
  }
  view.register_curve_network(name, std::move(shaft_nodes), std::move(shafts)).set_uniform(color, 2.0f * px);
  view.register_surface_mesh(name + " heads", std::move(cone), std::move(triangles)).set_uniform_color(color);
}

std::vector<double> row_norms(const Eigen::MatrixX3d& forces) {
  std::vector<double> norms(static_cast<size_t>(forces.rows()));
  for (Eigen::Index i = 0; i < forces.rows(); ++i) norms[static_cast<size_t>(i)] = forces.row(i).norm();
  return norms;
}

// "Loads: an arrow 0.5 long = 0.2 (scene units)".
std::string arrow_note(const std::string& what, const ArrowScale& scale) {
  return what + ": an arrow " + round_value_text(scale.reference_length) + " long = " +
         round_value_text(scale.reference_force) + " (scene units)";
}

void register_forces(const SceneGeometry& geometry, const GuideOptions& guides, double side, double bar_length,
                     float px, ViewContents& view) {
  const double edge = view.typical_edge_length > 0 ? view.typical_edge_length : 0.1 * side;
  const double head_cap = std::min(0.5 * edge, 0.04 * side);
  if (guides.loads && geometry.loads.size() == geometry.num_vertices() && geometry.num_vertices() > 0) {
    Eigen::MatrixX3d forces = Eigen::MatrixX3d::Zero(geometry.num_vertices(), 3);
    forces.col(2) = -geometry.loads;  // positive loads push down
    const ArrowScale scale = arrow_scale(row_norms(forces), 1.5 * edge, bar_length);
    register_arrows(force_arrows(geometry.vertices, forces, scale, true), "loads", kLoad, head_cap, px, view);
    if (scale.length_per_force > 0) view.scale_notes.push_back(arrow_note("Loads", scale));
  }
  if (guides.reactions && geometry.reactions.rows() == geometry.num_vertices() && geometry.num_vertices() > 0) {
    const ArrowScale scale = arrow_scale(row_norms(geometry.reactions), 0.25 * side, bar_length);
    register_arrows(force_arrows(geometry.vertices, geometry.reactions, scale, true), "reactions", kReaction,
                    2 * head_cap, px, view);
    if (scale.length_per_force > 0) view.scale_notes.push_back(arrow_note("Reactions", scale));
  }
}

void register_thickness(const SceneGeometry& geometry, ViewContents& view) {
  const int n = geometry.num_vertices();
  if (geometry.intrados.rows() != n || geometry.extrados.rows() != n || n == 0 || geometry.triangles.rows() == 0) return;
  std::vector<glm::uvec3> triangles(geometry.triangles.rows());
  for (Eigen::Index t = 0; t < geometry.triangles.rows(); ++t)
    triangles[t] = {unsigned(geometry.triangles(t, 0)), unsigned(geometry.triangles(t, 1)), unsigned(geometry.triangles(t, 2))};
  for (const auto& [name, points] : {std::pair<const char*, const Eigen::MatrixX3d*>{"intrados", &geometry.intrados},
                                     std::pair<const char*, const Eigen::MatrixX3d*>{"extrados", &geometry.extrados}}) {
    std::vector<glm::vec3> positions(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) positions[i] = to_glm(points->row(i).transpose());
    SurfaceMesh& mesh = view.register_surface_mesh(name, std::move(positions), triangles);
    mesh.set_uniform_color({0.80f, 0.66f, 0.45f, 0.22f});  // sandstone, translucent
    mesh.depth_write = false;
  }
  const double lo = geometry.thickness.minCoeff(), hi = geometry.thickness.maxCoeff();
  view.title += ", thickness " + round_value_text(lo) + (hi > lo ? "-" + round_value_text(hi) : std::string());
}

}  // namespace

void add_surface_guides(const SceneGeometry& geometry, const DisplayOptions& options, ViewContents& surface) {
  if (surface.empty()) return;
  const GuideOptions& guides = options.guides;
  const float px = options.pixel_scale;
  const Eigen::Vector3d lo(surface.lo.x, surface.lo.y, surface.lo.z), hi(surface.hi.x, surface.hi.y, surface.hi.z);
  const double side = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  const double ground = geometry.num_vertices() > 0 ? ground_height(geometry.vertices, geometry.supported) : lo.z();
  const GroundGrid grid = ground_grid(lo, hi, ground);
  const ScaleBar bar = scale_bar(lo, hi, grid);
  surface.show_axes = guides.axes;
  if (guides.thickness) register_thickness(geometry, surface);
  if (guides.ground_grid) register_ground_grid(grid, surface);
  if (guides.scale_bar) register_scale_bar(bar, grid, px, surface);
  register_forces(geometry, guides, side > 0 ? side : 1.0, bar.length, px, surface);
}

}  // namespace voussoir::viewer
