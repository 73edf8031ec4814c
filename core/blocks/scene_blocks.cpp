#include "core/blocks/scene_blocks.h"

#include <optional>

#include "core/blocks/block_fields.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "core/blocks/extrude_blocks.h"
#include "core/blocks/quad_surface_mesh.h"
#include "core/blocks/sliding_chains.h"
#include "core/input_error.h"
#include "core/power/power_diagram.h"

namespace voussoir {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

// x rounded down to `digits` significant digits (a bound safe to print).
double round_down(double x, int digits) {
  if (!(x > 0)) return x;
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - (digits - 1));
  return std::floor(x / unit) * unit;
}

void check_solved(const Scene& scene, const std::string& source) {
  const std::string fix = "run `voussoir bestfit`, `voussoir from-weights` or `voussoir equilibrium` first";
  if (scene.faces.empty()) throw InputError(source, "faces", "the scene has no faces, so no surface", fix);
  if (scene.supports.empty()) throw InputError(source, "supports", "the scene has no supports", fix);
  const double spread = scene.vertices.col(2).maxCoeff() - scene.vertices.col(2).minCoeff();
  if (!(spread > 0))
    throw InputError(source, "vertices", "every height z is equal: the scene has no solved surface", fix);
}

// Splits every quad of a plan mesh into k x k, sharing edge points.
PlanPolygonMesh subdivide_quads(const PlanPolygonMesh& coarse, int k) {
  const int nv = static_cast<int>(coarse.points.rows());
  const QuadMeshConnectivity c = quad_mesh_connectivity(coarse.faces, nv);
  std::vector<Eigen::Vector2d> points;
  std::vector<bool> flags = coarse.supported;
  for (int v = 0; v < nv; ++v) points.push_back(coarse.points.row(v).transpose());
  // k - 1 points inside every edge, from its min to its max end.
  std::vector<int> edge_start(c.num_edges());
  for (int e = 0; e < c.num_edges(); ++e) {
    edge_start[e] = static_cast<int>(points.size());
    const int u = c.edges(e, 0), v = c.edges(e, 1);
    const bool on_support = c.is_boundary_edge(e) && coarse.supported[u] && coarse.supported[v];
    for (int t = 1; t < k; ++t) {
      points.push_back(points[u] + (points[v] - points[u]) * t / k);
      flags.push_back(on_support);
    }
  }
  auto on_edge = [&](int e, int from, int t) {  // t-th of k steps from corner `from`
    if (t == 0) return from;
    const int to = c.edges(e, 0) == from ? c.edges(e, 1) : c.edges(e, 0);
    if (t == k) return to;
    return edge_start[e] + (from == c.edges(e, 0) ? t - 1 : k - 1 - t);
  };
  PlanPolygonMesh mesh;
  for (size_t f = 0; f < coarse.faces.size(); ++f) {
    const auto& q = coarse.faces[f];
    const auto& e = c.face_edges[f];  // e[0]: q0-q1, e[1]: q1-q2, e[2]: q2-q3, e[3]: q3-q0
    std::vector<std::vector<int>> grid(k + 1, std::vector<int>(k + 1));
    for (int a = 0; a <= k; ++a) {
      grid[a][0] = on_edge(e[0], q[0], a);
      grid[a][k] = on_edge(e[2], q[3], a);
      grid[0][a] = on_edge(e[3], q[0], a);
      grid[k][a] = on_edge(e[1], q[1], a);
    }
    for (int a = 1; a < k; ++a)
      for (int b = 1; b < k; ++b) {
        const double s = double(a) / k, t = double(b) / k;
        grid[a][b] = static_cast<int>(points.size());
        points.push_back((1 - s) * (1 - t) * points[q[0]] + s * (1 - t) * points[q[1]] + s * t * points[q[2]] +
                         (1 - s) * t * points[q[3]]);
        flags.push_back(false);
      }
    for (int b = 0; b < k; ++b)
      for (int a = 0; a < k; ++a) mesh.faces.push_back({grid[a][b], grid[a + 1][b], grid[a + 1][b + 1], grid[a][b + 1]});
  }
  mesh.points.resize(static_cast<Eigen::Index>(points.size()), 2);
  for (size_t p = 0; p < points.size(); ++p) mesh.points.row(static_cast<Eigen::Index>(p)) = points[p].transpose();
  mesh.supported = flags;
  return mesh;
}

// A quad-dominant plan mesh, split to the block size when one is given.
PlanPolygonMesh at_block_size(PlanPolygonMesh mesh, double block_size, const std::string& what) {
  int quads = 0;
  for (const auto& face : mesh.faces) quads += face.size() == 4;
  const int faces = static_cast<int>(mesh.faces.size());
  if (2 * quads < faces)
    throw InputError("scene", what,
                     "is not quad-dominant (" + std::to_string(quads) + " of " + std::to_string(faces) +
                         " faces are quads)",
                     "give a quad mesh (`quad_mesh` in the scene, or the field-aligned remesher as the job's source)");
  const QuadMeshConnectivity c = quad_mesh_connectivity(mesh.faces, static_cast<int>(mesh.points.rows()));
  int k = 1;
  if (block_size > 0) {
    double length = 0;
    for (int e = 0; e < c.num_edges(); ++e) length += (mesh.points.row(c.edges(e, 0)) - mesh.points.row(c.edges(e, 1))).norm();
    k = std::max(1, static_cast<int>(std::lround(length / c.num_edges() / block_size)));
  }
  if (k == 1) return mesh;
  if (quads != faces)
    throw InputError("scene", what,
                     "--block-size splits quads only, and " + std::to_string(faces - quads) + " faces are not quads",
                     "leave --block-size out to cut blocks at the mesh's own size");
  return subdivide_quads(mesh, k);
}

// F per edge of Q: the plan direction at the edge barycentre, lifted onto
// the tangent plane of S there (vertically projected), unit length.
Eigen::MatrixX3d edge_field_on_surface(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& c,
                                       const PlanDirectionField& field) {
  Eigen::MatrixX3d out(c.num_edges(), 3);
  for (int e = 0; e < c.num_edges(); ++e) {
    const int u = c.edges(e, 0), v = c.edges(e, 1);
    const Eigen::Vector2d centre = 0.5 * (mesh.points.row(u) + mesh.points.row(v)).head<2>().transpose();
    const Eigen::Vector2d d = field(centre);
    if (!d.allFinite() || !(d.norm() > 0))
      throw NumericalFailure("orientation field: no direction at the barycentre (" + number(centre.x()) + ", " +
                             number(centre.y()) + ") of edge " + std::to_string(e) + " of Q");
    const Eigen::Vector3d n = (mesh.normals.row(u) + mesh.normals.row(v)).normalized();
    Eigen::Vector3d lifted(d.x(), d.y(), 0);
    if (std::abs(n.z()) > 1e-6) lifted.z() = -(n.x() * d.x() + n.y() * d.y()) / n.z();
    out.row(e) = lifted.normalized().transpose();
  }
  return out;
}

struct Built {
  BlockAssembly assembly;
  BlockValidation validation;
};

Built build_blocks(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& c, const BlockPattern& pattern,
                   const SceneBlocksOptions& options, double thickness) {
  ExtrudeBlocksOptions extrude;
  extrude.thickness = thickness;
  extrude.density = options.density;
  extrude.pattern_name = to_string(options.pattern);
  Built built;
  built.assembly = extrude_blocks(mesh, c, pattern, extrude);
  built.validation = validate_blocks(built.assembly, shell_volume(mesh, thickness));
  return built;
}

// The largest thickness in (0, failed) whose blocks are geometrically valid.
double largest_valid_thickness(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& c,
                               const BlockPattern& pattern, const SceneBlocksOptions& options, double failed) {
  double good = 0, bad = failed;
  for (int step = 0; step < 40 && bad - good > 1e-3 * failed; ++step) {
    const double mid = 0.5 * (good + bad);
    (build_blocks(mesh, c, pattern, options, mid).validation.geometry_valid ? good : bad) = mid;
  }
  return good;
}


// The figures of a run for report.blocks (docs/scene-format.md).
nlohmann::json blocks_report(const SceneBlocksResult& result, const BlockAssembly& assembly,
                             const SceneBlocksOptions& options) {
  const BlockValidation& v = result.validation;
  int supports = 0;
  for (const auto& block : assembly.blocks) supports += block.support;
  nlohmann::json report = {{"pattern", to_string(options.pattern)},
                           {"quad_faces", result.quad_faces},
                           {"block_size", options.block_size},
                           {"plan_area", result.plan_area},
                           {"quad_mean_edge", result.quad_mean_edge},
                           {"quad_spacing", result.quad_spacing},
                           {"quad_passes", result.quad_passes},
                           {"blocks", v.num_blocks},
                           {"support_blocks", supports},
                           {"interfaces", assembly.interfaces.size()},
                           {"thickness", options.thickness},
                           {"density", options.density},
                           {"min_volume", v.min_volume},
                           {"max_volume", v.max_volume},
                           {"total_volume", v.total_volume},
                           {"shell_volume", v.shell_volume},
                           {"volume_ratio", v.volume_ratio},
                           {"total_mass", v.total_mass},
                           {"max_interface_nonplanarity", v.max_interface_nonplanarity},
                           {"sliding_chains", result.sliding_chains},
                           {"seconds_tessellation", result.seconds_tessellation},
                           {"seconds_fields", result.seconds_fields},
                           {"seconds_quads", result.seconds_quads},
                           {"seconds_pattern", result.seconds_pattern},
                           {"seconds", result.seconds}};
  if (options.pattern == BlockPatternKind::Staggered) {
    report["removed_edges"] = result.staggered.removed_edges;
    report["graph_conflicts"] = result.staggered.conflicts;
    report["kept_for_conflict"] = result.staggered.kept_for_conflict;
    report["kept_for_shape"] = result.staggered.kept_for_shape;
  }
  return report;
}

}  // namespace

PlanPolygonMesh form_diagram_quads(const Scene& scene, double block_size) {
  PlanPolygonMesh mesh;
  mesh.points = scene.vertices.leftCols<2>();
  mesh.faces = scene.faces;
  mesh.supported = scene.supported_mask();
  return at_block_size(std::move(mesh), block_size, "faces (the form diagram)");
}

PlanPolygonMesh scene_quad_mesh(const Scene& scene, double block_size) {
  if (!scene.quad_mesh)
    throw InputError("scene", "quad_mesh", "is missing", "add it, or cut the blocks from the form diagram");
  PlanPolygonMesh mesh;
  mesh.points = scene.quad_mesh->points;
  mesh.faces = scene.quad_mesh->faces;
  mesh.supported.assign(static_cast<size_t>(mesh.points.rows()), false);
  for (int v : scene.quad_mesh->supports) mesh.supported[v] = true;
  return at_block_size(std::move(mesh), block_size, "quad_mesh");
}

Eigen::MatrixX3d lift_onto_surface(const Scene& scene, const Eigen::MatrixX2d& plan, const std::string& source) {
  const double diameter =
      (scene.vertices.leftCols<2>().colwise().maxCoeff() - scene.vertices.leftCols<2>().colwise().minCoeff()).norm();
  const double tolerance = 1e-9 * diameter;
  Eigen::MatrixX3d lifted(plan.rows(), 3);
  for (Eigen::Index p = 0; p < plan.rows(); ++p) {
    const Eigen::Vector2d x = plan.row(p).transpose();
    double best_outside = INFINITY, z = 0;
    for (const auto& face : scene.faces)
      for (size_t k = 1; k + 1 < face.size() && best_outside > 0; ++k) {
        const int i = face[0], j = face[k], l = face[k + 1];
        const Eigen::Vector2d a = scene.vertices.row(i).head<2>(), b = scene.vertices.row(j).head<2>(),
                              c = scene.vertices.row(l).head<2>();
        const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
        if (!(std::abs(area) > 0)) continue;
        const double wb = ((x - a).x() * (c - a).y() - (x - a).y() * (c - a).x()) / area;
        const double wc = ((b - a).x() * (x - a).y() - (b - a).y() * (x - a).x()) / area;
        const double wa = 1 - wb - wc;
        const double outside = std::max({0.0, -wa, -wb, -wc}) * std::sqrt(std::abs(area));
        if (outside < best_outside) {
          best_outside = outside;
          z = wa * scene.vertices(i, 2) + wb * scene.vertices(j, 2) + wc * scene.vertices(l, 2);
        }
      }
    if (best_outside > tolerance)
      throw InputError(source, "quad mesh point " + std::to_string(p),
                       "lies outside the form diagram at (" + number(x.x()) + ", " + number(x.y()) + ")",
                       "give a quad mesh inside the plan domain");
    lifted.row(p) << x.x(), x.y(), z;
  }
  return lifted;
}

BlockPatternKind parse_block_pattern(const std::string& text, const std::string& source, const std::string& element) {
  if (text == "staggered") return BlockPatternKind::Staggered;
  if (text == "quads") return BlockPatternKind::Quads;
  throw InputError(source, element, "unknown pattern '" + text + "'", "use staggered or quads");
}

const char* to_string(BlockPatternKind pattern) {
  return pattern == BlockPatternKind::Staggered ? "staggered" : "quads";
}

SceneBlocksResult blocks_scene(Scene& scene, const SceneBlocksOptions& options, const std::string& source) {
  const auto start = std::chrono::steady_clock::now();
  check_solved(scene, source);
  if (!(options.thickness > 0) || !std::isfinite(options.thickness))
    throw InputError(source, "--thickness", "must be a finite number > 0, got " + number(options.thickness),
                     "give the shell thickness in scene units");
  if (!(options.density >= 0) || !std::isfinite(options.density))
    throw InputError(source, "--density", "must be a finite number >= 0", "give the weight per unit volume");
  if (options.field_samples < 100 || options.field_samples > 1000000)
    throw InputError(source, "--field-samples", "must be between 100 and 1000000, got " + std::to_string(options.field_samples),
                     "give the number of plan samples the fields of the blocks are computed on");

  SceneBlocksResult result;
  // The fields on S (M, the cross field for Q, the line field F), computed
  // once and only when needed.
  std::optional<BlockFields> fields;
  auto surface_fields = [&]() -> const BlockFields& {
    if (!fields) {
      fields = block_fields(scene, source, options.field_samples);
      result.seconds_fields = fields->seconds;
    }
    return *fields;
  };
  PlanPolygonMesh plan;
  QuadMeshConnectivity c;
  const auto quads_start = std::chrono::steady_clock::now();
  try {
    if (options.quad_source)
      plan = options.quad_source(scene, options.block_size);
    else if (scene.quad_mesh)
      plan = scene_quad_mesh(scene, options.block_size);
    else if (options.quads == BlockQuadSource::FormDiagram)
      plan = form_diagram_quads(scene, options.block_size);
    else {
      BlockQuads remeshed = field_aligned_block_quads(surface_fields(), options.block_size, source);
      plan = std::move(remeshed.mesh);
      result.quad_spacing = remeshed.spacing;
      result.quad_passes = remeshed.passes;
    }
    c = quad_mesh_connectivity(plan.faces, static_cast<int>(plan.points.rows()));
  } catch (const InputError& error) {
    throw error.in(source);
  }
  result.seconds_quads =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - quads_start).count() - result.seconds_fields;
  const QuadSurfaceMesh mesh =
      make_quad_surface_mesh(lift_onto_surface(scene, plan.points, source), plan.faces, plan.supported, c);

  result.quad_faces = mesh.num_faces();
  result.plan_area = polygons_area(plan.points, plan.faces);
  for (int e = 0; e < c.num_edges(); ++e)
    result.quad_mean_edge += (plan.points.row(c.edges(e, 0)) - plan.points.row(c.edges(e, 1))).norm() / c.num_edges();
  const PlanDirectionField field = options.pattern != BlockPatternKind::Staggered ? PlanDirectionField{}
                                   : options.field ? options.field
                                                   : block_orientation_field(surface_fields());
  const auto tess_start = std::chrono::steady_clock::now();
  BlockPattern pattern;
  if (options.pattern == BlockPatternKind::Staggered) {
    result.staggered = staggered_pattern(mesh, c, edge_field_on_surface(mesh, c, field));
    pattern = result.staggered.pattern;
  } else {
    pattern = quad_pattern(mesh, c);
  }
  Built built = build_blocks(mesh, c, pattern, options, options.thickness);
  result.seconds_pattern = std::chrono::duration<double>(std::chrono::steady_clock::now() - tess_start).count();
  result.seconds_tessellation = result.seconds_fields + result.seconds_quads + result.seconds_pattern;
  result.validation = built.validation;
  if (!built.validation.geometry_valid) {
    const double largest = largest_valid_thickness(mesh, c, pattern, options, options.thickness);
    throw InputError(source, "--thickness",
                     "blocks of thickness " + number(options.thickness) + " fail validation: " +
                         built.validation.first_problem,
                     largest > 0 ? "use a thickness <= " + number(round_down(largest, 4)) +
                                       " (the largest that passes, found by bisection)"
                                 : "no thickness passes; check the quad mesh");
  }
  if (!built.validation.volume_matches_shell)
    throw InputError(source, "quad mesh",
                     "the blocks' volumes add up to " + number(built.validation.volume_ratio) +
                         " x the shell volume (thickness x area), more than 1 % off",
                     "use a finer quad mesh (a smaller --block-size): where Q turns by more than about 120 "
                     "degrees around a vertex its offsets, capped at 2 x thickness/2, no longer keep the thickness");
  result.sliding_chains = static_cast<int>(sliding_chains(mesh, c, pattern).chains.size());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  scene.report["blocks"] = blocks_report(result, built.assembly, options);
  scene.blocks = std::move(built.assembly);
  return result;
}

}  // namespace voussoir
